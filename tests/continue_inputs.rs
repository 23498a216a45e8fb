//! The inputs of `continue`, `boundaries` and every numeric option of every
//! subcommand: each refused with its own check naming the flag, derived
//! parameters refused, nothing to continue said and exit 1, end reasons
//! that are true, a budget that stops a run, options a mode ignores refused.

mod run;
use clap::Args;
use run::{hypoid, scratch};
use std::any::TypeId;

/// Every subcommand's arguments, as the binary builds them (its `Cli` puts
/// these structs under these names).
fn commands() -> Vec<clap::Command> {
    use hypoid::{bench, cli, continuation, figure, map, reproduce, trace, tui};
    let named =
        |name: &'static str, f: fn(clap::Command) -> clap::Command| f(clap::Command::new(name));
    vec![
        named("tui", tui::TuiOptions::augment_args),
        named("sweep", cli::SweepCmd::augment_args),
        named("continue", continuation::ContinueCmd::augment_args),
        named("boundaries", continuation::BoundariesCmd::augment_args),
        named("map", map::MapCmd::augment_args),
        named("merge", map::MergeCmd::augment_args),
        named("figure", figure::FigureCmd::augment_args),
        named("trace", trace::TraceCmd::augment_args),
        named("bench", bench::BenchCmd::augment_args),
        named("reproduce", reproduce::ReproduceCmd::augment_args),
    ]
}

/// Subcommands with no options of their own beyond these (no numbers).
const WITHOUT_NUMBERS: [&str; 4] = ["presets", "completions", "man", "help"];

/// Whether an argument's value is a number (its parser's type; `--settle`
/// is `auto` or a number).
fn takes_a_number(arg: &clap::Arg) -> bool {
    let t = arg.get_value_parser().type_id();
    [
        TypeId::of::<f64>(),
        TypeId::of::<u8>(),
        TypeId::of::<u16>(),
        TypeId::of::<u32>(),
        TypeId::of::<u64>(),
        TypeId::of::<usize>(),
        TypeId::of::<i64>(),
        TypeId::of::<hypoid_core::Settle>(),
    ]
    .iter()
    .any(|id| t == *id)
}

/// What a subcommand needs besides the flag under test to reach its checks.
fn required(sub: &str, out: &str) -> Vec<String> {
    let v: &[&str] = match sub {
        "trace" => &["--omega", "0.8"],
        "boundaries" => &["--param", "rk", "--from", "0.3", "--to", "1"],
        "map" => &["--y", "rk=1:1.1:0.1"],
        "figure" | "reproduce" => &["-o", out],
        _ => &[],
    };
    v.iter().map(|s| s.to_string()).collect()
}

