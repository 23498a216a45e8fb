use super::*;
use crate::model::Variant;
use std::ops::ControlFlow;

/// d = 0, rk = 1, no stiffness or radius variation: a linear oscillator.
fn linear() -> Params {
    Params {
        model: Variant::Ltv,
        k1a: 0.0,
        k2a: 0.0,
        lambda_pa: 0.0,
        lambda_ga: 0.0,
        ..Params::default()
    }
}

#[test]
fn linear_oscillator_matches_its_closed_form() {
    let p = linear();
    let settings = SweepSettings {
        grid: Grid {
            from: 0.2,
            to: 2.0,
            step: 0.05,
        },
        ..SweepSettings::default()
    };
    let (zeta, ea, mean) = (p.zeta, p.ea, (1.0 + p.eta) * p.tp);
    for pt in collect(&p, &settings, Direction::Up) {
        let w = pt.omega;
        let amp = w * w * ea / ((1.0 - w * w).powi(2) + (2.0 * zeta * w).powi(2)).sqrt();
        let p_rms = amp / 2f64.sqrt();
        let f_rms = p_rms * (1.0 + (2.0 * zeta * w).powi(2)).sqrt();
        let rel = |a: f64, b: f64| ((a - b) / b).abs();
        let m = pt.metrics;
        assert_eq!(pt.status, Status::Ok);
        assert!(
            rel(m.p_rms, p_rms) < 1e-6,
            "ω={w}: p rms {} vs {p_rms}",
            m.p_rms
        );
        assert!(
            rel(m.f_rms, f_rms) < 1e-6,
            "ω={w}: F rms {} vs {f_rms}",
            m.f_rms
        );
        assert!(rel(m.p_mean, mean) < 1e-6, "ω={w}: p mean {}", m.p_mean);
        assert!(rel(m.f_mean, mean) < 1e-6, "ω={w}: F mean {}", m.f_mean);
        assert!(
            rel(m.p_max - m.p_mean, amp) < 1e-6,
            "ω={w}: p max {}",
            m.p_max
        );
        assert!(
            rel(m.p_mean - m.p_min, amp) < 1e-6,
            "ω={w}: p min {}",
            m.p_min
        );
        assert_eq!(pt.period, Some(1));
    }
}

/// Undamped parametric resonance (Mathieu instability near ω = 2): the
/// solution grows without bound. The point is flagged, the sweep goes on and
/// the next point starts again from rest.
#[test]
fn a_diverging_point_is_flagged_and_the_sweep_goes_on() {
    let p = Params {
        zeta: 0.0,
        k1a: 0.9,
        ..linear()
    };
    let settings = SweepSettings {
        grid: Grid {
            from: 1.0,
            to: 2.0,
            step: 0.5,
        },
        method: Method::March,
        ..SweepSettings::default()
    };
    let pts = collect(&p, &settings, Direction::Down);
    assert_eq!(pts.len(), 3);
    assert_eq!(pts[0].status, Status::Diverged, "ω = 2 should diverge");
    assert!(pts[0].metrics.f_rms.is_nan());
    // ω = 1.5 lies outside the instability tongue: solved, from rest again
    assert_eq!(pts[1].status, Status::Ok);
    assert!(pts[1].periods >= settings.settle_first);
}

#[test]
fn a_sweep_stops_when_cancelled_or_told_to() {
    let p = Params::default();
    let settings = SweepSettings::default();
    let n = run(&p, &settings, Direction::Up, &|| true, &mut |_| {
        ControlFlow::Continue(())
    });
    assert_eq!(n, 0);
    let mut seen = vec![];
    let n = run(&p, &settings, Direction::Up, &|| false, &mut |pt| {
        seen.push(pt.omega);
        if seen.len() == 3 {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    });
    assert_eq!(n, 3);
    assert_eq!(seen, settings.grid.omegas(Direction::Up)[..3]);
}

#[test]
fn trace_sits_on_the_steady_state_and_shows_the_contact_surfaces() {
    let p = Params {
        tp: 0.4,
        rk: 1.0,
        ..Params::default()
    };
    let settings = SweepSettings::default();
    let (pt, tr) = trace::trace(&p, &settings, 0.8, None, 2, 100, &|| false).unwrap();
    assert_eq!(tr.d, 1.0);
    // two periods sampled, from phase 0
    let big_t = 2.0 * std::f64::consts::PI / 0.8;
    assert!((tr.t.last().unwrap() - 2.0 * big_t).abs() < 1e-9);
    assert!(tr.t.len() >= 200);
    // the trace repeats the measured steady state; its samples never go
    // below the true minimum the measurement found on the dense output
    let pmin = tr.p.iter().copied().fold(f64::INFINITY, f64::min);
    let m = pt.metrics.p_min;
    assert!(pmin >= m - 1e-9 && pmin < m + 1e-2, "{pmin} vs {m}");
    // F vanishes in the dead zone
    for (p, f) in tr.p.iter().zip(&tr.f) {
        if p.abs() < 0.999 {
            assert_eq!(*f, 0.0);
        }
    }
}
