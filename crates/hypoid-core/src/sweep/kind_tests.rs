//! The kinds of points against independent evidence: long marches for the
//! transients that used to be reported as steady states, the Floquet
//! multipliers and Liouville's formula for the tangent flow, and the orbit
//! diagram for the chaotic band.

use super::lyapunov::{Tangent, tangent_period};
use super::measure::Measure;
use super::period::one_period;
use super::*;
use crate::integrate::clock::Clock;
use crate::integrate::dopri5::Dense;
use crate::integrate::{Observer, Tolerances};
use crate::model::Mode;
use crate::preset::Preset;

fn preset(name: &str) -> (Params, SweepSettings) {
    let p = Preset::load(name).unwrap().1;
    let settings = SweepSettings {
        grid: p.grid,
        ..SweepSettings::default()
    };
    (p.params, settings)
}

/// The up sweep of `params` on the preset's grid from its start (0.2,
/// step 0.01) to `to`.
fn up_to_with(params: &Params, name: &str, to: f64) -> Vec<SweepPoint> {
    let (_, mut s) = preset(name);
    s.grid.to = to;
    assert_eq!((s.grid.from, s.grid.step), (0.2, 0.01));
    let pts = collect(params, &s, Direction::Up);
    assert!((pts.last().unwrap().omega - to).abs() < 1e-12);
    pts
}

fn up_to(name: &str, to: f64) -> (Params, Vec<SweepPoint>) {
    let params = preset(name).0;
    let pts = up_to_with(&params, name, to);
    (params, pts)
}

/// F RMS of the steady state marched to from `x` over `periods` periods,
/// measured over one more: a plain march, no shooting, no classification.
fn marched_f_rms(params: &Params, omega: f64, mut x: State, periods: u32) -> f64 {
    let gear = Gear::new(params, omega);
    let tol = Tolerances::default();
    for _ in 0..periods {
        x = one_period(&gear, tol, x, &mut ()).unwrap().0;
    }
    let mut meas = Measure::new(&gear, params);
    let end = one_period(&gear, tol, x, &mut meas).unwrap().0;
    // settled: the strobe map closes after one period
    assert!(
        (end.p - x.p).abs() + (end.v - x.v).abs() < 1e-7,
        "not settled"
    );
    meas.metrics().f_rms
}

/// A transient once reported as the steady state is now marched on until it
/// settles; the result is the orbit a long plain march from the previous
/// point's state reaches.
fn settles_to_the_marched_orbit(name: &str, omega: f64) {
    let (params, pts) = up_to(name, omega);
    let (prev, pt) = (&pts[pts.len() - 2], &pts[pts.len() - 1]);
    assert_eq!(pt.kind, Kind::Periodic, "{name} at {omega}: {pt:?}");
    assert_eq!(pt.period, Some(1));
    let expected = marched_f_rms(&params, omega, prev.end, 4000);
    let got = pt.metrics.f_rms;
    assert!(
        (got - expected).abs() < 1e-4,
        "{name} at {omega}: F RMS {got}, marched {expected}"
    );
}

#[test]
fn fig06d_at_1_00_up_settles_to_period_1() {
    // reported 6.541 (a transient) before; the settled orbit is 3.726
    settles_to_the_marched_orbit("fig06d", 1.0);
}

#[test]
fn fig02b_at_0_79_up_settles_to_period_1() {
    // reported 1.791 (a transient) before; the settled orbit is 1.054
    settles_to_the_marched_orbit("fig02b", 0.79);
}

/// The tangent-flow exponents over `periods` periods from `x`.
fn tangent_exponents(
    gear: &Gear,
    tol: Tolerances,
    mut x: State,
    periods: u32,
    salt: bool,
) -> Lyapunov {
    let mut tg = Tangent::new(gear.period());
    for _ in 0..periods {
        let (nx, phi, _) = tangent_period(gear, tol, x, salt, &mut ()).unwrap();
        tg.push(&phi);
        x = nx;
    }
    tg.exponents()
}

