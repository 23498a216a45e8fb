//! What the paper states of its cases, reproduced by the solver.

use hypoid_core::Preset;
use hypoid_core::{
    self, Direction, Grid, Impact, Method, Settle, Status, SweepPoint, SweepSettings,
};

fn settings(grid: Grid) -> SweepSettings {
    SweepSettings {
        grid,
        ..SweepSettings::default()
    }
}

fn at(points: &[SweepPoint], omega: f64) -> &SweepPoint {
    points
        .iter()
        .find(|p| (p.omega - omega).abs() < 1e-9)
        .expect("ω on the grid")
}

/// Fig. 3 (b)–(d): at ω = 0.5 no impact, at 1.0 single-sided, at 0.8 double-sided
/// (light load, rk = 1), on the increasing sweep the figure's symbols mark.
#[test]
fn fig03_impact_classes_at_the_papers_frequencies() {
    let (_, p) = Preset::load("fig03").unwrap();
    let up = hypoid_core::collect(
        &p.params,
        &settings(Grid {
            from: 0.2,
            to: 1.2,
            step: 0.02,
        }),
        Direction::Up,
    );
    assert_eq!(at(&up, 0.5).impact, Impact::None);
    assert_eq!(at(&up, 0.8).impact, Impact::Double);
    assert_eq!(at(&up, 1.0).impact, Impact::Single);
}

/// Fig. 3 (a) and section 3.3: the response jumps; the increasing and the
/// decreasing sweep follow different branches between the jump frequencies.
#[test]
fn fig03_up_and_down_sweeps_differ_in_the_jump_region() {
    let (_, p) = Preset::load("fig03").unwrap();
    let s = settings(Grid {
        from: 0.6,
        to: 1.0,
        step: 0.02,
    });
    let (up, down) = hypoid_core::collect_both(&p.params, &s);
    let differ = up.iter().filter(|u| {
        let d = at(&down, u.omega);
        (u.metrics.f_rms - d.metrics.f_rms).abs() > 0.2 * u.metrics.f_rms
    });
    assert!(differ.count() >= 5, "no multi-valued region");
}

/// Fig. 12(a): with asymmetric stiffness only (no backlash) the increasing and
/// the decreasing frequency responses coincide exactly: no jump.
#[test]
fn fig12a_asymmetry_alone_gives_no_jump() {
    let (_, p) = Preset::load("fig12a").unwrap();
    let s = settings(Grid {
        from: 0.2,
        to: 2.0,
        step: 0.02,
    });
    let (up, down) = hypoid_core::collect_both(&p.params, &s);
    for u in &up {
        let d = at(&down, u.omega);
        let rel = (u.metrics.f_rms - d.metrics.f_rms).abs() / u.metrics.f_rms;
        assert!(
            rel < 1e-5,
            "ω = {}: up {} down {}",
            u.omega,
            u.metrics.f_rms,
            d.metrics.f_rms
        );
        assert_eq!(u.impact, d.impact);
    }
}

fn peak(points: &[SweepPoint]) -> f64 {
    points
        .iter()
        .max_by(|a, b| a.metrics.f_rms.total_cmp(&b.metrics.f_rms))
        .unwrap()
        .omega
}

/// Fig. 12(b): backlash alone brings jumps, and lowers the resonance below the LTV one.
#[test]
fn fig12b_backlash_jumps_and_lowers_the_resonance() {
    let (_, p) = Preset::load("fig12b").unwrap();
    let s = settings(Grid {
        from: 0.5,
        to: 1.5,
        step: 0.02,
    });
    let (up, down) = hypoid_core::collect_both(&p.params, &s);
    let jumps = up.iter().filter(|u| {
        let d = at(&down, u.omega);
        (u.metrics.f_rms - d.metrics.f_rms).abs() > 0.2 * u.metrics.f_rms
    });
    assert!(jumps.count() >= 3, "backlash gave no multi-valued region");
    let ltv = hypoid_core::collect(&p.params.ltv_counterpart(), &s, Direction::Up);
    let (nl, lin) = (peak(&up), peak(&ltv));
    assert!((lin - 1.0).abs() < 0.03, "LTV resonance at {lin}");
    assert!(
        nl < lin - 0.05,
        "nonlinear peak {nl} not below the LTV one {lin}"
    );
}

