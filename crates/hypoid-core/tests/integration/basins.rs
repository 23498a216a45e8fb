//! Attractors and basins against independent answers: every cell marched
//! on its own, random samples against the grid, the sweeps' and the
//! continuation's orbits at the frequency, a closed form, the sign of the
//! Lyapunov exponent, and what a cancel or a spent budget must leave.

use crate::util::common::case;
use hypoid_core::basin::{
    Attractor, AttractorKind, BasinSettings, Basins, DIVERGED, NO_ATTRACTOR, Progress, basins,
    orbits_at_omega, samples, stability, unstable_orbits,
};
use hypoid_core::{
    Branch, ContinuationSettings, Family, Grid, Impact, Params, Status, SweepSettings, Variant,
    branches_complete, collect_both,
};
use std::ops::ControlFlow;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

fn g(from: f64, to: f64, step: f64) -> Grid {
    Grid { from, to, step }
}

fn settings(threads: usize) -> BasinSettings {
    BasinSettings {
        threads,
        ..BasinSettings::default()
    }
}

/// The basins on a grid, run to the end.
fn grid_run(
    params: &Params,
    s: &BasinSettings,
    omega: f64,
    pv: (Grid, Grid),
    others: &[Attractor],
) -> Basins {
    let mut on = |_: &Basins| ControlFlow::Continue(());
    let mut pr = Progress {
        cancel: &|| false,
        on_batch: &mut on,
    };
    basins(params, s, omega, pv, others, &mut pr)
}

fn sample_run(
    params: &Params,
    s: &BasinSettings,
    omega: f64,
    pv: (Grid, Grid),
    n: (usize, u64),
) -> Basins {
    let mut on = |_: &Basins| ControlFlow::Continue(());
    let mut pr = Progress {
        cancel: &|| false,
        on_batch: &mut on,
    };
    samples(params, s, omega, pv, n, &[], &mut pr)
}

/// The attracting ones, in their order.
fn attracting(b: &Basins) -> Vec<&Attractor> {
    b.attractors.iter().filter(|a| a.kind.attracts()).collect()
}

/// The F RMS of the up and the down sweep at `omega` (the preset's grid,
/// which holds it): an independent method for the orbits there.
fn sweeps_at(params: &Params, omega: f64) -> (f64, f64) {
    let (up, down) = collect_both(params, &SweepSettings::default());
    let at = |pts: &[hypoid_core::SweepPoint]| {
        let p = pts
            .iter()
            .find(|p| (p.omega - omega).abs() < 1e-9)
            .expect("ω on the sweep grid");
        assert_eq!(p.status, Status::Ok);
        p.metrics.f_rms
    };
    (at(&up), at(&down))
}

fn branches_of(params: &Params) -> Vec<Branch> {
    let cs = ContinuationSettings::default();
    branches_complete(
        &Family::in_omega(params, cs),
        &SweepSettings::default(),
        &|| false,
    )
    .0
}

/// The attractor a cell's label names, told apart by what it is (its F
/// RMS to 1e-6), not by its id; failures by their label.
fn identity(b: &Basins, label: i32) -> i64 {
    match b.attractor(label) {
        Some(a) => (a.metrics.f_rms * 1e6).round() as i64,
        None => i64::from(label),
    }
}

fn fig03_box() -> (Grid, Grid) {
    (g(-2.0, 8.0, 0.5), g(-6.0, 6.0, 0.5))
}

#[test]
fn early_termination_changes_no_label() {
    let params = case("fig03");
    let early = grid_run(&params, &settings(2), 0.85, fig03_box(), &[]);
    let alone = BasinSettings {
        early: false,
        ..settings(2)
    };
    let reference = grid_run(&params, &alone, 0.85, fig03_box(), &[]);
    assert_eq!(early.cells.len(), 21 * 25);
    let same = early
        .cells
        .iter()
        .zip(&reference.cells)
        .filter(|(a, b)| identity(&early, a.attractor) == identity(&reference, b.attractor))
        .count();
    let share = same as f64 / early.cells.len() as f64;
    assert!(share >= 0.99, "{same} of {} cells agree", early.cells.len());
    // and early termination is what makes it fast: most cells stop at once
    assert!(
        early.work.rhs_evals * 2 < reference.work.rhs_evals,
        "{} against {}",
        early.work.rhs_evals,
        reference.work.rhs_evals
    );
}

