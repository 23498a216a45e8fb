//! Attractors and basins against independent answers: every cell marched
//! on its own, random samples against the grid, the sweeps' and the
//! continuation's orbits at the frequency, a closed form, the sign of the
//! Lyapunov exponent, and what a cancel or a spent budget must leave.

use crate::util::common::case;
use hypoid_core::basin::{
    Attractor, AttractorKind, BasinSettings, Basins, Progress, basins, orbits_at_omega, samples,
    unstable_orbits,
};
use hypoid_core::{
    Branch, ContinuationSettings, Family, Grid, Params, Status, SweepSettings, branches_complete,
    collect_both,
};
use std::ops::ControlFlow;

mod along;
mod labels;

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
    let p = crate::util::common::linear_oscillator();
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
    // followed 8 periods only, most trajectories are identified on their
    // own: every cloud is matched to the first, one attractor still
    let short = BasinSettings {
        max_periods: 8,
        ..settings(2)
    };
    let b = grid_run(
        &params,
        &short,
        1.75,
        (g(-2.0, 8.0, 2.0), g(-6.0, 6.0, 2.0)),
        &[],
    );
    let alone = b.cells.iter().filter(|c| c.periods == 8).count();
    assert!(alone > 5, "{alone} trajectories identified");
    assert_eq!(
        b.attractors.len(),
        1,
        "{:?}",
        b.attractors.iter().map(|a| a.kind).collect::<Vec<_>>()
    );
    assert_eq!(b.attractors[0].kind, AttractorKind::Chaotic);
    assert!(b.cells.iter().all(|c| c.attractor == 0), "{:?}", b.cells);
}
