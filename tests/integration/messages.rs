//! Messages that say where and what: a derived quantity out of range at the
//! field that made it, a mesh table's cell at its place in the table, a
//! column given twice, values the model ignores as warnings at their place,
//! and `bench` failing on a full device as every output does.

use crate::util::run;
use run::{hypoid, scratch};
use std::path::Path;

/// A gear section of an ordinary pair with `k1m` as given.
fn gear_preset(k1m: &str) -> String {
    format!(
        "(\n    title: \"x\",\n    gear: (\n        ip: 0.002,\n        ig: 0.08,\n        lambda_pm: 0.025,\n        lambda_gm: 0.1,\n        k1m: {k1m},\n        k2m: 2.7e8,\n        b: 50.0e-6,\n        tp: 200.0,\n        zeta: 0.05,\n        ea: 10.0e-6,\n        pinion_teeth: 11,\n    ),\n)\n"
    )
}

const SMALL_GRID: [&str; 6] = ["--from", "0.5", "--to", "0.6", "--step", "0.1"];

fn sweep(preset: &Path) -> (i32, String, String) {
    let mut args = vec!["sweep", "--preset", preset.to_str().unwrap()];
    args.extend(SMALL_GRID);
    hypoid(&args)
}

#[test]
fn a_derived_quantity_out_of_range_is_reported_at_the_field_that_made_it() {
    let dir = scratch("messages-gear");
    let file = dir.join("tiny.ron");
    std::fs::write(&file, gear_preset("1e-300")).unwrap();
    let (code, out, err) = sweep(&file);
    assert_eq!(code, 2, "{err}");
    assert!(out.is_empty());
    // k1m's value is on line 8, column 14; rk = k2m/k1m = 2.7e308 overflows
    assert_eq!(
        err.trim(),
        format!(
            "hypoid: {}:8:14: gear k1m = 1e-300 makes rk = inf: must be a finite number",
            file.display()
        )
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_mesh_table_is_refused_at_its_own_line_and_column() {
    let dir = scratch("messages-table");
    let preset = dir.join("case.ron");
    std::fs::write(&preset, "(title: \"x\", mesh_table: \"t.csv\")\n").unwrap();
    let table = dir.join("t.csv");
    let at = |place: &str| {
        format!(
            "{}:1:26: mesh_table {}:{place}: ",
            preset.display(),
            table.display()
        )
    };
    // a NUL after a number, shown escaped, at its line past a blank line
    // and a quoted header cell
    std::fs::write(&table, "angle,\"k1\"\n0,1.0\n\n120,  1.1\n240,1.0\0\n").unwrap();
    let (code, _, err) = sweep(&preset);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains(&(at("5:5") + "column k1: `1.0\\u{0}` is not a finite number")),
        "{err}"
    );
    // the blanks before a cell are not the cell
    std::fs::write(&table, "angle,k1\n0,1.0\n120,  nan\n240,1.0\n").unwrap();
    let (code, _, err) = sweep(&preset);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains(&(at("3:7") + "column k1: `  nan`")), "{err}");
    // a column given twice: at the second
    std::fs::write(
        &table,
        "k1,angle, k1\n1.0,0,1.0\n1.1,120,1.1\n0.9,240,0.9\n",
    )
    .unwrap();
    let (code, _, err) = sweep(&preset);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains(&(at("1:11") + "column k1 is given twice (first at column 1)")),
        "{err}"
    );
    // a stiffness whose mean is below 0, and one that goes below 0
    std::fs::write(&table, "k1\n1\n-3\n1\n-3\n").unwrap();
    let (_, _, err) = sweep(&preset);
    assert!(
        err.contains(&(at("1:1") + "column k1: its mean is -1")),
        "{err}"
    );
    std::fs::write(&table, "k1\n1\n3\n1\n-3\n").unwrap();
    let (_, _, err) = sweep(&preset);
    assert!(
        err.contains(&(at("1:1") + "column k1 gives k1a = 6: |k1a| must be below 1")),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_value_the_model_ignores_is_a_warning_at_its_place_and_the_run_goes_on() {
    let dir = scratch("messages-ignored");
    let file = dir.join("ltv.ron");
    let text =
        "(\n    title: \"x\",\n    params: (\n        model: ltv,\n        k2a: 0.2,\n    ),\n)\n";
    std::fs::write(&file, text).unwrap();
    let (code, out, err) = sweep(&file);
    assert_eq!(code, 0, "{err}");
    assert_eq!(
        err.trim(),
        format!(
            "warning: {}:5:14: params k2a = 0.2: the ltv model ignores this parameter",
            file.display()
        )
    );
    assert!(out.starts_with("omega,"), "{out}");
    // the full model reads it: nothing to say
    std::fs::write(&file, text.replace("ltv", "full")).unwrap();
    let (code, _, err) = sweep(&file);
    assert_eq!((code, err.as_str()), (0, ""));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `bench > /dev/full` (or a full device of its own where there is none).
#[test]
fn bench_on_a_full_device_fails_with_1() {
    use std::process::Command;
    let dir = scratch("messages-full");
    let device = if Path::new("/dev/full").exists() {
        Path::new("/dev/full").to_path_buf()
    } else {
        let d = dir.join("full");
        let made = Command::new("mknod")
            .args([d.to_str().unwrap(), "c", "1", "7"])
            .status();
        assert!(made.is_ok_and(|s| s.success()), "no /dev/full and no mknod");
        d
    };
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open(&device)
        .unwrap();
    let mut args = vec!["bench", "--repeat", "1"];
    args.extend(SMALL_GRID);
    let out = Command::new(env!("CARGO_BIN_EXE_hypoid"))
        .args(&args)
        .stdout(full)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("cannot write to standard output"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}
