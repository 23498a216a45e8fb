//! The real binary's continuation commands, as a script would drive them:
//! `continue` along ω and a parameter, `boundaries` in a second one.

use crate::util::run;
use run::hypoid;

#[test]
fn continue_traces_the_s_curve_of_the_hysteresis_region() {
    let (code, out, err) = hypoid(&["continue", "--preset", "fig03", "--to", "1.0"]);
    assert_eq!(code, 0, "{err}");
    let header = out.lines().next().unwrap();
    assert_eq!(
        header,
        "branch,index,omega,f_rms,f_mean,f_max,f_min,p_rms,p_mean,p_max,p_min,impact,period,max_multiplier,stable,event"
    );
    // an unstable middle branch between two folds
    assert!(
        out.lines().any(|l| l.contains(",false,")),
        "no unstable point"
    );
    assert!(out.matches(",fold").count() >= 2, "{err}");
    assert!(err.contains("fold at omega = 0.77"), "{err}");
    let (code, _, err) = hypoid(&["continue", "--param", "rk"]);
    assert_eq!(code, 2);
    assert!(err.contains("--from"), "{err}");
    let (code, _, err) = hypoid(&["continue", "--param", "rkk"]);
    assert_eq!(code, 2);
    assert!(err.contains("omega or one of"), "{err}");
}

#[test]
fn continue_refuses_a_range_the_parameter_cannot_take() {
    // negative numbers are values, and eta must stay > 0
    let (code, _, err) = hypoid(&["continue", "--param", "eta", "--from", "-1", "--to", "1"]);
    assert_eq!(code, 2);
    assert!(err.contains("--from -1") && err.contains("eta"), "{err}");
    let (code, out, err) = hypoid(&[
        "continue", "--preset", "fig03", "--param", "zeta", "--from", "0.02", "--to", "0.1",
        "--omega", "0.8",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.lines()
            .next()
            .unwrap()
            .starts_with("branch,index,zeta,")
    );
}

#[test]
fn boundaries_continue_the_events_in_a_second_parameter() {
    let (code, out, err) = hypoid(&[
        "boundaries",
        "--preset",
        "fig02c",
        "--param",
        "rk",
        "--from",
        "0.25",
        "--to",
        "1",
        "--kinds",
        "fold",
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(
        out.lines().next().unwrap(),
        "curve,kind,omega,rk,p_min,other_multiplier,joins_stable"
    );
    assert!(out.lines().skip(1).all(|l| l.contains(",fold,")), "{out}");
    assert!(err.contains("fold from ω = 0.77"), "{err}");
    let (code, _, err) = hypoid(&[
        "boundaries",
        "--param",
        "omega",
        "--from",
        "0.3",
        "--to",
        "1",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("model parameter"), "{err}");
    let (code, _, _) = hypoid(&[
        "boundaries",
        "--param",
        "rk",
        "--from",
        "0.3",
        "--to",
        "1",
        "--kinds",
        "end",
    ]);
    assert_eq!(code, 2);
}

/// The hardening fold pair of fig02c is born at a cusp inside the range: its
/// row in the events names both parameters, `--events FILE` and `-f events`
/// write the same, and a descending range traces its curves as far.
#[test]
fn boundaries_events_name_the_cusp_of_the_fold_pair() {
    let file = run::scratch("events").join("events.csv");
    let args = ["boundaries", "--preset", "fig02c", "--param", "rk"];
    let range = ["--from", "0.25", "--to", "2"];
    let events = ["--events", file.to_str().unwrap(), "-f", "events"];
    let (code, out, err) = hypoid(&[&args[..], &range, &events].concat());
    assert_eq!(code, 0, "{err}");
    assert_eq!(std::fs::read_to_string(&file).unwrap(), out);
    let mut lines = out.lines();
    assert_eq!(
        lines.next().unwrap(),
        "branch,kind,omega,rk,multiplier_re,multiplier_im,p_min,stable_before,stable_after"
    );
    let cusp: Vec<f64> = lines
        .map(|l| l.split(',').collect::<Vec<_>>())
        .filter(|c| c[1] == "cusp")
        .map(|c| c[3].parse().unwrap())
        .collect();
    assert!(cusp.len() == 1 && cusp[0] > 0.25 && cusp[0] < 1.0, "{out}");
    assert!(err.contains("cusp at ω = 0.7"), "{err}");
    // descending: every curve from one end of the range to the other
    let (code, out, err) = hypoid(&[&args[..], &["--from", "2", "--to", "0.25"]].concat());
    assert_eq!(code, 0, "{err}");
    for c in 0..7 {
        let rows = out
            .lines()
            .filter(|l| l.starts_with(&format!("{c},")))
            .count();
        assert!(rows >= 10, "curve {c}: {rows} rows\n{err}");
    }
}
