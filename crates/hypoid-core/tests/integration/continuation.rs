//! Continued branches against sweeps and closed forms.

use crate::util::common;
use common::*;
use hypoid_core::{
    ContinuationSettings, Direction, Grid, Status, SweepSettings, Variant, collect,
    stable_orbits_at,
};

/// Every periodic steady state a sweep lands on lies on a stable part of a
/// continued branch: corrected there at the sweep's ω, the same F RMS.
fn sweeps_lie_on_the_branches(name: &str, grid: Grid) {
    let params = case(name);
    let bs = continued(&params, grid.from, grid.to);
    let s = SweepSettings {
        grid,
        ..SweepSettings::default()
    };
    let cs = ContinuationSettings::default();
    let mut checked = 0;
    for dir in [Direction::Up, Direction::Down] {
        for p in collect(&params, &s, dir) {
            if p.status != Status::Ok || p.period != Some(1) {
                continue;
            }
            let on: Vec<_> = bs
                .iter()
                .flat_map(|b| stable_orbits_at(b, &params, 1.0, p.omega, &cs))
                .collect();
            let close = |q: &hypoid_core::BranchPoint| {
                (q.metrics.f_rms - p.metrics.f_rms).abs() <= 1e-6 * p.metrics.f_rms
            };
            assert!(
                on.iter().any(close),
                "{name}: ω = {} {:?}, F rms {}: branches give {:?}",
                p.omega,
                dir,
                p.metrics.f_rms,
                on.iter().map(|q| q.metrics.f_rms).collect::<Vec<_>>()
            );
            checked += 1;
        }
    }
    assert!(checked > 20, "{name}: only {checked} points checked");
}

#[test]
fn the_heavy_load_sweeps_lie_on_the_stable_branches() {
    let grid = Grid {
        from: 0.2,
        to: 2.0,
        step: 0.05,
    };
    sweeps_lie_on_the_branches("table1-heavy", grid);
}

#[test]
fn the_light_load_sweeps_lie_on_the_stable_branches() {
    let grid = Grid {
        from: 0.2,
        to: 2.0,
        step: 0.05,
    };
    sweeps_lie_on_the_branches("fig03", grid);
}

#[test]
fn the_fig05d_sweeps_lie_on_the_stable_branches() {
    let grid = Grid {
        from: 0.2,
        to: 2.0,
        step: 0.05,
    };
    sweeps_lie_on_the_branches("fig05d", grid);
}

/// The paper: without backlash the response has no jump (Fig. 12a), and a
/// linear system has no fold at all.
#[test]
fn no_folds_without_backlash() {
    for (name, model) in [("fig12a", None), ("fig03", Some(Variant::Ltv))] {
        let mut p = case(name);
        if let Some(m) = model {
            p.model = m;
        }
        let bs = continued(&p, 0.2, 2.0);
        assert_eq!(bs.len(), 1, "{name}");
        assert!(folds(&bs).is_empty(), "{name} {model:?}: {:?}", folds(&bs));
        assert!(
            bs[0].points.iter().all(hypoid_core::BranchPoint::stable),
            "{name}"
        );
    }
}

/// p'' + 2ζp' + p = f(t): the period map's multipliers are
/// e^{(−ζ ± i√(1−ζ²))T}, of modulus e^{−ζT}, T = 2π/ω.
#[test]
fn a_linear_oscillators_multipliers_are_exp_minus_zeta_t() {
    let p = crate::util::common::linear_oscillator();
    let bs = continued(&p, 0.3, 1.8);
    let (mut n, mut worst) = (0, 0.0f64);
    for q in bs.iter().flat_map(|b| &b.points) {
        let t = 2.0 * std::f64::consts::PI / q.mu;
        let want = (-p.zeta * t).exp();
        let got = q.floquet.max_modulus();
        worst = worst.max((got - want).abs() / want);
        n += 1;
    }
    // Φ rides along the state's steps without error control of its own
    // (rtol = atol = 1e-8 on p and v): measured 3.7e-5 at worst, at ω = 0.3
    assert!(worst < 1e-4, "worst relative error {worst:e}");
    assert!(n > 20);
}
