//! Newton shooting with Floquet stability: the same sweep as time-marching.

use hypoid_core::Gear;
use hypoid_core::Preset;
use hypoid_core::Work;
use hypoid_core::period_map;
use hypoid_core::{Direction, Floquet, Grid, Method, Settle, SolvedBy, Status, SweepSettings};

/// Central differences of the period map against its monodromy matrix, on an
/// orbit with drive and coast impacts; and without the saltation matrix the
/// monodromy is wrong.
#[test]
fn monodromy_matches_central_differences_only_with_saltation() {
    let (_, p) = Preset::load("fig03").unwrap();
    let s = SweepSettings {
        grid: Grid {
            from: 0.7,
            to: 0.8,
            step: 0.05,
        },
        ..SweepSettings::default()
    };
    let pts = hypoid_core::collect(&p.params, &s, Direction::Up);
    let end = pts.last().unwrap();
    assert_eq!(
        end.impact,
        hypoid_core::Impact::Double,
        "the test needs switching events"
    );
    let gear = Gear::new(&p.params, end.omega);
    let tol = hypoid_core::Tolerances {
        rtol: 1e-12,
        atol: 1e-12,
    };
    let x = [end.end.p, end.end.v];
    let mut w = Work::default();
    let with = period_map(&gear, tol, (x, 1), true, &mut w, &mut ())
        .unwrap()
        .phi;
    let without = period_map(&gear, tol, (x, 1), false, &mut w, &mut ())
        .unwrap()
        .phi;
    let h = 1e-6;
    let mut worst_with: f64 = 0.0;
    let mut worst_without: f64 = 0.0;
    for j in 0..2 {
        let mut xp = x;
        let mut xm = x;
        xp[j] += h;
        xm[j] -= h;
        let fp = period_map(&gear, tol, (xp, 1), true, &mut w, &mut ())
            .unwrap()
            .end;
        let fm = period_map(&gear, tol, (xm, 1), true, &mut w, &mut ())
            .unwrap()
            .end;
        for i in 0..2 {
            let fd = (fp[i] - fm[i]) / (2.0 * h);
            worst_with = worst_with.max((with[i][j] - fd).abs() / (1.0 + fd.abs()));
            worst_without = worst_without.max((without[i][j] - fd).abs() / (1.0 + fd.abs()));
        }
    }
    assert!(worst_with < 1e-5, "monodromy off by {worst_with}");
    assert!(
        worst_without > 1e-2,
        "saltation made no difference ({worst_without})"
    );
}

/// The linear oscillator's monodromy is exp(A·T): multipliers of modulus e^{−ζT}.
#[test]
fn linear_oscillator_multipliers_have_the_closed_form_modulus() {
    let p = crate::util::common::linear_oscillator();
    for omega in [0.3, 1.0, 1.7] {
        let gear = Gear::new(&p, omega);
        let tol = hypoid_core::Tolerances {
            rtol: 1e-11,
            atol: 1e-11,
        };
        let pm = period_map(
            &gear,
            tol,
            ([3.0, 0.1], 1),
            true,
            &mut Work::default(),
            &mut (),
        )
        .unwrap();
        let f = Floquet::from_monodromy(pm.phi);
        let exact = (-p.zeta * 2.0 * std::f64::consts::PI / omega).exp();
        assert!(
            (f.max_modulus() - exact).abs() < 1e-7,
            "ω = {omega}: {} vs {exact}",
            f.max_modulus()
        );
        assert!(f.stable());
    }
}

#[test]
fn floquet_multipliers_of_known_matrices() {
    let f = Floquet::from_monodromy([[0.5, 0.0], [0.0, -0.9]]);
    assert!((f.max_modulus() - 0.9).abs() < 1e-15 && f.stable());
    let (c, s) = (0.3f64.cos(), 0.3f64.sin());
    let f = Floquet::from_monodromy([[1.1 * c, -1.1 * s], [1.1 * s, 1.1 * c]]);
    assert!((f.max_modulus() - 1.1).abs() < 1e-12 && !f.stable());
    assert!(
        f.multipliers[0].1 != 0.0,
        "a rotation has complex multipliers"
    );
}

