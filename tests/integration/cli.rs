//! The real binary, as a script would drive it: output, exit codes, files.

use crate::util::run;
use run::{hypoid, scratch};

use std::process::Command;

#[test]
fn sweep_writes_one_csv_row_per_point_and_direction() {
    let dir = scratch("csv");
    let out = dir.join("fig03.csv");
    let (code, _, err) = hypoid(&[
        "sweep",
        "--preset",
        "fig03",
        "--from",
        "0.5",
        "--to",
        "0.9",
        "--step",
        "0.1",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&out).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    // the columns scripts read: unchanged since the first version
    assert_eq!(
        lines[0],
        "omega,direction,f_rms,f_mean,f_max,f_min,p_rms,p_mean,p_max,p_min,impact,periods,period,rhs_evals,status,solved_by,newton_iterations,max_multiplier,stable,kind,lyapunov,chaos01"
    );
    assert_eq!(lines.len(), 1 + 2 * 5);
    assert!(lines[1].starts_with("0.5,up,"));
    // grid values print as the decimals the grid means, not 0.7000000000000001
    assert!(lines[3].starts_with("0.7,up,"), "{}", lines[3]);
    assert!(lines[6].starts_with("0.9,down,"), "{}", lines[6]);
    assert!(lines[8].starts_with("0.7,down,"), "{}", lines[8]);
    assert!(lines.iter().skip(1).all(|l| l.contains(",ok,")));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn json_and_table_formats() {
    let (code, out, _) = hypoid(&[
        "sweep",
        "--preset",
        "table1-light",
        "--from",
        "0.5",
        "--to",
        "0.6",
        "--step",
        "0.1",
        "-f",
        "json",
        "--direction",
        "up",
        "--set",
        "rk=0.7",
    ]);
    assert_eq!(code, 0);
    let doc: serde_json::Value = serde_json::from_str(&out).unwrap();
    let v = &doc["points"];
    assert_eq!(v.as_array().unwrap().len(), 2);
    assert_eq!(v[0]["direction"], "up");
    assert!(v[1]["f_rms"].as_f64().unwrap() > 0.0);
    // what made it: the preset, every parameter as set, grid, method, tolerances
    let meta = &doc["meta"];
    assert_eq!(meta["preset"], "table1-light");
    assert_eq!(meta["params"]["rk"], 0.7);
    assert_eq!(meta["settings"]["grid"]["from"], 0.5);
    assert_eq!(meta["settings"]["method"], "shoot");
    assert_eq!(meta["settings"]["tol"]["rtol"], 1e-8);
    assert!(meta["program"].as_str().unwrap().starts_with("hypoid "));
    let (code, out, _) = hypoid(&[
        "sweep", "--preset", "fig03", "--from", "0.7", "--to", "0.8", "--step", "0.05", "-f",
        "table",
    ]);
    assert_eq!(code, 0);
    assert!(
        out.contains("increasing ω") && out.contains("decreasing ω"),
        "{out}"
    );
    assert!(out.contains("<>"), "the jump region is marked:\n{out}");
}

#[test]
fn bad_input_exits_2_and_says_what_and_where() {
    let (code, _, err) = hypoid(&["sweep", "--preset", "nosuch"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("nosuch") && err.contains("hypoid presets"),
        "{err}"
    );
    let bad = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/crates/hypoid-core/tests/fixtures/bad/negative_rk.ron"
    );
    let (code, _, err) = hypoid(&["sweep", "--preset", bad]);
    assert_eq!(code, 2);
    assert!(err.contains("negative_rk.ron:6:13: rk"), "{err}");
    let (code, _, err) = hypoid(&["sweep", "--set", "rkk=1"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("rkk") && err.contains("lambda_pa, lambda_ga"),
        "{err}"
    );
    let (code, _, err) = hypoid(&["sweep", "--set", "rk=abc"]);
    assert_eq!((code, err.contains("rk")), (2, true), "{err}");
    let (code, _, err) = hypoid(&["sweep", "--set", "zeta=-1"]);
    assert_eq!((code, err.contains("zeta")), (2, true), "{err}");
    let (code, _, err) = hypoid(&["sweep", "--from", "2", "--to", "1"]);
    assert_eq!((code, err.contains("below")), (2, true), "{err}");
    let (code, _, _) = hypoid(&["sweep", "--settle", "soon"]);
    assert_eq!(code, 2);
    let (code, _, err) = hypoid(&["trace", "--omega", "-1"]);
    assert_eq!((code, err.contains("omega")), (2, true), "{err}");
}

#[test]
fn an_unwritable_output_fails_with_1_and_leaves_nothing() {
    let dir = scratch("unwritable");
    let target = dir.join("missing-folder").join("out.csv");
    let (code, _, err) = hypoid(&[
        "sweep",
        "--from",
        "0.5",
        "--to",
        "0.6",
        "--step",
        "0.1",
        "-o",
        target.to_str().unwrap(),
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("cannot write"), "{err}");
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn presets_lists_every_case_and_shows_one() {
    let (code, out, _) = hypoid(&["presets"]);
    assert_eq!(code, 0);
    assert_eq!(out.lines().count(), 51);
    assert!(out.lines().any(|l| l.starts_with("automotive-light ")));
    assert!(
        out.lines()
            .any(|l| l.starts_with("fig05d") && l.contains("k1a = k2a = 0.2"))
    );
    let (code, out, _) = hypoid(&["presets", "show", "fig12c"]);
    assert_eq!(code, 0);
    assert!(out.contains("compare_ltv: true"));
    hypoid_core::preset::Preset::parse(&out, "shown").unwrap();
}

#[test]
fn trace_prints_time_histories_of_the_steady_state() {
    let (code, out, err) = hypoid(&[
        "trace",
        "--preset",
        "fig03",
        "--omega",
        "0.8",
        "--periods",
        "2",
        "--samples",
        "50",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("impact double"), "{err}");
    let rows: Vec<&str> = out.lines().collect();
    assert_eq!(rows[0], "t,p,v,f");
    assert!(rows.len() > 100);
    let (code, _, err) = hypoid(&[
        "trace", "--preset", "fig03", "--omega", "0.5", "--branch", "up",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("impact none"), "{err}");
}

#[test]
fn a_parameter_the_model_ignores_is_set_with_a_warning() {
    let grid = ["--from", "1", "--to", "1.1", "--step", "0.1"];
    let run = |set: &[&str]| {
        let mut args = vec!["sweep", "--direction", "up"];
        args.extend(grid);
        args.extend(set);
        hypoid(&args)
    };
    let (code, out, err) = run(&["--set", "rk=0.5", "--set", "model=backlash_only"]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("warning") && err.contains("rk"), "{err}");
    // and it changes nothing: the same sweep as without it
    let (_, plain, _) = run(&["--set", "model=backlash_only"]);
    assert_eq!(out, plain);
    let (code, _, err) = run(&["--set", "rk=0.5"]);
    assert_eq!(code, 0);
    assert!(!err.contains("warning"), "{err}");
}

/// Output that cannot be written never panics (exit 101): a reader that
/// goes away ends the program quietly, a full disk is exit 1 with a message,
/// and a message that cannot be written is dropped.
#[test]
fn output_errors_do_not_panic() {
    use std::io::{BufRead, BufReader};
    use std::process::Stdio;
    // `| head -1`
    let mut child = Command::new(env!("CARGO_BIN_EXE_hypoid"))
        .args(["bench", "--repeat", "1", "--step", "0.05"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    assert!(first.starts_with("case"), "{first}");
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(out.status.code(), Some(0));
    // standard output on a full disk
    let full = || {
        std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap()
    };
    let out = Command::new(env!("CARGO_BIN_EXE_hypoid"))
        .args(["sweep", "--from", "0.5", "--to", "0.6", "--step", "0.1"])
        .stdout(full())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot write to standard output"));
    // standard error on a full disk: the exit code still tells
    let out = Command::new(env!("CARGO_BIN_EXE_hypoid"))
        .args(["sweep", "--set", "rk=-1"])
        .stderr(full())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

/// Negative numbers are values (refused by their own checks), and every
/// size a user sets is bounded with a message naming the limit.
#[test]
fn every_number_a_user_gives_is_checked() {
    for (args, says) in [
        (&["sweep", "--step", "-0.1"][..], "step = -0.1"),
        (&["trace", "--omega", "-1"][..], "--omega -1"),
        (&["sweep", "--rtol", "1"][..], "from 1e-14 to 1e-3"),
        (&["sweep", "--rtol", "inf"][..], "from 1e-14 to 1e-3"),
        (
            &[
                "trace",
                "--omega",
                "0.8",
                "--periods",
                "100000",
                "--samples",
                "1000",
            ][..],
            "limit of 10000000",
        ),
        (
            &["trace", "--omega", "0.8", "--samples", "0"][..],
            "not in 1..=100000",
        ),
        (
            &["trace", "--omega", "0.8", "--periods", "0"][..],
            "not in 1..=100000",
        ),
        (&["bench", "--repeat", "0"][..], "not in 1..=1000"),
        (
            &["sweep", "--measure", "4294967295"][..],
            "not in 1..=10000",
        ),
    ] {
        let (code, _, err) = hypoid(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
    }
}

/// `-o` on a device writes it in place (it stays a device), `-o -` is
/// standard output.
#[test]
fn output_to_a_device_or_a_dash() {
    let grid = ["--from", "0.5", "--to", "0.6", "--step", "0.1"];
    let mut args = vec!["sweep", "-o", "/dev/null"];
    args.extend(grid);
    let (code, out, err) = hypoid(&args);
    assert_eq!(code, 0, "{err}");
    assert!(out.is_empty());
    assert!(!std::fs::metadata("/dev/null").unwrap().is_file());
    let mut args = vec!["sweep", "-o", "-"];
    args.extend(grid);
    let (code, out, _) = hypoid(&args);
    assert_eq!(code, 0);
    assert!(out.starts_with("omega,direction,"), "{out}");
}

/// A point that would take minutes (far below the natural frequency) is cut
/// at its budget, flagged, and the sweep goes on.
#[test]
fn a_point_over_its_budget_is_flagged_not_waited_for() {
    let (code, out, err) = hypoid(&[
        "sweep",
        "--from",
        "0.0002",
        "--to",
        "0.0003",
        "--step",
        "0.0001",
        "--direction",
        "up",
        "--max-evals",
        "100000",
    ]);
    assert_eq!(code, 0, "{err}");
    let rows: Vec<&str> = out.lines().skip(1).collect();
    assert_eq!(rows.len(), 2);
    for r in rows {
        assert!(r.contains(",over_budget,"), "{r}");
        let evals: u64 = r.split(',').nth(13).unwrap().parse().unwrap();
        // one period past the budget at most
        assert!(evals < 1_000_000, "{evals}");
    }
    assert!(err.contains("failed to solve"), "{err}");
}

/// SIGTERM or SIGINT in the middle of writing `-o FILE`: exit 128 + the
/// signal, the old file (here: none) intact, and no temporary left behind.
#[test]
fn a_signal_during_a_write_leaves_no_temporary() {
    let dir = scratch("signal");
    for signal in ["TERM", "INT"] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_hypoid"))
            .args([
                "trace",
                "--omega",
                "0.8",
                "--periods",
                "2000",
                "--samples",
                "400",
                "-o",
                "out.csv",
            ])
            .current_dir(&dir)
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        let temporary = || {
            std::fs::read_dir(&dir)
                .unwrap()
                .filter_map(std::result::Result::ok)
                .any(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
        };
        // wait until the write has begun
        let deadline = std::time::Instant::now() + std::time::Duration::from_secs(60);
        while !temporary() && child.try_wait().unwrap().is_none() {
            assert!(std::time::Instant::now() < deadline, "no write began");
            std::thread::sleep(std::time::Duration::from_micros(500));
        }
        let killed = Command::new("kill")
            .args([format!("-{signal}"), child.id().to_string()])
            .status()
            .unwrap();
        assert!(killed.success());
        let status = child.wait().unwrap();
        // (the write may have finished just before the signal came)
        if !dir.join("out.csv").exists() {
            let code = if signal == "TERM" { 143 } else { 130 };
            assert_eq!(status.code(), Some(code), "SIG{signal}");
        }
        assert!(!temporary(), "SIG{signal}: a temporary file was left");
        let _ = std::fs::remove_file(dir.join("out.csv"));
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
