//! `hypoid map` and `hypoid merge` as a script or a scheduler drives them:
//! rows against `sweep`, threads, shards, merge checks, kill and resume.

use crate::util::run;
use run::{hypoid, scratch};

use std::path::Path;
use std::process::{Command, Stdio};

const BIN: &str = env!("CARGO_BIN_EXE_hypoid");

/// A small map: 5 rows of 21 frequencies, light load (impacts of every kind).
const SMALL: [&str; 4] = ["--preset", "fig03", "--x", "omega=0.5:1.5:0.05"];
const Y: [&str; 2] = ["--y", "rk=0.5:1.5:0.25"];

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn map_to(out: &Path, extra: &[&str]) -> (i32, String) {
    let mut args = vec!["map"];
    args.extend(SMALL);
    if !extra.contains(&"--y") {
        args.extend(Y);
    }
    args.extend(extra);
    args.extend(["-o", s(out)]);
    let (code, _, err) = hypoid(&args);
    (code, err)
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap()
}

#[test]
fn a_row_is_the_sweep_at_that_value_point_for_point() {
    let d = scratch("row");
    let (code, err) = map_to(&d.join("m.csv"), &[]);
    assert_eq!(code, 0, "{err}");
    let map = read(&d.join("m.csv"));
    let (code, sweep, err) = hypoid(&[
        "sweep", "--preset", "fig03", "--set", "rk=1.25", "--from", "0.5", "--to", "1.5", "--step",
        "0.05",
    ]);
    assert_eq!(code, 0, "{err}");
    let row: Vec<&str> = map.lines().filter(|l| l.starts_with("1.25,")).collect();
    let pts: Vec<&str> = sweep.lines().skip(1).collect();
    assert_eq!(row.len(), 42);
    assert_eq!(row.len(), pts.len());
    for (m, p) in row.iter().zip(&pts) {
        let middle = m.strip_prefix("1.25,").unwrap().rsplit_once(',').unwrap().0;
        assert_eq!(middle, *p);
    }
    // the hysteresis flag is the sweeps' own difference at that ω
    let hyst = map.lines().filter(|l| l.ends_with(",true")).count();
    let (_, table, _) = hypoid(&[
        "sweep", "--preset", "fig03", "--set", "rk=1.25", "--from", "0.5", "--to", "1.5", "--step",
        "0.05", "-f", "table",
    ]);
    let marked = table.lines().filter(|l| l.ends_with("<>")).count();
    let row_hyst = row.iter().filter(|l| l.ends_with(",true")).count();
    assert_eq!(row_hyst, 2 * marked, "{table}");
    assert!(
        hyst > 0,
        "fig03's light load has a jump somewhere in the map"
    );
}

#[test]
fn the_thread_count_does_not_change_a_byte() {
    let d = scratch("threads");
    for t in ["1", "2", "3"] {
        let (code, err) = map_to(&d.join(format!("t{t}.csv")), &["--threads", t]);
        assert_eq!(code, 0, "{err}");
    }
    let one = read(&d.join("t1.csv"));
    assert_eq!(one, read(&d.join("t2.csv")));
    assert_eq!(one, read(&d.join("t3.csv")));
    assert_eq!(
        one.lines().filter(|l| !l.starts_with('#')).count(),
        1 + 5 * 42
    );
}

