use super::*;
use crate::model::Variant;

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