/// A periodic point with contact switches on its orbit, where they matter:
/// the saltation term is −2ζ·L·Δk, so fig05d with its damping raised to
/// ζ = 0.2, up to ω = 0.8 (the drive flank separates once a period).
fn impacting_orbit() -> (Params, SweepPoint) {
    let (mut params, _) = preset("fig05d");
    params.zeta = 0.2;
    let pts = up_to_with(&params, "fig05d", 0.8);
    let pt = *pts.last().unwrap();
    assert_eq!(pt.kind, Kind::Periodic);
    assert_eq!(pt.impact, Impact::Single, "the orbit must switch contact");
    (params, pt)
}

#[test]
fn tangent_flow_exponent_of_an_orbit_is_its_floquet_exponent() {
    let (params, pt) = impacting_orbit();
    let m = pt.period.unwrap();
    let expected = pt.lyapunov.unwrap().largest;
    let gear = Gear::new(&params, pt.omega);
    let tol = Tolerances::default();
    let l = tangent_exponents(&gear, tol, pt.end, 300 * m, true);
    assert!(
        (l.largest - expected).abs() < 1e-3,
        "tangent flow {}, Floquet ln|μ|/(mT) {expected}",
        l.largest
    );
    // Without the saltation term the same check fails: the contact
    // switches are where the orbit's stability is decided.
    let l = tangent_exponents(&gear, tol, pt.end, 300 * m, false);
    assert!(
        (l.largest - expected).abs() > 1e-2,
        "without saltation {}, Floquet {expected}",
        l.largest
    );
}

/// ∫ tr A dt along the trajectory, A the variational system's matrix
/// [[0, 1], [−lk, −2ζ·lk]]: Gauss–Legendre on every step's dense output.
struct TraceIntegral<'a> {
    gear: &'a Gear,
    clock: Clock,
    integral: f64,
}

impl Observer<6> for TraceIntegral<'_> {
    fn piece(&mut self, dense: &Dense<6>, th_end: f64, mode: Mode) {
        // 5-point Gauss–Legendre on [0, th_end]
        const X: [f64; 5] = [
            0.046_910_077_030_668,
            0.230_765_344_947_158,
            0.5,
            0.769_234_655_052_842,
            0.953_089_922_969_332,
        ];
        const W: [f64; 5] = [
            0.118_463_442_528_095,
            0.239_314_335_249_683,
            0.284_444_444_444_444,
            0.239_314_335_249_683,
            0.118_463_442_528_095,
        ];
        self.clock.anchor(dense.t0);
        let h = dense.h * th_end;
        for (x, w) in X.iter().zip(W) {
            let th = x * th_end;
            let y = dense.state(th);
            let ph = self.clock.phase(dense.time(th));
            let (_, lk) = self.gear.accel_and_stiffness_at(ph, y[0], y[1], mode);
            self.integral -= h * w * lk * self.gear.zeta2();
        }
    }
}

#[test]
fn the_exponents_sum_to_the_mean_damping_trace() {
    // Liouville: det Φ = exp ∫ tr A dt, and the saltation matrices have
    // determinant 1, so λ1 + λ2 is the time average of tr A over the window,
    // on a chaotic point of fig05d (many contact switches) and an orbit.
    let (params, s) = preset("fig05d");
    let down = collect(&params, &s, Direction::Down);
    let chaotic = down
        .iter()
        .find(|p| p.kind == Kind::Chaotic)
        .expect("fig05d has a chaotic band");
    let (_, orbit) = impacting_orbit();
    let tol = Tolerances {
        rtol: 1e-10,
        atol: 1e-10,
    };
    for pt in [chaotic, &orbit] {
        let gear = Gear::new(&params, pt.omega);
        let mut tg = Tangent::new(gear.period());
        let mut tr = TraceIntegral {
            gear: &gear,
            clock: Clock::new(gear.omega),
            integral: 0.0,
        };
        let mut x = pt.end;
        let periods = 32;
        for _ in 0..periods {
            let (nx, phi, _) = tangent_period(&gear, tol, x, true, &mut tr).unwrap();
            tg.push(&phi);
            x = nx;
        }
        let l = tg.exponents();
        let mean_trace = tr.integral / (f64::from(periods) * gear.period());
        assert!(
            (l.largest + l.second - mean_trace).abs() < 1e-6,
            "ω = {}: λ1 + λ2 = {}, mean tr A = {mean_trace}",
            pt.omega,
            l.largest + l.second
        );
    }
}

