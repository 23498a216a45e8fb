//! `continue`'s events where they are: in the branches' CSV each event is a
//! row of its own (no index) between the computed points it lies between,
//! and `--events FILE` lists the same events, one row each.

use crate::util::run::{hypoid, scratch};

#[test]
fn each_event_is_a_row_between_its_neighbours_and_in_the_events_file() {
    let events = scratch("events").join("events.csv");
    let (code, out, err) = hypoid(&[
        "continue",
        "--preset",
        "fig03",
        "--to",
        "1.0",
        "--events",
        events.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let rows: Vec<Vec<&str>> = out
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    let (branch, index, omega, event) = (0, 1, 2, rows[0].len() - 1);
    let mut event_rows = 0;
    for (k, r) in rows.iter().enumerate() {
        if !r[index].is_empty() {
            continue;
        }
        event_rows += 1;
        // between two computed points of its own branch
        let before = rows[..k]
            .iter()
            .rev()
            .find(|q| !q[index].is_empty())
            .unwrap();
        let after = rows[k..].iter().find(|q| !q[index].is_empty()).unwrap();
        assert_eq!(before[branch], r[branch]);
        assert_eq!(after[branch], r[branch]);
        let w = |q: &[&str]| q[omega].parse::<f64>().unwrap();
        let (lo, hi) = (w(before).min(w(after)), w(before).max(w(after)));
        // between them; but at a fold, where ω turns back, beyond both: it
        // is the extreme ω of that stretch of the branch
        let tol = 1e-9;
        let ok = if r[event] == "fold" {
            w(r) >= hi - tol || w(r) <= lo + tol
        } else {
            lo - tol <= w(r) && w(r) <= hi + tol
        };
        assert!(ok, "{} at {} against {lo} and {hi}", r[event], w(r));
    }
    assert!(event_rows >= 2, "{out}");
    let listed = std::fs::read_to_string(&events).unwrap();
    let mut lines = listed.lines();
    assert_eq!(
        lines.next(),
        Some("branch,kind,omega,multiplier_re,multiplier_im,p_min,stable_before,stable_after")
    );
    // the same events, less the branch points (points of the branch)
    let listed: Vec<&str> = lines.filter(|l| !l.contains(",branch_point,")).collect();
    assert_eq!(listed.len(), event_rows, "{out}\n{listed:?}");
    // a fold joins a stable part to an unstable one; its multiplier is +1
    let fold = listed.iter().find(|l| l.contains(",fold,")).unwrap();
    let f: Vec<&str> = fold.split(',').collect();
    assert!((f[3].parse::<f64>().unwrap() - 1.0).abs() < 1e-4, "{fold}");
    assert_ne!(f[6], f[7], "{fold}");
}
