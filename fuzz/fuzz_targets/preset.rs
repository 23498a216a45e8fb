//! The preset loader on arbitrary bytes (see `checks::preset_bytes`).
#![no_main]

#[path = "../../crates/hypoid-core/tests/checks/mod.rs"]
mod checks;

libfuzzer_sys::fuzz_target!(|bytes: &[u8]| checks::preset_bytes(bytes));