/// Every option of every subcommand that takes a number takes `-1` and
/// `-1e-8` as its value (never clap's "unexpected argument '-1' found") and
/// refuses them with exit 2 and a message that names the flag.
#[test]
fn every_numeric_option_takes_a_negative_number_and_refuses_it_by_name() {
    let dir = scratch("negative");
    let out = dir.join("out.svg");
    let out = out.to_str().unwrap();
    // the binary's subcommands are all walked here
    let (_, help, _) = hypoid(&["--help"]);
    let listed: Vec<&str> = help
        .split("Commands:")
        .nth(1)
        .unwrap()
        .split("Options:")
        .next()
        .unwrap()
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    let walked: Vec<clap::Command> = commands();
    for name in &listed {
        assert!(
            walked.iter().any(|c| c.get_name() == *name) || WITHOUT_NUMBERS.contains(name),
            "subcommand {name} is not walked"
        );
    }
    let mut checked = 0;
    for cmd in &walked {
        let sub = cmd.get_name();
        for arg in cmd.get_arguments().filter(|a| takes_a_number(a)) {
            let long = format!("--{}", arg.get_long().expect("numeric options are long"));
            let mut args: Vec<String> = vec![sub.to_string()];
            let req = required(sub, out);
            // (a required flag under test is given -1 instead)
            let mut i = 0;
            while i < req.len() {
                if req[i] == long {
                    i += 2;
                    continue;
                }
                args.push(req[i].clone());
                i += 1;
            }
            for v in ["-1", "-1e-8"] {
                let mut args = args.clone();
                args.extend([long.clone(), v.into()]);
                let a: Vec<&str> = args.iter().map(String::as_str).collect();
                let (code, _, err) = hypoid(&a);
                assert!(!err.contains("unexpected argument"), "{a:?}: {err}");
                assert_eq!(code, 2, "{a:?}: {err}");
                assert!(err.contains(&long), "{a:?} does not name {long}: {err}");
            }
            checked += 1;
        }
    }
    // the explorer's options also stand without a subcommand
    let (code, _, err) = hypoid(&["--fps", "-1"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--fps"), "{err}");
    assert!(!out_exists(out), "nothing is written");
    // every subcommand has a few: sweep alone has 13
    assert!(checked > 40, "{checked} options checked");
}

fn out_exists(p: &str) -> bool {
    std::path::Path::new(p).exists()
}

/// The sweep's tolerance bounds hold for `continue` too: 0, NaN, 1 and
/// 1e-15 are refused naming --rtol and the bounds.
#[test]
fn every_tolerance_is_bounded_as_the_sweeps_is() {
    for v in ["0", "NaN", "1", "1e-15", "-1e-8"] {
        for sub in [&["continue"][..], &["sweep"], &["trace", "--omega", "0.8"]] {
            let mut a = sub.to_vec();
            a.extend(["--rtol", v]);
            let (code, out, err) = hypoid(&a);
            assert_eq!(code, 2, "{a:?}: {err}");
            assert!(err.contains("--rtol"), "{a:?}: {err}");
            assert!(err.contains("from 1e-14 to 1e-3"), "{a:?}: {err}");
            assert!(out.is_empty());
        }
    }
}

/// `boundaries` checks its step as `continue` does, and both refuse steps
/// too small for their range to get anywhere (1e-300 gave hundreds of
/// "closed" branches of one point repeated).
#[test]
fn steps_are_checked_in_both_commands_relative_to_the_range() {
    let curves = ["boundaries", "--param", "rk", "--from", "0.3", "--to", "1"];
    for v in ["0", "1e-300", "NaN", "-0.5", "inf"] {
        for sub in [&["continue"][..], &curves[..]] {
            let mut a = sub.to_vec();
            a.extend(["--max-step", v]);
            let (code, out, err) = hypoid(&a);
            assert_eq!(code, 2, "{a:?}: {err}");
            assert!(err.contains("--max-step"), "{a:?}: {err}");
            assert!(out.is_empty(), "{a:?}");
        }
    }
    // a millionth of the range: ω from 0.2 to 2 takes 1.8e-6, not 1e-6
    let (code, _, err) = hypoid(&["continue", "--max-step", "1e-6"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("at least 1.8e-6"), "{err}");
    // and the default suits any range: tp over 1e10 … 1e12 is not refused
    // for its step (it has nothing to continue instead)
    let (code, _, err) = hypoid(&[
        "continue",
        "-p",
        "table1-light",
        "--param",
        "tp",
        "--from",
        "1e10",
        "--to",
        "1e12",
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("no periodic start found"), "{err}");
}

/// A parameter the gear section derives is refused in every command that
/// sets one, naming the gear quantities that decide it: set on its own it
/// made a torque of 7,953 N report 41,580 N.
#[test]
fn a_derived_parameter_is_refused_naming_what_decides_it() {
    let gear = ["-p", "automotive-light"];
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["sweep", "--set", "tp=2.0", "--units", "si"],
            "the torque tp",
        ),
        (vec!["sweep", "--set", "rk=0.5"], "k2m or k1m"),
        (vec!["sweep", "--set", "zeta=0.1"], "zeta"),
        (vec!["sweep", "--set", "eta=0.5"], "lambda_pm"),
        (
            vec!["trace", "--omega", "0.8", "--set", "ea=0.1"],
            "ea (m) or b",
        ),
        (vec!["map", "--y", "rk=0.5:1:0.25"], "k2m or k1m"),
        (
            vec!["continue", "--param", "rk", "--from", "0.5", "--to", "1"],
            "k2m or k1m",
        ),
        (
            vec!["boundaries", "--param", "tp", "--from", "0.5", "--to", "1"],
            "the torque tp",
        ),
    ];
    for (mut a, says) in cases {
        a.splice(1..1, gear);
        let (code, out, err) = hypoid(&a);
        assert_eq!(code, 2, "{a:?}: {err}");
        assert!(
            err.contains("derived from the preset's gear section"),
            "{a:?}: {err}"
        );
        assert!(err.contains(says), "{a:?}: {err}");
        assert!(out.is_empty());
    }
    // a parameter the gear section does not decide is the user's to set
    let (code, _, err) = hypoid(&[
        "sweep",
        "-p",
        "automotive-light",
        "--set",
        "k1a=0.1",
        "--from",
        "0.5",
        "--to",
        "0.6",
        "--step",
        "0.1",
    ]);
    assert_eq!(code, 0, "{err}");
    // and without a gear section rk is anyone's
    let (code, _, err) = hypoid(&[
        "sweep", "--set", "rk=0.5", "--from", "0.5", "--to", "0.6", "--step", "0.1",
    ]);
    assert_eq!(code, 0, "{err}");
}

/// Nothing to continue is not a silent success: the CSV header (or a JSON
/// document with no points) is written, stderr says why, and the exit code
/// is 1.
#[test]
fn nothing_to_continue_writes_the_header_says_why_and_exits_1() {
    let undamped = [
        "continue",
        "-p",
        "table1-light",
        "--set",
        "zeta=0",
        "--from",
        "1",
        "--to",
        "1.1",
    ];
    let (code, out, err) = hypoid(&undamped);
    assert_eq!(code, 1, "{err}");
    assert_eq!(out.lines().count(), 1, "{out}");
    assert!(out.starts_with("branch,index,omega,f_rms,"), "{out}");
    assert!(err.contains("no periodic start found: "), "{err}");
    let mut json = undamped.to_vec();
    json.extend(["-f", "json"]);
    let (code, out, _) = hypoid(&json);
    assert_eq!(code, 1);
    let doc: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(doc["points"], serde_json::json!([]));
    assert_eq!(doc["meta"]["extra"]["param"], "omega");
    // the linear model has no events: nothing for boundaries either
    let (code, out, err) = hypoid(&[
        "boundaries",
        "--set",
        "model=ltv",
        "--param",
        "rk",
        "--from",
        "0.3",
        "--to",
        "1",
    ]);
    assert_eq!(code, 1, "{err}");
    assert_eq!(
        out,
        "curve,kind,omega,rk,p_min,other_multiplier,joins_stable\n"
    );
    assert!(err.contains("no event to continue"), "{err}");
    assert!(err.contains("fold, period_doubling or grazing"), "{err}");
}

/// `--max-points` is a most per branch, also for a branch traced both ways
/// from a sweep's point, and a branch cut there says so.
#[test]
fn a_branch_keeps_to_its_cap_on_points_and_says_it_was_cut() {
    let (code, out, err) = hypoid(&[
        "continue",
        "-p",
        "fig03",
        "--from",
        "0.6",
        "--to",
        "0.9",
        "--max-points",
        "7",
    ]);
    assert_eq!(code, 0, "{err}");
    let mut per_branch = std::collections::BTreeMap::<&str, usize>::new();
    for row in out.lines().skip(1) {
        *per_branch
            .entry(row.split(',').next().unwrap())
            .or_default() += 1;
    }
    assert!(per_branch.len() > 1, "{out}");
    assert!(per_branch.values().all(|&n| n <= 7), "{per_branch:?}");
    assert!(err.contains("7 points, ended: max_points"), "{err}");
}

/// A run over its budget stops, keeps what it traced as valid output,
/// says why and exits 1.
#[test]
fn a_run_over_its_budget_stops_and_says_so() {
    let (code, out, err) = hypoid(&["continue", "-p", "fig03", "--max-evals", "100000"]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("ended: budget"), "{err}");
    assert!(err.contains("stopped at the budget of 100000"), "{err}");
    let rows: Vec<&str> = out.lines().collect();
    assert!(rows.len() > 1 && rows[0].starts_with("branch,index,omega,"));
    let columns = rows[0].split(',').count();
    assert!(rows.iter().all(|r| r.split(',').count() == columns));
    let (code, out, err) = hypoid(&[
        "boundaries",
        "-p",
        "fig02c",
        "--param",
        "rk",
        "--from",
        "0.3",
        "--to",
        "1",
        "--max-evals",
        "100000",
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("stopped at the budget"), "{err}");
    assert!(out.starts_with("curve,kind,omega,rk,"), "{out}");
}

/// A parameter the model ignores warns, as `--set` does.
#[test]
fn continuing_in_a_parameter_the_model_ignores_warns() {
    let (code, _, err) = hypoid(&[
        "continue",
        "--set",
        "model=ltv",
        "--param",
        "rk",
        "--from",
        "0.3",
        "--to",
        "1",
        "--max-points",
        "5",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("warning: --param rk: the ltv model ignores this parameter"),
        "{err}"
    );
    let (_, _, err) = hypoid(&[
        "boundaries",
        "--set",
        "model=ltv",
        "--param",
        "rk",
        "--from",
        "0.3",
        "--to",
        "1",
    ]);
    assert!(
        err.contains("warning: --param rk: the ltv model ignores"),
        "{err}"
    );
    // one it reads does not
    let (_, _, err) = hypoid(&[
        "continue",
        "--param",
        "rk",
        "--from",
        "0.3",
        "--to",
        "0.4",
        "--max-points",
        "3",
    ]);
    assert!(!err.contains("warning"), "{err}");
}

/// Options a mode would drop are refused, naming them.
#[test]
fn options_a_mode_ignores_are_refused() {
    for (a, says) in [
        (
            &["continue", "--param", "omega", "--omega", "0.5"][..],
            "--omega",
        ),
        (&["continue", "--omega", "0.5"], "--omega"),
        (
            &[
                "continue",
                "--param",
                "rk",
                "--from",
                "0.5",
                "--to",
                "1",
                "--ends-only",
            ],
            "--ends-only",
        ),
    ] {
        let (code, out, err) = hypoid(a);
        assert_eq!(code, 2, "{a:?}: {err}");
        assert!(err.contains(says), "{a:?}: {err}");
        assert!(out.is_empty());
    }
}

/// A boundary's parameter column prints the decimals its steps mean, as a
/// sweep's grid does: 0.1 + 0.02 is 0.12, not 0.12000000000000001.
#[test]
fn boundary_rows_print_the_parameters_decimals() {
    let (code, out, err) = hypoid(&[
        "boundaries",
        "-p",
        "fig02c",
        "--param",
        "rk",
        "--from",
        "0.1",
        "--to",
        "0.6",
        "--kinds",
        "fold",
    ]);
    assert_eq!(code, 0, "{err}");
    let rk: Vec<&str> = out
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(3).unwrap())
        .collect();
    assert_eq!(&rk[..3], ["0.1", "0.12", "0.15"], "{out}");
    assert!(rk.iter().all(|v| !v.contains("0000000")), "{rk:?}");
}

/// Progress goes to standard error where it is a terminal (a pseudo-terminal
/// here), and the summary after it; elsewhere only the summary.
#[test]
fn progress_shows_on_a_terminal_only() {
    use portable_pty::{CommandBuilder, PtySize, native_pty_system};
    use std::io::Read;
    let dir = scratch("progress");
    let file = dir.join("fig03.csv");
    let args = ["continue", "-p", "fig03", "-o", file.to_str().unwrap()];
    let pty = native_pty_system()
        .openpty(PtySize {
            rows: 24,
            cols: 120,
            pixel_width: 0,
            pixel_height: 0,
        })
        .unwrap();
    let mut cmd = CommandBuilder::new(env!("CARGO_BIN_EXE_hypoid"));
    cmd.args(args);
    cmd.env("TERM", "xterm-256color");
    let mut child = pty.slave.spawn_command(cmd).unwrap();
    drop(pty.slave);
    let mut reader = pty.master.try_clone_reader().unwrap();
    let seen = std::thread::spawn(move || {
        let mut all = Vec::new();
        let mut buf = [0u8; 4096];
        while let Ok(n) = reader.read(&mut buf) {
            if n == 0 {
                break;
            }
            all.extend_from_slice(&buf[..n]);
        }
        String::from_utf8_lossy(&all).into_owned()
    });
    let status = child.wait().unwrap();
    drop(pty.master);
    let seen = seen.join().unwrap();
    assert_eq!(status.exit_code(), 0, "{seen}");
    assert!(seen.contains("continue"), "{seen}");
    assert!(seen.contains(" points, "), "no progress line: {seen}");
    assert!(seen.contains("branch 0: "), "{seen}");
    // not a terminal: the summary alone
    let (code, _, err) = hypoid(&args);
    assert_eq!(code, 0);
    assert!(err.lines().all(|l| l.starts_with("branch ")), "{err}");
}
