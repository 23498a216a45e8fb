//! The reported period is the orbit's least period, whichever period the
//! branch was continued with, and its multipliers are that period's.

use hypoid_core::{Direction, Method, Params, Preset, SweepPoint, SweepSettings, Variant, collect};

fn sweeps(params: &Params, s: &SweepSettings) -> [Vec<SweepPoint>; 2] {
    [Direction::Up, Direction::Down].map(|d| collect(params, s, d))
}

fn fig05d() -> (Params, SweepSettings) {
    let p = Preset::load("fig05d").unwrap().1;
    let s = SweepSettings {
        grid: p.grid,
        ..SweepSettings::default()
    };
    (p.params, s)
}

/// A linear system has one periodic steady state, of the excitation's period.
#[test]
fn every_point_of_the_linear_model_has_period_one() {
    let (mut params, s) = fig05d();
    params.model = Variant::Ltv;
    for pts in sweeps(&params, &s) {
        for p in &pts {
            assert_eq!(p.period, Some(1), "ω = {} {:?}", p.omega, p.direction);
        }
    }
}

/// The case: up came to ω = 1 on a period-3 map, down on a period-2
/// one, for one and the same period-1 orbit.
#[test]
fn both_sweeps_report_the_same_orbit_at_its_least_period() {
    let (params, s) = fig05d();
    let [up, down] = sweeps(&params, &s);
    let at = |pts: &[SweepPoint]| *pts.iter().find(|p| (p.omega - 1.0).abs() < 1e-12).unwrap();
    let (u, d) = (at(&up), at(&down));
    assert!(
        (u.metrics.f_rms - d.metrics.f_rms).abs() < 1e-9,
        "not the same orbit"
    );
    assert_eq!((u.period, d.period), (Some(1), Some(1)));
    let (mu, md) = (u.floquet.unwrap(), d.floquet.unwrap());
    assert!(
        (mu.max_modulus() - md.max_modulus()).abs() < 1e-6,
        "{} vs {}",
        mu.max_modulus(),
        md.max_modulus()
    );
    assert_eq!(mu.near_bifurcation(), md.near_bifurcation());
}

/// Marching judges the period from the stroboscopic map alone: wherever both
/// methods find a period it is the same, and the P2 band stays period 2.
#[test]
fn shooting_reports_the_period_marching_sees() {
    let (params, shoot) = fig05d();
    let march = SweepSettings {
        method: Method::March,
        ..shoot.clone()
    };
    let (a, b) = (sweeps(&params, &shoot), sweeps(&params, &march));
    let mut period_two = 0;
    for (s, m) in a.iter().flatten().zip(b.iter().flatten()) {
        assert_eq!(s.omega, m.omega);
        if let (Some(ps), Some(pm)) = (s.period, m.period) {
            assert_eq!(ps, pm, "ω = {} {:?}", s.omega, s.direction);
            if ps == 2 && (1.45..1.55).contains(&s.omega) {
                period_two += 1;
                // the two-period map's multipliers: a stable orbit
                assert!(s.floquet.unwrap().stable());
            }
        }
    }
    // both sweeps cross the band at ω 1.45–1.55 (step 0.01)
    assert!(period_two >= 18, "{period_two} period-2 points");
}

/// The orbit diagram's points: m distinct states for a period-m orbit, the
/// m-th back where the orbit started; a cloud where no period was found.
#[test]
fn strobe_points_show_the_period() {
    let (params, s) = fig05d();
    let [up, _] = sweeps(&params, &s);
    for p in &up {
        let Ok(xs) = hypoid_core::strobe(&params, &s, p, 64) else {
            continue;
        };
        match p.period {
            Some(m) => {
                assert_eq!(xs.len(), m as usize, "ω = {}", p.omega);
                let last = xs[xs.len() - 1];
                let scale = last[0].abs().max(1.0);
                assert!((last[0] - p.end.p).abs() < 1e-6 * scale, "ω = {}", p.omega);
                if m == 2 {
                    assert!((xs[0][0] - xs[1][0]).abs() > 1e-3, "ω = {}", p.omega);
                }
            }
            None => assert_eq!(xs.len(), 64),
        }
    }
}