#[test]
fn grid_and_sample_fractions_agree_and_threads_change_nothing() {
    let params = case("fig03");
    let pv = (g(-2.0, 8.0, 0.1), g(-6.0, 6.0, 0.1));
    let grid = grid_run(&params, &settings(2), 0.85, pv, &[]);
    let one = sample_run(&params, &settings(1), 0.85, pv, (1500, 7));
    let two = sample_run(&params, &settings(2), 0.85, pv, (1500, 7));
    assert_eq!(one.cells, two.cells);
    assert_eq!(one.attractors, two.attractors);
    assert_eq!(attracting(&grid).len(), 2);
    assert_eq!(attracting(&one).len(), 2);
    for a in attracting(&grid) {
        let b = attracting(&one)
            .into_iter()
            .find(|b| (b.metrics.f_rms - a.metrics.f_rms).abs() < 1e-6)
            .expect("the same attractor among the samples");
        let bound = 3.0 * a.fraction_se.hypot(b.fraction_se);
        assert!(
            (a.fraction - b.fraction).abs() <= bound,
            "F RMS {}: grid {} ± {}, samples {} ± {}",
            a.metrics.f_rms,
            a.fraction,
            a.fraction_se,
            b.fraction,
            b.fraction_se
        );
    }
    let g1 = grid_run(&params, &settings(1), 0.85, fig03_box(), &[]);
    let g2 = grid_run(&params, &settings(2), 0.85, fig03_box(), &[]);
    assert_eq!(g1.cells, g2.cells);
    assert_eq!(g1.attractors, g2.attractors);
}

/// Exactly the two stable orbits the sweeps land on (F RMS to 1e-6), and
/// the saddle between them: one multiplier outside the unit circle, its
/// F RMS between theirs (the middle branch of the fold's S), fraction 0.
fn census(name: &str, omega: f64, saddle_f_rms: Option<f64>) {
    let params = case(name);
    let (up, down) = sweeps_at(&params, omega);
    assert!(
        (up - down).abs() > 0.1,
        "{name}: ω = {omega} is in a coexistence band"
    );
    let branches = branches_of(&params);
    let orbits = orbits_at_omega(&branches, &params, omega, &ContinuationSettings::default());
    let others = unstable_orbits(&orbits);
    let pv = (g(-2.0, 8.0, 0.25), g(-6.0, 6.0, 0.25));
    let b = grid_run(&params, &settings(2), omega, pv, &others);
    let stable = attracting(&b);
    assert_eq!(
        stable.len(),
        2,
        "{name}: {:?}",
        stable.iter().map(|a| a.metrics.f_rms).collect::<Vec<_>>()
    );
    for want in [up, down] {
        assert!(
            stable
                .iter()
                .any(|a| a.kind == AttractorKind::Periodic && (a.metrics.f_rms - want).abs() < 1e-6),
            "{name}: no attractor of F RMS {want}: {:?}",
            stable.iter().map(|a| a.metrics.f_rms).collect::<Vec<_>>()
        );
    }
    let saddles: Vec<&Attractor> = b
        .attractors
        .iter()
        .filter(|a| a.kind == AttractorKind::Saddle)
        .collect();
    assert_eq!(saddles.len(), 1, "{name}: {:?}", b.attractors);
    let s = saddles[0];
    let outside = s
        .floquet
        .expect("an orbit's multipliers")
        .multipliers
        .iter()
        .filter(|(re, im)| re.hypot(*im) > 1.0)
        .count();
    assert_eq!(outside, 1, "{name}: {:?}", s.floquet);
    let f = s.metrics.f_rms;
    assert!(
        f > up.min(down) && f < up.max(down),
        "{name}: saddle F RMS {f}"
    );
    if let Some(want) = saddle_f_rms {
        assert!(
            (f - want).abs() < 1e-3,
            "{name}: saddle F RMS {f}, the issue's {want}"
        );
    }
    assert!(s.fraction == 0.0 && s.branch.is_some());
    let total: f64 = stable.iter().map(|a| a.fraction).sum();
    assert!(
        (total - 1.0).abs() < 1e-12,
        "{name}: fractions sum to {total}"
    );
}

