//! Map files changed at random (a byte changed, a cut, a line doubled,
//! dropped or moved, a cell changed): the reader names a line inside the
//! input or gives only whole rows of the map's own lines (`checks::map_bytes`),
//! and a file that reads as whole has rows whose every line still belongs.
//!
//! CI runs 256 cases; a long run: `PROPTEST_CASES=10000 cargo test
//! --release -p hypoid-core --test integration map_properties::`.

use crate::checks;

use proptest::prelude::*;
use std::path::Path;

fn seed(name: &str) -> Vec<u8> {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/fuzzed/map")
        .join(name);
    std::fs::read(p).unwrap()
}

#[derive(Debug, Clone)]
enum Change {
    Byte(usize, u8),
    Cut(usize),
    Double(usize),
    Drop(usize),
    Swap(usize, usize),
    Cell(usize, usize, String),
}

fn change() -> impl Strategy<Value = Change> {
    prop_oneof![
        (any::<usize>(), any::<u8>()).prop_map(|(i, b)| Change::Byte(i, b)),
        any::<usize>().prop_map(Change::Cut),
        any::<usize>().prop_map(Change::Double),
        any::<usize>().prop_map(Change::Drop),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Change::Swap(a, b)),
        (
            any::<usize>(),
            0..25usize,
            "(NaN|bogus|up|down|1e400|-0|true|,|)"
        )
            .prop_map(|(l, c, v)| Change::Cell(l, c, v)),
    ]
}

fn apply(bytes: &[u8], c: &Change) -> Vec<u8> {
    let mut lines: Vec<Vec<u8>> = bytes
        .split_inclusive(|&b| b == b'\n')
        .map(<[u8]>::to_vec)
        .collect();
    let n = lines.len().max(1);
    match c {
        Change::Byte(i, b) => {
            let mut v = bytes.to_vec();
            let i = i % v.len();
            v[i] = *b;
            return v;
        }
        Change::Cut(i) => return bytes[..i % (bytes.len() + 1)].to_vec(),
        Change::Double(i) => {
            let l = lines[i % n].clone();
            lines.insert(i % n, l);
        }
        Change::Drop(i) => {
            lines.remove(i % n);
        }
        Change::Swap(a, b) => lines.swap(a % n, b % n),
        Change::Cell(l, col, v) => {
            let line = String::from_utf8_lossy(&lines[l % n]).into_owned();
            let mut cells: Vec<String> = line.trim_end().split(',').map(String::from).collect();
            let k = col % cells.len();
            cells[k].clone_from(v);
            lines[l % n] = format!("{}\n", cells.join(",")).into_bytes();
        }
    }
    lines.concat()
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(256),
        .. ProptestConfig::default()
    })]

    #[test]
    fn a_changed_map_is_refused_at_a_line_or_read_as_whole_rows_of_its_own(
        which in 0..4usize,
        changes in prop::collection::vec(change(), 1..4),
    ) {
        let name = ["whole.csv", "shard-1-of-3.csv", "si.csv", "partial-cut-in-a-row.csv"][which];
        let mut bytes = seed(name);
        for c in &changes {
            if bytes.is_empty() {
                break;
            }
            bytes = apply(&bytes, c);
        }
        checks::map_bytes(&bytes);
    }
}