/// Shooting and marching 600 periods give the same branch, impact class and
/// F RMS (1e-6) at every point where both find a periodic response from the
/// same start. (Out of a chaotic band the two leave from different states
/// of the attractor, and where orbits coexist, as period 1 and 2 on fig05d
/// at ω = 1.4, each may land on either.)
fn same_sweep_as_long_marching(name: &str, grid: Grid) {
    let (_, p) = Preset::load(name).unwrap();
    let shoot = SweepSettings {
        grid,
        method: Method::Shoot,
        ..SweepSettings::default()
    };
    let march = SweepSettings {
        grid,
        settle: Settle::Fixed(600),
        ..SweepSettings::default()
    };
    let (mut newton, mut compared, mut periodic) = (0, 0, 0);
    for dir in [Direction::Up, Direction::Down] {
        let a = hypoid_core::collect(&p.params, &shoot, dir);
        let b = hypoid_core::collect(&p.params, &march, dir);
        let mut same_start = true;
        for (x, y) in a.iter().zip(&b) {
            assert_eq!(x.status, Status::Ok);
            let both_periodic = x.period.is_some() && y.period.is_some();
            let from_same_start = same_start;
            same_start = (x.end.p - y.end.p).abs().max((x.end.v - y.end.v).abs()) < 1e-5;
            periodic += usize::from(both_periodic);
            if !both_periodic || !from_same_start {
                continue;
            }
            compared += 1;
            assert_eq!(x.impact, y.impact, "{name} ω = {} {dir:?}", x.omega);
            let rel = (x.metrics.f_rms - y.metrics.f_rms).abs() / y.metrics.f_rms;
            assert!(
                rel < 1e-6,
                "{name} ω = {} {dir:?}: {} vs {}",
                x.omega,
                x.metrics.f_rms,
                y.metrics.f_rms
            );
            newton += usize::from(x.solved_by != SolvedBy::March);
            assert!(
                x.floquet.is_some_and(|f| f.stable()),
                "{name} ω = {}: no stability",
                x.omega
            );
        }
    }
    assert!(newton > 0, "{name}: shooting never used");
    // the start differs only after chaos, on a few points
    assert!(
        compared * 10 >= periodic * 9,
        "{name}: {compared} of {periodic} periodic points compared"
    );
}

#[test]
fn shooting_gives_the_marching_sweep_of_table1_heavy() {
    same_sweep_as_long_marching(
        "table1-heavy",
        Grid {
            from: 0.2,
            to: 2.0,
            step: 0.04,
        },
    );
}

#[test]
fn shooting_gives_the_marching_sweep_of_fig03() {
    same_sweep_as_long_marching(
        "fig03",
        Grid {
            from: 0.2,
            to: 2.0,
            step: 0.04,
        },
    );
}

#[test]
fn shooting_gives_the_marching_sweep_of_fig05d() {
    same_sweep_as_long_marching(
        "fig05d",
        Grid {
            from: 0.2,
            to: 2.0,
            step: 0.04,
        },
    );
}

/// The grazing trap: on fig03's decreasing sweep near ω = 0.655 a stable
/// double-sided orbit exists, but marching from the previous state loses the
/// coast contact and falls to the no-impact branch. Shooting must jump there too.
#[test]
fn shooting_jumps_where_marching_jumps_at_a_grazing_fold() {
    let grid = Grid {
        from: 0.62,
        to: 0.9,
        step: 0.005,
    };
    same_sweep_as_long_marching("fig03", grid);
    let (_, p) = Preset::load("fig03").unwrap();
    let s = SweepSettings {
        grid,
        method: Method::Shoot,
        ..SweepSettings::default()
    };
    let down = hypoid_core::collect(&p.params, &s, Direction::Down);
    let at = |w: f64| down.iter().find(|x| (x.omega - w).abs() < 1e-9).unwrap();
    assert_eq!(at(0.66).impact, hypoid_core::Impact::Double);
    assert_eq!(
        at(0.655).impact,
        hypoid_core::Impact::None,
        "the jump down is where marching has it"
    );
    assert_ne!(
        at(0.655).solved_by,
        SolvedBy::Newton,
        "Newton alone would have stayed on the double-sided orbit"
    );
}