#[test]
fn fig03_at_0_85_has_the_two_sweep_orbits_and_the_saddle() {
    census("fig03", 0.85, Some(1.429));
}

#[test]
fn table1_heavy_at_0_91_has_the_two_sweep_orbits_and_the_saddle() {
    census("table1-heavy", 0.91, None);
}

#[test]
fn the_ltv_counterpart_has_one_attractor_the_sweeps() {
    let params = case("fig03").ltv_counterpart();
    let (up, down) = sweeps_at(&params, 0.85);
    assert!(
        (up - down).abs() < 1e-6 * up,
        "a linear case has one response: {up}, {down}"
    );
    let b = grid_run(&params, &settings(2), 0.85, fig03_box(), &[]);
    assert_eq!(b.attractors.len(), 1, "{:?}", b.attractors);
    let a = &b.attractors[0];
    assert_eq!(a.kind, AttractorKind::Periodic);
    assert_eq!(a.fraction, 1.0);
    assert!(
        (a.metrics.f_rms - up).abs() < 1e-6,
        "{} against {up}",
        a.metrics.f_rms
    );
}

/// A time-invariant linear oscillator (no mesh stiffness variation): the
/// harmonic response's closed form.
#[test]
fn a_linear_oscillator_has_one_attractor_its_closed_form() {
    let p = Params {
        model: Variant::Ltv,
        k1a: 0.0,
        k2a: 0.0,
        lambda_pa: 0.0,
        lambda_ga: 0.0,
        ..Params::default()
    };
    let w = 0.7;
    let amp = w * w * p.ea / ((1.0 - w * w).powi(2) + (2.0 * p.zeta * w).powi(2)).sqrt();
    let f_rms = amp / 2f64.sqrt() * (1.0 + (2.0 * p.zeta * w).powi(2)).sqrt();
    let b = grid_run(
        &p,
        &settings(1),
        w,
        (g(-4.0, 6.0, 1.0), g(-5.0, 5.0, 1.0)),
        &[],
    );
    assert_eq!(b.attractors.len(), 1, "{:?}", b.attractors);
    let a = &b.attractors[0];
    assert_eq!(
        (a.kind, a.period, a.fraction),
        (AttractorKind::Periodic, Some(1), 1.0)
    );
    assert!(
        (a.metrics.f_rms - f_rms).abs() < 1e-6 * f_rms,
        "{} against {f_rms}",
        a.metrics.f_rms
    );
}

#[test]
fn fig05d_at_1_75_is_one_chaotic_attractor() {
    let params = case("fig05d");
    let b = grid_run(
        &params,
        &settings(2),
        1.75,
        (g(-2.0, 8.0, 2.0), g(-6.0, 6.0, 2.0)),
        &[],
    );
    let stable = attracting(&b);
    assert_eq!(stable.len(), 1, "{:?}", b.attractors);
    let a = stable[0];
    assert_eq!(a.kind, AttractorKind::Chaotic);
    let l = a.lyapunov.expect("a chaotic attractor's exponents");
    assert!(l.largest > 2.0 * l.error, "λ1 {} ± {}", l.largest, l.error);
    assert!(a.strobe.len() > 100, "a cloud of strobe points");
}

/// Labels that are not attractors are counted in no attractor's fraction:
/// the fractions add up to the share of cells that reached one.
fn fractions_leave_out_failures(b: &Basins) {
    let n = b.cells.len() as f64;
    let reached = b.cells.iter().filter(|c| c.attractor >= 0).count() as f64;
    let total: f64 = b.attractors.iter().map(|a| a.fraction).sum();
    assert!(
        (total - reached / n).abs() < 1e-12,
        "{total} against {}",
        reached / n
    );
}

