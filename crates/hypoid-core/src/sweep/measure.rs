//! Steady-state metrics integrated exactly over the steps.
//!
//! F jumps where the flanks meet, so uniform samples of it are biased; the
//! steps end at the switching events, so Gauss–Legendre on each step's dense
//! output integrates F, F², p and p² without that bias. Extrema come from the
//! dense output too, not from step end points.

use super::steady::{Steady, Uniform};
use crate::integrate::Observer;
use crate::integrate::clock::Clock;
use crate::integrate::dopri5::Dense;
pub use crate::metric::Metrics;
use crate::model::{Gear, Mode, Params};
use serde::{Deserialize, Serialize};

/// Tooth impact class of a steady state, from min p (MODEL.md).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, strum::VariantArray)]
#[serde(rename_all = "snake_case")]
pub enum Impact {
    /// min p > d: the drive flank never separates.
    None,
    /// −d < min p ≤ d: the drive flank separates, the coast flank is not hit.
    Single,
    /// min p ≤ −d: both flanks are hit (with d = 0: both flanks carry load).
    Double,
}

impl Impact {
    pub fn classify(p_min: f64, d: f64) -> Impact {
        if p_min > d {
            Impact::None
        } else if p_min > -d {
            Impact::Single
        } else {
            Impact::Double
        }
    }
}

// 5-point Gauss–Legendre on [0, 1]: exact for polynomials of degree 9, so for
// p² of the quartic dense output.
const GL_X: [f64; 5] = [
    0.046_910_077_030_668,
    0.230_765_344_947_158,
    0.5,
    0.769_234_655_052_842,
    0.953_089_922_969_332,
];
const GL_W: [f64; 5] = [
    0.118_463_442_528_095,
    0.239_314_335_249_683,
    0.284_444_444_444_444,
    0.239_314_335_249_683,
    0.118_463_442_528_095,
];

/// Accumulates integrals and extrema over the measured window.
pub struct Measure<'a> {
    gear: &'a Gear,
    clock: Clock,
    // Integrals are of deviations from reference values, so the RMS does not
    // lose digits to cancellation against a large mean.
    f_ref: f64,
    p_ref: f64,
    duration: f64,
    f1: f64,
    f2: f64,
    p1: f64,
    p2: f64,
    f_max: f64,
    f_min: f64,
    p_max: f64,
    p_min: f64,
    /// Uniform samples of F and p, when asked for.
    uniform: Option<Uniform>,
}

impl<'a> Measure<'a> {
    /// Deviations are taken from the static state of `params`.
    pub fn new(gear: &'a Gear, params: &Params) -> Self {
        Measure {
            gear,
            clock: Clock::new(gear.omega),
            f_ref: params.reference_force(),
            p_ref: params.static_deflection(),
            duration: 0.0,
            f1: 0.0,
            f2: 0.0,
            p1: 0.0,
            p2: 0.0,
            f_max: f64::NEG_INFINITY,
            f_min: f64::INFINITY,
            p_max: f64::NEG_INFINITY,
            p_min: f64::INFINITY,
            uniform: None,
        }
    }

    /// The same, also keeping `per_period` uniform samples of F and p a
    /// period (see [`Steady`]).
    pub fn sampling(gear: &'a Gear, params: &Params, per_period: usize) -> Self {
        Measure {
            uniform: Some(Uniform::new(gear.period(), per_period)),
            ..Measure::new(gear, params)
        }
    }

    /// The metrics, and the samples if they were asked for.
    pub fn finish(self) -> (Metrics, Option<Steady>) {
        (self.metrics(), self.uniform.map(|u| u.steady))
    }

    pub fn metrics(&self) -> Metrics {
        let t = self.duration;
        let (fm, pm) = (self.f1 / t, self.p1 / t);
        Metrics {
            f_rms: (self.f2 / t - fm * fm).max(0.0).sqrt(),
            f_mean: self.f_ref + fm,
            f_max: self.f_max,
            f_min: self.f_min,
            p_rms: (self.p2 / t - pm * pm).max(0.0).sqrt(),
            p_mean: self.p_ref + pm,
            p_max: self.p_max,
            p_min: self.p_min,
        }
    }

    /// The uniform samples within a piece: out of line, so that a sweep
    /// that takes none pays one test a piece (callgrind: inlined, the
    /// sampling code cost the unsampled table1-heavy sweep 1.7 %).
    #[inline(never)]
    fn sample<const N: usize>(&mut self, dense: &Dense<N>, th_end: f64, mode: Mode) {
        let (gear, clock) = (self.gear, &self.clock);
        if let Some(u) = &mut self.uniform {
            u.piece(dense, th_end, |th| {
                let y = dense.state(th);
                let ph = clock.phase(dense.time(th));
                (gear.mesh_force_at(ph, y[0], y[1], mode), y[0])
            });
        }
    }

