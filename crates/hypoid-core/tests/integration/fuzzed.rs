//! The inputs fuzzing kept (the crashes it found, then the corpus of the
//! recorded runs, minimized with `cargo fuzz cmin`), run again through the
//! same checks as the fuzz targets. To fuzz on from them:
//! `cp -r crates/hypoid-core/tests/fixtures/fuzzed/preset fuzz/corpus/` and
//! `cargo +nightly fuzz run -O preset fuzz/corpus/preset` (RELIABILITY.md).

use crate::checks;

use std::path::Path;

fn each(folder: &str, check: impl Fn(&[u8])) -> usize {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/fuzzed")
        .join(folder);
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let bytes = std::fs::read(&path).unwrap();
        let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| check(&bytes)));
        assert!(caught.is_ok(), "{} fails its check", path.display());
        n += 1;
    }
    n
}

#[test]
fn every_kept_preset_input_holds() {
    // the crash found (a title of two lines) and the minimized corpus
    assert!(each("preset", checks::preset_bytes) >= 1000);
}

#[test]
fn every_kept_set_input_holds() {
    // libFuzzer gives the `set` target only UTF-8 inputs
    let n = each("set", |b| {
        if let Ok(t) = std::str::from_utf8(b) {
            checks::set_lines(t);
        }
    });
    assert!(n >= 400);
}

#[test]
fn every_kept_map_input_holds() {
    // shards, whole and partial maps, and ones tampered with, then what
    // fuzzing kept
    assert!(each("map", checks::map_bytes) >= 500);
}