#[test]
fn a_spent_budget_is_unknown_and_a_blown_up_state_diverged() {
    let params = case("fig03");
    // No periods to follow and too few evaluations to settle: nothing is
    // identified.
    let starved = BasinSettings {
        max_periods: 0,
        sweep: SweepSettings {
            max_evals: 2_000,
            ..SweepSettings::default()
        },
        ..settings(1)
    };
    let b = grid_run(
        &params,
        &starved,
        0.85,
        (g(-2.0, 8.0, 5.0), g(-6.0, 6.0, 6.0)),
        &[],
    );
    assert!(
        b.cells.iter().all(|c| c.attractor == NO_ATTRACTOR),
        "{:?}",
        b.cells
    );
    assert!(b.attractors.is_empty());
    fractions_leave_out_failures(&b);
    // Initial states beyond what the integrator accepts (|x| < 1e8) diverge;
    // a box straddling that bound has both.
    let pv = (g(-4.0, 8.0, 4.0), g(-2e8, 2e8, 1e8));
    let b = grid_run(&params, &settings(1), 0.85, pv, &[]);
    for c in &b.cells {
        if c.v0.abs() > 1.5e8 {
            assert_eq!(c.attractor, DIVERGED, "{c:?}");
        }
    }
    assert!(b.cells.iter().any(|c| c.attractor >= 0));
    fractions_leave_out_failures(&b);
}

#[test]
fn a_cancel_leaves_whole_batches() {
    let params = case("fig03");
    let batches = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let cancel = || stop.load(Ordering::Relaxed);
    let mut on = |_: &Basins| {
        if batches.fetch_add(1, Ordering::Relaxed) + 1 >= 3 {
            stop.store(true, Ordering::Relaxed);
        }
        ControlFlow::Continue(())
    };
    let mut pr = Progress {
        cancel: &cancel,
        on_batch: &mut on,
    };
    let b = basins(&params, &settings(2), 0.85, fig03_box(), &[], &mut pr);
    assert!(b.done < b.cells.len(), "{} of {}", b.done, b.cells.len());
    assert_eq!(
        batches.load(Ordering::Relaxed),
        3,
        "no batch after the cancel"
    );
    let done = b.cells.iter().filter(|c| c.is_done()).count();
    assert_eq!(
        done, b.done,
        "every cell of a whole batch, none of the next"
    );
    for c in b.cells.iter().filter(|c| !c.is_done()) {
        assert_eq!(c.attractor, NO_ATTRACTOR);
    }
}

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
    let b = grid_run(
        &heavy,
        &settings(2),
        0.91,
        (g(-2.0, 8.0, 0.05), g(-6.0, 6.0, 0.06)),
        &[],
    );
    let dt = t.elapsed().as_secs_f64();
    eprintln!(
        "basins table1-heavy 0.91, {} cells, 2 threads: {dt:.3} s = {:.1}× the sweep; {:?}",
        b.cells.len(),
        dt / sweep,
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

#[test]
#[ignore = "profile"]
fn profile_samples() {
    use std::time::Instant;
    let fig03 = case("fig03");
    for w in [0.62, 0.7, 0.85, 0.95] {
        for threads in [1, 2] {
            let t = Instant::now();
            let b = sample_run(
                &fig03,
                &settings(threads),
                w,
                (g(-2.0, 8.0, 0.05), g(-6.0, 6.0, 0.05)),
                (1000, 1),
            );
            let dt = t.elapsed().as_secs_f64();
            let periods: u64 = b.cells.iter().map(|c| u64::from(c.periods)).sum();
            let maxed = b.cells.iter().filter(|c| c.periods >= 120).count();
            let zero = b.cells.iter().filter(|c| c.periods == 0).count();
            let mut hist = [0usize; 8];
            for c in &b.cells {
                hist[(c.periods as usize).min(127) / 16] += 1;
            }
            eprintln!(
                "ω {w} thr {threads}: {dt:.3} s, periods {periods}, maxed {maxed}, zero {zero}, rhs {}, hist16 {hist:?}, attractors {:?}",
                b.work.rhs_evals,
                b.attractors
                    .iter()
                    .map(|a| (a.kind, a.metrics.f_rms, a.fraction))
                    .collect::<Vec<_>>()
            );
        }
    }
}