/// Whether `n` strobe samples marched from `x` repeat with no period up to
/// 8: the orbit diagram's cloud.
fn is_cloud(params: &Params, omega: f64, mut x: State, n: usize) -> bool {
    let gear = Gear::new(params, omega);
    let tol = Tolerances::default();
    let mut s = Vec::with_capacity(n);
    for _ in 0..n {
        x = one_period(&gear, tol, x, &mut ()).unwrap().0;
        s.push([x.p, x.v]);
    }
    (1..=8).all(|m| {
        let closest = (n / 2..n)
            .map(|k| {
                (s[k][0] - s[k - m][0])
                    .abs()
                    .max((s[k][1] - s[k - m][1]).abs())
            })
            .fold(0.0, f64::max);
        closest > 1e-3
    })
}

#[test]
fn fig05d_chaotic_band_has_a_positive_exponent_where_the_orbit_diagram_is_a_cloud() {
    let (params, s) = preset("fig05d");
    let down = collect(&params, &s, Direction::Down);
    let (mut clouds, mut chaotic) = (0, 0);
    for pt in down.iter().filter(|p| (1.6..=1.9).contains(&p.omega)) {
        let cloud = is_cloud(&params, pt.omega, pt.end, 300);
        if cloud {
            clouds += 1;
            let l = pt
                .lyapunov
                .expect("a cloud point has its exponent measured");
            assert!(l.largest > 0.0, "ω = {}: cloud with λ1 = {l:?}", pt.omega);
        }
        if pt.kind == Kind::Chaotic {
            chaotic += 1;
            assert!(cloud, "ω = {}: chaotic but the march repeats", pt.omega);
            assert!(pt.period.is_none());
        }
    }
    // the band is there (the paper's Fig. 5d: chaos from about 1.56 to 1.93)
    assert!(
        clouds >= 20 && chaotic >= 20,
        "{clouds} clouds, {chaotic} chaotic"
    );
}

#[test]
fn marching_classifies_chaos_too() {
    let (params, mut s) = preset("fig05d");
    s.method = Method::March;
    s.grid = Grid {
        from: 1.8,
        to: 1.8,
        step: 0.01,
    };
    let pt = collect(&params, &s, Direction::Up)[0];
    assert_eq!(pt.kind, Kind::Chaotic, "{pt:?}");
    assert!(pt.lyapunov.unwrap().largest > 0.0);
    assert!(pt.chaos01.is_some());
}

#[test]
fn a_transient_over_its_cap_is_unsettled_not_a_steady_state() {
    // fig06d at ω = 1.00 up needs ~400 periods; without marching on, the
    // point is a transient: neither periodic nor (its λ1 < 0) chaotic.
    let params = preset("fig06d").0;
    let (_, mut s) = preset("fig06d");
    s.grid.to = 1.0;
    s.transient_max_periods = 0;
    let pt = *collect(&params, &s, Direction::Up).last().unwrap();
    assert_eq!(pt.kind, Kind::Unsettled, "{pt:?}");
    assert!(!pt.kind.settled() && pt.period.is_none());
    let l = pt.lyapunov.expect("measured by the tangent flow");
    assert!(l.error.is_finite() && l.error > 0.0, "{l:?}");
}
