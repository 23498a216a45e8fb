//! The inputs of `continue`, `boundaries` and every numeric option of every
//! subcommand: each refused with its own check naming the flag, derived
//! parameters refused, nothing to continue said and exit 1, end reasons
//! that are true, a budget that stops a run, options a mode ignores refused,
//! progress on a terminal.

mod options;
mod progress;
use crate::util::run;
use run::hypoid;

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
    // the computed points: an event's row, between two of them, has no index
    for row in out.lines().skip(1) {
        let mut cells = row.split(',');
        let (branch, index) = (cells.next().unwrap(), cells.next().unwrap());
        if !index.is_empty() {
            *per_branch.entry(branch).or_default() += 1;
        }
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
