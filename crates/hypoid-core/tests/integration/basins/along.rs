//! Basin stability along ω, and the times of the speed table.

use super::{branches_of, g, settings};
use crate::util::common::case;
use hypoid_core::basin::{Attractor, Basins, Progress, basins, orbits_at_omega, stability};
use hypoid_core::{ContinuationSettings, Impact, SweepSettings, collect_both};
use std::ops::ControlFlow;

#[test]
fn stability_follows_the_branches_through_the_coexistence_band() {
    let params = case("fig03");
    let branches = branches_of(&params);
    let cs = ContinuationSettings::default();
    let omegas = [0.80, 0.84, 0.86, 0.90];
    let mut pieces = Vec::new();
    let (up, down) = collect_both(&params, &SweepSettings::default());
    let f_at = |pts: &[hypoid_core::SweepPoint], w: f64| {
        pts.iter()
            .find(|p| (p.omega - w).abs() < 1e-9)
            .unwrap()
            .metrics
            .f_rms
    };
    let rows = stability(
        &params,
        &settings(2),
        &omegas,
        (g(-2.0, 8.0, 0.1), g(-6.0, 6.0, 0.1)),
        (300, 11),
        (&branches, &cs),
        &|| false,
        &mut |_| ControlFlow::Continue(()),
    );
    for w in omegas {
        let at: Vec<&Attractor> = rows
            .iter()
            .filter(|r| r.omega == w)
            .map(|r| &r.attractor)
            .collect();
        let both = (f_at(&up, w) - f_at(&down, w)).abs() > 1e-6;
        if both {
            assert_eq!(at.len(), 2, "ω = {w}: {at:?}");
            let (a, b) = (at[0].branch, at[1].branch);
            assert!(
                a.is_some() && b.is_some() && a != b,
                "ω = {w}: branches {a:?} {b:?}"
            );
        } else {
            assert_eq!(at.len(), 1, "ω = {w}: {at:?}");
            assert_eq!(at[0].fraction, 1.0, "ω = {w}");
        }
        // each on its piece of branch: that piece's orbit at ω is it, and stable
        let orbits = orbits_at_omega(&branches, &params, w, &cs);
        for a in &at {
            let on: Vec<_> = orbits
                .iter()
                .filter(|o| Some(o.piece) == a.branch)
                .collect();
            assert_eq!(on.len(), 1, "ω = {w}: piece {:?}", a.branch);
            assert!(on[0].point.stable());
            assert!(
                (on[0].point.metrics.f_rms - a.metrics.f_rms).abs() < 1e-6,
                "ω = {w}: F RMS {} against its piece's {}",
                a.metrics.f_rms,
                on[0].point.metrics.f_rms
            );
        }
        pieces.push((
            w,
            at.iter().map(|a| (a.impact, a.branch)).collect::<Vec<_>>(),
        ));
    }
    // followed along ω by the piece: the double-sided orbit at 0.84 and
    // 0.86 is one attractor, and so is the single-sided one
    let piece_of = |w: f64, impact: Impact| {
        pieces
            .iter()
            .find(|(x, _)| *x == w)
            .and_then(|(_, at)| at.iter().find(|(i, _)| *i == impact))
            .map(|(_, b)| *b)
    };
    for impact in [Impact::Double, Impact::Single] {
        let (a, b) = (piece_of(0.84, impact), piece_of(0.86, impact));
        assert!(
            a.is_some() && a == b,
            "{impact:?}: pieces {a:?} {b:?} ({pieces:?})"
        );
    }
}

/// The frequencies are shared out over the threads: the same rows on 1
/// and 3 threads.
#[test]
fn stability_is_the_same_on_any_thread_count() {
    let params = case("fig03");
    let branches = branches_of(&params);
    let cs = ContinuationSettings::default();
    let run = |threads: usize| {
        stability(
            &params,
            &settings(threads),
            &[0.80, 0.84, 0.86, 0.90],
            (g(-2.0, 8.0, 0.1), g(-6.0, 6.0, 0.1)),
            (60, 3),
            (&branches, &cs),
            &|| false,
            &mut |_| ControlFlow::Continue(()),
        )
    };
    let one = run(1);
    assert!(one.len() >= 4);
    assert_eq!(one, run(3));
}

/// Times for the speed table (run with `--ignored --nocapture`;
/// no assertion on time).
#[test]
#[ignore = "timing: run on purpose"]
fn speed_of_the_basins_and_the_stability() {
    use std::time::Instant;
    let heavy = case("table1-heavy");
    let t = Instant::now();
    let (_up, _down) = collect_both(
        &heavy,
        &SweepSettings {
            grid: g(0.2, 2.0, 0.005),
            ..SweepSettings::default()
        },
    );
    let sweep = t.elapsed().as_secs_f64();
    eprintln!("sweep of table1-heavy, 0.005 (722 points): {sweep:.4} s");
    let t = Instant::now();
    let mut first = None;
    let mut on = |b: &Basins| {
        if first.is_none() && b.done >= 16 {
            first = Some(t.elapsed().as_secs_f64());
        }
        ControlFlow::Continue(())
    };
    let mut pr = Progress {
        cancel: &|| false,
        on_batch: &mut on,
    };
    let pv = (g(-2.0, 8.0, 0.05), g(-6.0, 6.0, 0.06));
    let b = basins(&heavy, &settings(2), 0.91, pv, &[], &mut pr);
    let dt = t.elapsed().as_secs_f64();
    eprintln!(
        "basins table1-heavy 0.91, {} cells, 2 threads: {dt:.3} s = {:.1}× the sweep \
         (the first 16 cells: {:.4} s = {:.1}×); {:?}",
        b.cells.len(),
        dt / sweep,
        first.unwrap_or(f64::NAN),
        first.unwrap_or(f64::NAN) / sweep,
        b.attractors
            .iter()
            .map(|a| (a.metrics.f_rms, a.fraction))
            .collect::<Vec<_>>()
    );
    let fig03 = case("fig03");
    let t = Instant::now();
    let branches = branches_of(&fig03);
    let tb = t.elapsed().as_secs_f64();
    let omegas: Vec<f64> = (0..=40).map(|i| g(0.6, 1.0, 0.01).omega(i)).collect();
    let t = Instant::now();
    let rows = stability(
        &fig03,
        &settings(2),
        &omegas,
        (g(-2.0, 8.0, 0.05), g(-6.0, 6.0, 0.05)),
        (1000, 1),
        (&branches, &ContinuationSettings::default()),
        &|| false,
        &mut |_| ControlFlow::Continue(()),
    );
    let dt = t.elapsed().as_secs_f64();
    eprintln!(
        "stability fig03 0.6–1.0 / 0.01, 1000 samples, 2 threads: {dt:.3} s = {:.1}× the sweep (branches {tb:.3} s more); {} rows",
        dt / sweep,
        rows.len()
    );
    for r in &rows {
        eprintln!(
            "  {:.2} branch {:?} F RMS {:.6} {:?} {:.3}",
            r.omega,
            r.attractor.branch,
            r.attractor.metrics.f_rms,
            r.attractor.impact,
            r.attractor.fraction
        );
    }
}