#[test]
fn concurrent_shards_merge_to_the_bytes_of_one_run_and_bad_sets_are_refused() {
    let d = scratch("shards");
    let (code, err) = map_to(&d.join("whole.csv"), &[]);
    assert_eq!(code, 0, "{err}");
    let kids: Vec<_> = (0..3)
        .map(|k| {
            let mut c = Command::new(BIN);
            c.arg("map")
                .args(SMALL)
                .args(Y)
                .args(["--threads", "1", "--shard"]);
            c.arg(format!("{k}/3"))
                .arg("-o")
                .arg(d.join(format!("s{k}.csv")));
            c.stderr(Stdio::null()).spawn().unwrap()
        })
        .collect();
    for mut k in kids {
        assert!(k.wait().unwrap().success());
    }
    let shard = |k: usize| d.join(format!("s{k}.csv"));
    let merged = d.join("merged.csv");
    // any order
    let (code, _, err) = hypoid(&[
        "merge",
        s(&shard(2)),
        s(&shard(0)),
        s(&shard(1)),
        "-o",
        s(&merged),
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(read(&merged), read(&d.join("whole.csv")));
    // a missing shard: named, exit 2, nothing written
    let none = d.join("none.csv");
    let (code, _, err) = hypoid(&["merge", s(&shard(0)), s(&shard(2)), "-o", s(&none)]);
    assert_eq!(code, 2);
    assert!(
        err.contains("2 of 5 rows") && err.contains("shard 1/3"),
        "{err}"
    );
    assert!(!none.exists());
    // a doubled row
    let (code, _, err) = hypoid(&[
        "merge",
        s(&shard(0)),
        s(&shard(1)),
        s(&shard(1)),
        s(&shard(2)),
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("doubled"), "{err}");
    // a shard of other parameters
    let other = d.join("other.csv");
    let mut c = Command::new(BIN);
    c.arg("map").args(SMALL).args(Y).args([
        "--set",
        "zeta=0.06",
        "--shard",
        "1/3",
        "-o",
        s(&other),
    ]);
    assert!(c.output().unwrap().status.success());
    let (code, _, err) = hypoid(&["merge", s(&shard(0)), s(&other), s(&shard(2))]);
    assert_eq!(code, 2);
    assert!(err.contains("another map") && err.contains("zeta"), "{err}");
    // a cut shard: named as interrupted
    let cut = d.join("cut.csv");
    let text = read(&shard(1));
    std::fs::write(&cut, &text[..text.len() - 40]).unwrap();
    let (code, _, err) = hypoid(&["merge", s(&shard(0)), s(&cut), s(&shard(2))]);
    assert_eq!(code, 2);
    assert!(
        err.contains("interrupted") && err.contains("--resume"),
        "{err}"
    );
}

#[test]
fn a_killed_run_resumed_ends_with_the_bytes_of_one_uninterrupted_run() {
    let d = scratch("resume");
    let whole = d.join("whole.csv");
    let args = ["--threads", "1", "--y", "rk=0.5:1.5:0.1"];
    let (code, err) = map_to(&whole, &args);
    assert_eq!(code, 0, "{err}");
    let out = d.join("m.csv");
    let partial = d.join("m.csv.partial");
    let mut c = Command::new(BIN);
    c.arg("map").args(SMALL).args(args).arg("-o").arg(&out);
    let mut kid = c.stderr(Stdio::null()).spawn().unwrap();
    // kill it once a row or two are in, mid-row most likely
    let head = read(&whole).find("\n0.5,").unwrap();
    let t0 = std::time::Instant::now();
    while std::fs::metadata(&partial).map_or(0, |m| m.len()) < head as u64 + 5000 {
        assert!(t0.elapsed().as_secs() < 60, "no progress");
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    kid.kill().unwrap();
    kid.wait().unwrap();
    assert!(!out.exists(), "the target appears only whole");
    let kept = read(&partial);
    assert!(kept.len() < read(&whole).len(), "killed too late to test");
    let (code, err) = map_to(&out, &[&args[..], &["--resume"]].concat());
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("resuming"), "{err}");
    assert_eq!(read(&out), read(&whole));
    assert!(!partial.exists());
    // resumed again: already whole
    let (code, err) = map_to(&out, &[&args[..], &["--resume"]].concat());
    assert_eq!(code, 0);
    assert!(err.contains("already whole"), "{err}");
    // a partial of another map is not continued
    std::fs::write(&partial, &kept).unwrap();
    let (code, err) = map_to(
        &out,
        &["--threads", "1", "--y", "rk=0.5:1.5:0.2", "--resume"],
    );
    assert_eq!(code, 2);
    assert!(
        err.contains("cannot be continued") && err.contains("# y:"),
        "{err}"
    );
}

#[test]
fn bad_specs_exit_2_with_a_message() {
    let cases: [(&[&str], &str); 7] = [
        (&["--y", "rk=2:0.25:0.05"], "must be below"),
        (&["--y", "rk=0.25:2:0.05", "--shard", "3/3"], "0 <= K < N"),
        (&["--y", "rk=0.25:2:0.05", "--shard", "0/0"], "0 <= K < N"),
        (&["--y", "nope=0.25:2:0.05"], "unknown parameter `nope`"),
        (&["--y", "rk=0.25:2"], "NAME=FROM:TO:STEP"),
        (
            &["--y", "rk=0.25:2:0.05", "--x", "tp=1:2:0.1"],
            "the x axis is omega",
        ),
        (
            &["--y", "rk=0.25:2:0.05", "-f", "json", "--shard", "0/2"],
            "write csv",
        ),
    ];
    for (args, said) in cases {
        let mut a = vec!["map", "--preset", "fig03"];
        a.extend(args);
        let (code, out, err) = hypoid(&a);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(said), "{args:?}: {err}");
        assert!(out.is_empty());
    }
}

#[test]
fn json_carries_the_axes_the_parameters_and_every_cell() {
    let d = scratch("json");
    let (code, err) = map_to(&d.join("m.json"), &["-f", "json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&read(&d.join("m.json"))).unwrap();
    let meta = &v["meta"];
    assert_eq!(meta["y"]["name"], "rk");
    assert_eq!(meta["y"]["values"].as_array().unwrap().len(), 5);
    assert_eq!(meta["omega"]["values"].as_array().unwrap().len(), 21);
    assert_eq!(meta["params"]["tp"], 0.4);
    let cells = v["points"].as_array().unwrap();
    assert_eq!(cells.len(), 5 * 42);
    assert_eq!(cells[42]["rk"], 0.75);
    // the CSV's cells, the same numbers
    map_to(&d.join("m.csv"), &[]);
    let csv = read(&d.join("m.csv"));
    let line = csv.lines().find(|l| l.starts_with("0.75,")).unwrap();
    let f_rms: f64 = line.split(',').nth(3).unwrap().parse().unwrap();
    assert_eq!(cells[42]["f_rms"].as_f64().unwrap(), f_rms);
}

#[test]
fn meta_lines_say_what_made_a_csv_and_readers_skip_them() {
    let base = [
        "sweep", "--preset", "fig03", "--from", "0.5", "--to", "0.7", "--step", "0.1",
    ];
    let (code, plain, _) = hypoid(&base);
    assert_eq!(code, 0);
    let (code, with, _) = hypoid(&[&base[..], &["--meta", "--set", "zeta=0.05"]].concat());
    assert_eq!(code, 0);
    let (meta, rest): (Vec<&str>, Vec<&str>) = with.lines().partition(|l| l.starts_with('#'));
    // a reader that skips `#` lines (pandas comment="#") sees the plain CSV
    assert_eq!(rest.join("\n") + "\n", plain);
    assert!(meta.iter().any(|l| l.starts_with("# program: hypoid ")));
    assert!(meta.contains(&"# preset: fig03"));
    let params = meta
        .iter()
        .find_map(|l| l.strip_prefix("# params: "))
        .unwrap();
    let p: serde_json::Value = serde_json::from_str(params).unwrap();
    assert_eq!(p["tp"], 0.4, "fig03's light load");
    let settings = meta
        .iter()
        .find_map(|l| l.strip_prefix("# settings: "))
        .unwrap();
    let s: serde_json::Value = serde_json::from_str(settings).unwrap();
    assert_eq!(s["grid"]["to"], 0.7);
    // trace and continue carry it too, with what they were asked
    let (code, tr, _) = hypoid(&["trace", "--preset", "fig03", "--omega", "0.8", "--meta"]);
    assert_eq!(code, 0);
    assert!(
        tr.lines()
            .any(|l| l.starts_with("# extra: ") && l.contains("\"omega\":0.8")),
        "{tr}"
    );
    let (code, js, _) = hypoid(&["trace", "--preset", "fig03", "--omega", "0.8", "-f", "json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&js).unwrap();
    assert_eq!(v["meta"]["extra"]["periods"], 3);
    assert!(v["points"].as_array().unwrap().len() > 100);
}
