//! `hypoid trace`: its CSV is streamed a row per sample, its JSON collected;
//! both must hold the same samples, and a reader that stops early ends it.

use crate::util::run;
use run::{hypoid, scratch};
use std::io::Read;
use std::process::{Command, Stdio};

#[test]
fn the_streamed_csv_holds_the_samples_the_collected_json_holds() {
    let args = [
        "trace",
        "--omega",
        "0.8",
        "--periods",
        "3",
        "--samples",
        "50",
    ];
    let (code, csv, err) = hypoid(&args);
    assert_eq!(code, 0, "{err}");
    let (code, json, err) = hypoid(&[&args[..], &["-f", "json"]].concat());
    assert_eq!(code, 0, "{err}");
    let doc: serde_json::Value = serde_json::from_str(&json).unwrap();
    let points = doc["points"]
        .as_array()
        .unwrap_or_else(|| panic!("no points: {doc}"));
    let col = |k: &str| -> Vec<f64> {
        let column = points.iter().map(|p| p[k].as_f64());
        column
            .map(|x| x.unwrap_or_else(|| panic!("no {k}")))
            .collect()
    };
    let (t, p, v, f) = (col("t"), col("p"), col("v"), col("f"));
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("t,p,v,f"));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    // 3 periods of 50 uniform samples, and the contact switches between
    assert!(rows.len() >= 150, "{} rows", rows.len());
    assert_eq!(rows.len(), t.len());
    // (serde_json's default parser may miss the last bit: it does not
    // round-trip floats exactly without its `float_roundtrip` feature)
    let same = |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * a.abs().max(b.abs());
    for (i, r) in rows.iter().enumerate() {
        let want = [t[i], p[i], v[i], f[i]];
        assert!(
            r.iter().zip(want).all(|(&a, b)| same(a, b)),
            "row {i}: {r:?} against {want:?}"
        );
    }
}

/// A reader that takes the first lines of a 10-million-sample trace and
/// goes: the trace stops writing, exits 0 and says nothing (as `head` makes
/// coreutils do), and no output file is involved.
#[test]
fn a_reader_that_stops_early_ends_a_long_trace_quietly() {
    let dir = scratch("trace-head");
    let mut child = Command::new(env!("CARGO_BIN_EXE_hypoid"))
        .args([
            "trace",
            "--omega",
            "0.8",
            "--periods",
            "1000",
            "--samples",
            "10000",
        ])
        .current_dir(&dir)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut head = [0u8; 100];
    child
        .stdout
        .as_mut()
        .unwrap()
        .read_exact(&mut head)
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert!(head.starts_with(b"t,p,v,f\n"));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.is_empty(), "{err}");
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0);
}