    fn force<const N: usize>(&self, dense: &Dense<N>, th: f64, mode: Mode) -> f64 {
        self.force_of(dense, th, dense.state(th), mode)
    }

    /// F at θ where the state y is already known.
    #[inline(always)]
    fn force_of<const N: usize>(&self, dense: &Dense<N>, th: f64, y: [f64; 2], mode: Mode) -> f64 {
        let ph = self.clock.phase(dense.time(th));
        self.gear.mesh_force_at(ph, y[0], y[1], mode)
    }
}

/// Golden-section search for the extremum of `g` (sign +1: max, −1: min) in [a, b].
fn golden(g: impl Fn(f64) -> f64, sign: f64, mut a: f64, mut b: f64) -> f64 {
    const R: f64 = 0.618_033_988_749_895;
    let mut c = b - R * (b - a);
    let mut d = a + R * (b - a);
    let (mut gc, mut gd) = (sign * g(c), sign * g(d));
    for _ in 0..25 {
        if gc > gd {
            b = d;
            d = c;
            gd = gc;
            c = b - R * (b - a);
            gc = sign * g(c);
        } else {
            a = c;
            c = d;
            gc = gd;
            d = a + R * (b - a);
            gd = sign * g(d);
        }
    }
    sign * gc.max(gd)
}

// Generic over the state size: the variational equations' last Newton period
// is measured as it is integrated.
impl<const N: usize> Observer<N> for Measure<'_> {
    fn piece(&mut self, dense: &Dense<N>, th_end: f64, mode: Mode) {
        let h = dense.h * th_end;
        if h <= 0.0 {
            return;
        }
        self.clock.anchor(dense.t0);
        self.duration += h;
        // integrals
        let mut fs = [0.0; 7];
        let mut ps = [0.0; 7];
        let mut vs = [0.0; 7];
        let mut ths = [0.0; 7];
        ths[6] = th_end;
        for (i, x) in GL_X.iter().enumerate() {
            let th = x * th_end;
            ths[i + 1] = th;
            let y = dense.state(th);
            let f = self.force_of(dense, th, y, mode) - self.f_ref;
            let p = y[0] - self.p_ref;
            self.f1 += h * GL_W[i] * f;
            self.f2 += h * GL_W[i] * f * f;
            self.p1 += h * GL_W[i] * p;
            self.p2 += h * GL_W[i] * p * p;
            fs[i + 1] = f + self.f_ref;
            ps[i + 1] = y[0];
            vs[i + 1] = y[1];
        }
        for &j in &[0usize, 6] {
            let y = dense.state(ths[j]);
            ps[j] = y[0];
            vs[j] = y[1];
            fs[j] = self.force_of(dense, ths[j], y, mode);
        }
        // extrema of p: at the ends, or where the dense velocity changes sign
        for j in 0..7 {
            self.p_max = self.p_max.max(ps[j]);
            self.p_min = self.p_min.min(ps[j]);
            self.f_max = self.f_max.max(fs[j]);
            self.f_min = self.f_min.min(fs[j]);
        }
        for j in 0..6 {
            if (vs[j] > 0.0) != (vs[j + 1] > 0.0) {
                let p = |th| dense.component(0, th);
                let sign = if vs[j] > 0.0 { 1.0 } else { -1.0 };
                let ext = golden(p, sign, ths[j], ths[j + 1]);
                self.p_max = self.p_max.max(ext);
                self.p_min = self.p_min.min(ext);
            }
        }
        // extrema of F: refine around interior samples that beat their neighbours
        // An interior peak of a smooth F rises above its sample by less than
        // the samples' local variation: refine only where that could matter.
        let (mut f_max, mut f_min) = (self.f_max, self.f_min);
        let f = |th| self.force(dense, th, mode);
        for j in 1..6 {
            let reach = 2.0 * ((fs[j] - fs[j - 1]).abs() + (fs[j + 1] - fs[j]).abs());
            if fs[j] >= fs[j - 1] && fs[j] >= fs[j + 1] && fs[j] + reach > f_max {
                f_max = f_max.max(golden(f, 1.0, ths[j - 1], ths[j + 1]));
            }
            if fs[j] <= fs[j - 1] && fs[j] <= fs[j + 1] && fs[j] - reach < f_min {
                f_min = f_min.min(golden(f, -1.0, ths[j - 1], ths[j + 1]));
            }
        }
        (self.f_max, self.f_min) = (f_max, f_min);
        if self.uniform.is_some() {
            self.sample(dense, th_end, mode);
        }
    }
}
