//! A map file's reader on arbitrary bytes (see `checks::map_bytes`).
#![no_main]

#[path = "../../crates/hypoid-core/tests/checks/mod.rs"]
mod checks;

libfuzzer_sys::fuzz_target!(|bytes: &[u8]| checks::map_bytes(bytes));
