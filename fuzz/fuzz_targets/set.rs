//! `--set` on arbitrary text (see `checks::set_lines`).
#![no_main]

#[path = "../../crates/hypoid-core/tests/checks/mod.rs"]
mod checks;

libfuzzer_sys::fuzz_target!(|text: &str| checks::set_lines(text));