/// Section 3.1: rk acts only in double-sided impact; where no point of a
/// sweep hits the coast flank, changing rk changes nothing.
#[test]
fn rk_acts_only_through_double_sided_impacts() {
    let (_, mut p) = Preset::load("fig03").unwrap();
    let s = settings(Grid {
        from: 0.2,
        to: 0.6,
        step: 0.05,
    });
    let a = hypoid_core::collect(&p.params, &s, Direction::Up);
    p.params.rk = 2.0;
    let b = hypoid_core::collect(&p.params, &s, Direction::Up);
    for (x, y) in a.iter().zip(&b) {
        assert_ne!(x.impact, Impact::Double);
        assert_eq!(x.metrics.f_rms, y.metrics.f_rms, "ω = {}", x.omega);
    }
}

/// A convergence study of the settling: auto settling gives the same F RMS
/// as marching 600 periods at every point, on a grid crossing the jumps.
#[test]
fn auto_settling_agrees_with_long_marching() {
    let (_, p) = Preset::load("table1-heavy").unwrap();
    let grid = Grid {
        from: 0.3,
        to: 1.9,
        step: 0.1,
    };
    let auto = SweepSettings {
        method: Method::March,
        ..settings(grid)
    };
    let long = SweepSettings {
        settle: Settle::Fixed(600),
        ..auto.clone()
    };
    for dir in [Direction::Up, Direction::Down] {
        let a = hypoid_core::collect(&p.params, &auto, dir);
        let b = hypoid_core::collect(&p.params, &long, dir);
        for (x, y) in a.iter().zip(&b) {
            assert_eq!(x.status, Status::Ok);
            assert_eq!(x.impact, y.impact, "ω = {}", x.omega);
            let rel = (x.metrics.f_rms - y.metrics.f_rms).abs() / y.metrics.f_rms;
            assert!(
                rel < 1e-6,
                "ω = {} {:?}: {} vs {}",
                x.omega,
                dir,
                x.metrics.f_rms,
                y.metrics.f_rms
            );
            assert!(x.periods < y.periods);
        }
    }
}

/// The light-load case with k1a = k2a = 0.2 has a period-2 (subharmonic)
/// branch on its decreasing sweep: auto settling reports period 2 and the same
/// F RMS as marching 1000 periods, wherever the long run found a period.
#[test]
fn subharmonic_branch_of_fig05d_matches_long_marching() {
    let (_, p) = Preset::load("fig05d").unwrap();
    let grid = Grid {
        from: 1.4,
        to: 1.6,
        step: 0.02,
    };
    let auto = SweepSettings {
        method: Method::March,
        ..settings(grid)
    };
    let long = SweepSettings {
        settle: Settle::Fixed(1000),
        ..auto.clone()
    };
    let a = hypoid_core::collect(&p.params, &auto, Direction::Down);
    let b = hypoid_core::collect(&p.params, &long, Direction::Down);
    let mut period_two = 0;
    for (x, y) in a.iter().zip(&b) {
        if y.period.is_none() {
            continue; // not periodic: chaotic band
        }
        assert_eq!(x.period, y.period, "ω = {}", x.omega);
        period_two += usize::from(x.period == Some(2));
        let rel = (x.metrics.f_rms - y.metrics.f_rms).abs() / y.metrics.f_rms;
        assert!(
            rel < 1e-6,
            "ω = {}: {} vs {}",
            x.omega,
            x.metrics.f_rms,
            y.metrics.f_rms
        );
    }
    assert!(period_two >= 5, "no period-2 branch found");
}
