//! What must hold for any input to the preset loader, the `--set` parser
//! and the map reader. The fuzz targets (`fuzz/`) call these on generated
//! inputs, and `tests/fuzzed.rs` on the corpus they left behind.
#![allow(dead_code)]

mod map;
pub use map::map_bytes;

use hypoid_core::preset::{Preset, PresetError, decode};
use hypoid_core::{ParamId, Params};
use std::path::Path;
use std::sync::OnceLock;

/// The preset loader on arbitrary bytes: it decodes, parses and validates,
/// or names a problem at a place inside the input; a preset it accepts is
/// written back to RON and reads back equal.
pub fn preset_bytes(bytes: &[u8]) {
    let text = match decode(bytes, "fuzz") {
        Ok(t) => t,
        Err(e) => return places_inside(&e, bytes.len()),
    };
    // (a folder that is not there: a mesh table the input names is not read)
    let dir = Path::new("/nonexistent-hypoid-fuzz");
    match Preset::parse_in(&text, "fuzz", Some(dir)) {
        Ok(p) => {
            let back = p.to_ron();
            let again = Preset::parse_in(&back, "again", Some(dir)).unwrap_or_else(|e| {
                panic!("a preset written back does not read back: {e}\n{back}")
            });
            assert_eq!(again, p, "the preset changed on the way back");
        }
        Err(e) => places_inside(&e, text.len()),
    }
}

/// `--set` on arbitrary text, one `KEY=VALUE` a line: each is applied or
/// refused with a message; validation passes, with every parameter finite,
/// or names what it refuses.
pub fn set_lines(text: &str) {
    static DEFAULT: OnceLock<Params> = OnceLock::new();
    let mut params = DEFAULT
        .get_or_init(|| {
            Preset::load(hypoid_core::preset::DEFAULT)
                .expect("the default preset")
                .1
                .params
        })
        .clone();
    for kv in text.lines() {
        if let Err(m) = params.assign(kv) {
            assert!(!m.to_string().is_empty(), "an empty message for {kv:?}");
        }
    }
    match params.validate() {
        Ok(()) => {
            for &id in ParamId::ALL {
                assert!(params.get(id).is_finite(), "{} is not finite", id.name());
            }
        }
        Err(v) => assert!(!v.is_empty(), "a failed validation names nothing"),
    }
}

fn places_inside(e: &PresetError, len: usize) {
    assert!(!e.problems.is_empty(), "an error names no problem");
    for p in &e.problems {
        assert!(
            p.line <= len + 1 && p.col <= len + 1,
            "{e} is outside the input"
        );
        assert!(!p.message.is_empty(), "an empty message");
    }
}
