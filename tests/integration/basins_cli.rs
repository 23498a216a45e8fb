//! `hypoid attractors`, `basins` and `stability` through the real binary:
//! columns against the sweeps' values and the standard error's formula,
//! threads, bad input named by its flag, protected targets, JSON shapes,
//! shards merged against one run, and a stop by SIGINT.

use crate::util::run;
use run::{hypoid, scratch};
use std::path::Path;
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_hypoid");

/// fig03 at ω = 0.85 on a coarse grid: 21 × 25 nodes.
const AT: [&str; 4] = ["--preset", "fig03", "--omega", "0.85"];
const GRID: [&str; 4] = ["--p", "-2:8:0.5", "--v", "-6:6:0.5"];
const NP: usize = 21;
const NV: usize = 25;

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn ok(args: &[&str]) -> String {
    let (code, out, err) = hypoid(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    out
}

fn args<'a>(cmd: &'a str, parts: &[&[&'a str]]) -> Vec<&'a str> {
    let mut a = vec![cmd];
    for p in parts {
        a.extend_from_slice(p);
    }
    a
}

/// The F RMS of the up and down sweeps at ω (the sweeps' grid holds it).
fn sweep_f_rms(preset: &str, omega: f64) -> Vec<f64> {
    let out = ok(&["sweep", "--preset", preset]);
    let mut lines = out.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = head.iter().position(|c| *c == "f_rms").unwrap();
    lines
        .map(|l| l.split(',').collect::<Vec<_>>())
        .filter(|r| (r[0].parse::<f64>().unwrap() - omega).abs() < 1e-9)
        .map(|r| r[col].parse().unwrap())
        .collect()
}

/// CSV rows (after `#` lines) as maps from column to cell.
fn rows(csv: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut lines = csv.lines().filter(|l| !l.starts_with('#'));
    let head = lines.next().unwrap().split(',').map(String::from).collect();
    let body = lines
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    (head, body)
}

fn col(head: &[String], name: &str) -> usize {
    head.iter()
        .position(|c| c == name)
        .unwrap_or_else(|| panic!("no column {name} in {head:?}"))
}

fn near(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1.0)
}

#[test]
fn the_census_at_fig03_is_the_sweeps_two_orbits_and_the_saddle_between() {
    let out = ok(&args("attractors", &[&AT, &GRID]));
    let (head, body) = rows(&out);
    let mut expect = vec![
        "id", "kind", "period", "impact", "f_rms", "f_mean", "f_max", "f_min", "p_rms", "p_mean",
        "p_max", "p_min",
    ];
    expect.extend([
        "x0_p",
        "x0_v",
        "max_multiplier",
        "lyapunov",
        "fraction",
        "fraction_se",
        "branch",
    ]);
    assert_eq!(head, expect);
    let (kind, f_rms, frac, se) = (
        col(&head, "kind"),
        col(&head, "f_rms"),
        col(&head, "fraction"),
        col(&head, "fraction_se"),
    );
    let stable: Vec<&Vec<String>> = body.iter().filter(|r| r[kind] == "periodic").collect();
    let saddles: Vec<&Vec<String>> = body.iter().filter(|r| r[kind] == "saddle").collect();
    assert_eq!(
        (stable.len(), saddles.len(), body.len()),
        (2, 1, 3),
        "{out}"
    );
    // the stable ones are the up and down sweeps' steady states at 0.85
    for w in sweep_f_rms("fig03", 0.85) {
        assert!(
            stable
                .iter()
                .any(|r| near(r[f_rms].parse().unwrap(), w, 1e-6)),
            "{w} not found: {out}"
        );
    }
    // the saddle the issue names (F RMS 1.429), listed with fraction 0
    let saddle: f64 = saddles[0][f_rms].parse().unwrap();
    assert!((saddle - 1.429).abs() < 1e-3, "{saddle}");
    assert_eq!(saddles[0][frac].parse::<f64>().unwrap(), 0.0);
    // every node settled on one of them: fractions sum to 1, se = √(f(1−f)/N)
    let n = (NP * NV) as f64;
    let mut sum = 0.0;
    for r in &stable {
        let f: f64 = r[frac].parse().unwrap();
        assert!((f * n - (f * n).round()).abs() < 1e-6, "{f}: not k/N");
        let want = (f * (1.0 - f) / n).sqrt();
        assert!(near(r[se].parse().unwrap(), want, 1e-12), "{r:?}");
        sum += f;
    }
    assert!((sum - 1.0).abs() < 1e-12, "{sum}");
    // the table names the same motions
    let table = ok(&args("attractors", &[&AT, &GRID, &["-f", "table"]]));
    assert!(
        table.contains("saddle") && table.contains("2.787444"),
        "{table}"
    );
}

#[test]
fn random_samples_are_the_same_on_one_and_two_threads_and_json_has_its_shape() {
    let base = args(
        "attractors",
        &[&AT, &GRID, &["--samples", "300", "--seed", "7"]],
    );
    let one = ok(&[&base[..], &["--threads", "1"]].concat());
    let two = ok(&[&base[..], &["--threads", "2"]].concat());
    assert_eq!(one, two);
    let (head, body) = rows(&one);
    // fractions are counts of the 300 samples
    for r in &body {
        let f: f64 = r[col(&head, "fraction")].parse().unwrap();
        assert!((f * 300.0 - (f * 300.0).round()).abs() < 1e-9, "{f}");
    }
    let json: serde_json::Value =
        serde_json::from_str(&ok(&[&base[..], &["-f", "json"]].concat())).unwrap();
    let points = json["points"].as_array().unwrap();
    assert_eq!(points.len(), body.len());
    assert_eq!(json["meta"]["extra"]["samples"], 300);
    assert!(
        points
            .iter()
            .all(|p| p["kind"].is_string() && p["fraction"].is_number())
    );
}

/// The `# attractor:` lines of a basins file, as JSON.
fn attractor_lines(csv: &str) -> Vec<serde_json::Value> {
    csv.lines()
        .filter_map(|l| l.strip_prefix("# attractor: "))
        .map(|j| serde_json::from_str(j).unwrap())
        .collect()
}

#[test]
fn basins_rows_run_v_outer_p_inner_labelled_by_the_attractors_listed() {
    let one = ok(&args("basins", &[&AT, &GRID, &["--threads", "1"]]));
    let two = ok(&args("basins", &[&AT, &GRID, &["--threads", "2"]]));
    assert_eq!(one, two, "the thread count changed the basins");
    assert!(one.starts_with("# hypoid "), "{}", &one[..80]);
    let (head, body) = rows(&one);
    assert_eq!(
        head,
        [
            "p0",
            "v0",
            "attractor",
            "period",
            "impact",
            "f_rms",
            "periods"
        ]
    );
    assert_eq!(body.len(), NP * NV);
    let listed = attractor_lines(&one);
    let mut counts = vec![0usize; listed.len()];
    for (k, r) in body.iter().enumerate() {
        let (p0, v0): (f64, f64) = (r[0].parse().unwrap(), r[1].parse().unwrap());
        assert!(near(p0, -2.0 + 0.5 * (k % NP) as f64, 1e-12), "{k}: {r:?}");
        assert!(near(v0, -6.0 + 0.5 * (k / NP) as f64, 1e-12), "{k}: {r:?}");
        let id: i64 = r[2].parse().unwrap();
        let Ok(id) = usize::try_from(id) else {
            continue;
        };
        let a = &listed[id];
        assert_eq!(a["id"], id);
        assert_eq!(r[4], a["impact"].as_str().unwrap());
        assert!(near(
            r[5].parse().unwrap(),
            a["f_rms"].as_f64().unwrap(),
            1e-15
        ));
        counts[id] += 1;
    }
    for (a, k) in listed.iter().zip(&counts) {
        let f = *k as f64 / body.len() as f64;
        assert!(near(a["fraction"].as_f64().unwrap(), f, 1e-12), "{a}");
        // the strobe points are carried, for merge to match shards by
        assert!(!a["strobe"].as_array().unwrap().is_empty());
    }
    let json: serde_json::Value =
        serde_json::from_str(&ok(&args("basins", &[&AT, &GRID, &["-f", "json"]]))).unwrap();
    assert!(json["meta"]["params"].is_object());
    assert_eq!(json["attractors"].as_array().unwrap().len(), listed.len());
    let cells = json["cells"].as_array().unwrap();
    assert_eq!(cells.len(), NP * NV);
    assert_eq!(cells[NP]["v0"], -5.5);
}

#[test]
fn bad_input_exits_2_naming_the_flag() {
    let tiny = ["--p", "0:1:0.5", "--v", "0:1:0.5"];
    for (a, flag) in [
        (args("basins", &[&AT, &["--p", "1:2"]]), "--p 1:2"),
        (args("basins", &[&AT, &["--v", "3:1:0.1"]]), "--v 3:1:0.1"),
        (args("basins", &[&["--omega", "0"], &tiny]), "--omega 0"),
        (
            args("attractors", &[&["--omega", "-1"], &tiny]),
            "--omega -1",
        ),
        (args("attractors", &[&["--omega", "inf"], &tiny]), "--omega"),
        (
            args("basins", &[&AT, &tiny, &["--shard", "3/2"]]),
            "--shard 3/2",
        ),
        (args("stability", &[&["--shard", "3/2"]]), "--shard 3/2"),
        (
            args("basins", &[&["--preset", "no-such", "--omega", "1"], &tiny]),
            "no-such",
        ),
        (args("stability", &[&["--from", "0"]]), "--from 0"),
        (
            args("stability", &[&["--from", "1", "--to", "0.5"]]),
            "--to 0.5",
        ),
        (
            args(
                "basins",
                &[&AT, &["--p", "0:1:0.0002", "--v", "0:1:0.0002"]],
            ),
            "more than the limit",
        ),
        (
            args("basins", &[&AT, &tiny, &["--shard", "0/2", "-f", "json"]]),
            "--shard",
        ),
    ] {
        let (code, _, err) = hypoid(&a);
        assert_eq!(code, 2, "{a:?}: {err}");
        assert!(err.contains(flag), "{a:?}: {err}");
    }
}

/// Renumbers a basins file's attractors 0 and 1 the other way round, in
/// its attractor lines and its cells.
fn swap_ids(path: &Path) {
    let text = std::fs::read_to_string(path).unwrap();
    let swap = |i: i64| match i {
        0 => 1,
        1 => 0,
        i => i,
    };
    let mut head = Vec::new();
    let mut listed = Vec::new();
    let mut body = Vec::new();
    for l in text.lines() {
        if let Some(j) = l.strip_prefix("# attractor: ") {
            let mut v: serde_json::Value = serde_json::from_str(j).unwrap();
            v["id"] = swap(v["id"].as_i64().unwrap()).into();
            listed.push(v);
        } else if l.starts_with('#') || body.is_empty() && l.starts_with("p0,") {
            head.push(l.to_string());
        } else {
            let mut f: Vec<String> = l.split(',').map(String::from).collect();
            f[2] = swap(f[2].parse().unwrap()).to_string();
            body.push(f.join(","));
        }
    }
    assert!(listed.len() >= 2, "{text}");
    listed.sort_by_key(|v| v["id"].as_i64());
    let shard = head
        .iter()
        .position(|l| l.starts_with("# shard: "))
        .unwrap();
    let lines: Vec<String> = listed.iter().map(|v| format!("# attractor: {v}")).collect();
    head.splice(shard..shard, lines);
    std::fs::write(path, head.join("\n") + "\n" + &body.join("\n") + "\n").unwrap();
}

/// Shards 0..n of `cmd`, written to `dir`, in reverse order of their names.
fn shards(dir: &Path, cmd: &[&str], n: usize, stem: &str) -> Vec<String> {
    let mut names = Vec::new();
    for k in (0..n).rev() {
        let f = dir.join(format!("{stem}.{k}.csv"));
        let shard = format!("{k}/{n}");
        ok(&[cmd, &["--shard", &shard, "-o", s(&f)]].concat());
        names.push(s(&f).to_string());
    }
    names
}

#[test]
fn basins_shards_merge_to_one_runs_labels_and_bad_sets_are_refused() {
    let d = scratch("basins-shards");
    let cmd = args("basins", &[&AT, &GRID]);
    let whole = ok(&cmd);
    let parts = shards(&d, &cmd, 3, "b");
    // each shard numbers what it finds itself: shard 1 numbers them the
    // other way round, which the merge must undo
    swap_ids(Path::new(&parts[1]));
    let merged = d.join("merged.csv");
    let mut merge = vec!["merge"];
    merge.extend(parts.iter().map(String::as_str));
    ok(&[&merge[..], &["-o", s(&merged)]].concat());
    let merged = std::fs::read_to_string(&merged).unwrap();
    // the attractors of the whole run and of the merge, matched by what
    // they are (kind, period, F RMS), not by their ids
    let (a, b) = (attractor_lines(&whole), attractor_lines(&merged));
    assert_eq!(a.len(), b.len(), "{merged}");
    let key = |x: &serde_json::Value| {
        (
            x["kind"].as_str().unwrap().to_string(),
            x["period"].as_u64(),
            x["f_rms"].as_f64().unwrap(),
        )
    };
    let to_whole: Vec<usize> = b
        .iter()
        .map(|m| {
            let (k, p, f) = key(m);
            a.iter()
                .position(|w| {
                    let (k2, p2, f2) = key(w);
                    k == k2 && p == p2 && near(f, f2, 1e-6)
                })
                .unwrap_or_else(|| panic!("{m} is not among {a:?}"))
        })
        .collect();
    let ((_, wb), (_, mb)) = (rows(&whole), rows(&merged));
    assert_eq!(wb.len(), mb.len());
    let label = |r: &Vec<String>| r[2].parse::<i64>().unwrap();
    let same = wb
        .iter()
        .zip(&mb)
        .filter(|(w, m)| {
            assert_eq!((&w[0], &w[1]), (&m[0], &m[1]), "the nodes differ");
            let l = label(m);
            let mapped = usize::try_from(l).map_or(l, |i| to_whole[i] as i64);
            mapped == label(w)
        })
        .count();
    assert!(same * 100 >= 99 * wb.len(), "{same} of {}", wb.len());
    // the merged fractions are the merged cells' counts
    for (i, m) in b.iter().enumerate() {
        let k = mb.iter().filter(|r| label(r) == i as i64).count();
        let f = k as f64 / mb.len() as f64;
        assert!(near(m["fraction"].as_f64().unwrap(), f, 1e-12), "{m}");
    }
    // a shard twice, a shard missing, the merged file as a shard: refused
    let (code, _, err) = hypoid(&[&merge[..], &[parts[0].as_str()]].concat());
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("doubled"), "{err}");
    let (code, _, err) = hypoid(&merge[..3]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("missing"), "{err}");
    let merged_path = d.join("merged.csv");
    let (code, _, err) = hypoid(&["merge", s(&merged_path), parts[0].as_str()]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("not a shard"), "{err}");
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn stability_follows_the_sweeps_states_and_its_shards_merge_byte_for_byte() {
    let d = scratch("stability");
    let cmd = [
        "stability",
        "--preset",
        "fig03",
        "--from",
        "0.8",
        "--to",
        "0.9",
        "--step",
        "0.05",
        "--samples",
        "200",
    ];
    let whole = ok(&cmd);
    let (head, body) = rows(&whole);
    for c in [
        "omega",
        "attractor",
        "branch",
        "kind",
        "period",
        "impact",
        "f_rms",
        "fraction",
        "fraction_se",
    ] {
        col(&head, c);
    }
    let (w, f_rms, frac, se) = (
        col(&head, "omega"),
        col(&head, "f_rms"),
        col(&head, "fraction"),
        col(&head, "fraction_se"),
    );
    for omega in [0.8, 0.85, 0.9] {
        let here: Vec<&Vec<String>> = body
            .iter()
            .filter(|r| near(r[w].parse().unwrap(), omega, 1e-12))
            .collect();
        // each steady state of the up and down sweeps is one of them
        for want in sweep_f_rms("fig03", omega) {
            assert!(
                here.iter()
                    .any(|r| near(r[f_rms].parse().unwrap(), want, 1e-6)),
                "ω = {omega}: {want} not in {here:?}"
            );
        }
        let sum: f64 = here.iter().map(|r| r[frac].parse::<f64>().unwrap()).sum();
        assert!(sum <= 1.0 + 1e-12, "{sum}");
        for r in here {
            let f: f64 = r[frac].parse().unwrap();
            assert!(near(
                r[se].parse().unwrap(),
                (f * (1.0 - f) / 200.0).sqrt(),
                1e-12
            ));
        }
    }
    let parts = shards(&d, &cmd, 2, "s");
    let mut merge = vec!["merge"];
    merge.extend(parts.iter().map(String::as_str));
    assert_eq!(ok(&merge), whole, "the merged shards are not the run");
    // shards of another seed are not of this run
    let other = d.join("other.csv");
    ok(&[
        &cmd[..],
        &["--seed", "2", "--shard", "0/2", "-o", s(&other)],
    ]
    .concat());
    let (code, _, err) = hypoid(&["merge", s(&other), parts[0].as_str()]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("not shards of one run") && err.contains("seed"),
        "{err}"
    );
    let table = ok(&[&cmd[..], &["-f", "table"]].concat());
    assert!(
        table.contains("fraction") && table.lines().count() == body.len() + 1,
        "{table}"
    );
    std::fs::remove_dir_all(&d).unwrap();
}

/// The effective uid, from the owner of this process's /proc entry.
fn euid() -> u32 {
    use std::os::unix::fs::MetadataExt;
    std::fs::metadata("/proc/self").unwrap().uid()
}

const NOBODY: u32 = 65534;

#[test]
fn a_write_protected_target_is_refused_and_left_as_it_was() {
    use std::os::unix::fs::PermissionsExt;
    let d = scratch("protected");
    let root = euid() == 0;
    if root {
        std::os::unix::fs::chown(&d, Some(NOBODY), Some(NOBODY)).unwrap();
    }
    // (root writes anything: the run is user nobody's, as the shell's `>` is)
    let bin = d.join("hypoid");
    std::fs::copy(BIN, &bin).unwrap();
    std::fs::set_permissions(&bin, std::fs::Permissions::from_mode(0o755)).unwrap();
    let tiny = ["--p", "0:2:1", "--v", "-1:1:1"];
    for cmd in [
        args("attractors", &[&AT, &tiny]),
        args("basins", &[&AT, &tiny]),
        args(
            "stability",
            &[&[
                "--preset",
                "fig03",
                "--from",
                "0.85",
                "--to",
                "0.85",
                "--samples",
                "5",
            ]],
        ),
    ] {
        let p = d.join("keep.csv");
        std::fs::write(&p, "precious\n").unwrap();
        if root {
            std::os::unix::fs::chown(&p, Some(NOBODY), Some(NOBODY)).unwrap();
        }
        std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o444)).unwrap();
        let mut c = Command::new(&bin);
        c.args(&cmd).args(["-o", "keep.csv"]).current_dir(&d);
        if root {
            use std::os::unix::process::CommandExt;
            c.uid(NOBODY).gid(NOBODY);
        }
        // (a copy just written may be open in a child another test forks:
        // the kernel says ETXTBSY until that child has exec'd)
        let out = loop {
            match c.output() {
                Err(e) if e.kind() == std::io::ErrorKind::ExecutableFileBusy => {
                    std::thread::sleep(std::time::Duration::from_millis(50));
                }
                r => break r.unwrap(),
            }
        };
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{cmd:?}: {err}");
        assert!(
            err.contains("keep.csv") && err.contains("ermission denied"),
            "{err}"
        );
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "precious\n");
        let left: Vec<String> = std::fs::read_dir(&d)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.contains("keep"))
            .collect();
        assert_eq!(left, ["keep.csv"], "{cmd:?} left files behind");
        std::fs::remove_file(&p).unwrap();
    }
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn sigint_stops_a_long_basins_run_at_once_and_writes_nothing() {
    let d = scratch("sigint");
    // 1001 × 1201 nodes on one thread: minutes of work
    let mut child = Command::new(BIN)
        .arg("basins")
        .args(AT)
        .args([
            "--p",
            "-2:8:0.01",
            "--v",
            "-6:6:0.01",
            "--threads",
            "1",
            "-o",
            "big.csv",
        ])
        .current_dir(&d)
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // well into the grid (the continuation takes a fraction of a second)
    std::thread::sleep(std::time::Duration::from_millis(1500));
    assert!(
        child.try_wait().unwrap().is_none(),
        "the run ended by itself"
    );
    let sent = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(sent.success());
    // promptly: a hang guard, not a timing (a second of slack is plenty)
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(20);
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        assert!(
            std::time::Instant::now() < deadline,
            "SIGINT did not stop it"
        );
        std::thread::sleep(std::time::Duration::from_millis(20));
    };
    assert_eq!(status.code(), Some(130));
    let left: Vec<String> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(left.is_empty(), "{left:?}");
    std::fs::remove_dir_all(&d).unwrap();
}
