//! Lyapunov exponents by the tangent flow (Benettin's method, QR form).
//!
//! Each period integrates the state with its variational equations from the
//! identity, the saltation matrix applied at every contact switch: Φ_k, the
//! monodromy of that period. Two tangent vectors (the columns of Q) are
//! carried by Φ_k and re-orthonormalised (Gram–Schmidt): Φ_k·Q = Q'·R, and
//! ln R11, ln R22 summed over the window divided by its time are the two
//! exponents. Restarting Φ every period is the renormalisation. The error of
//! the largest is the standard error over blocks of the window.

use super::Lyapunov;
use super::period::initial_step;
use super::point::{PointSolver, Stop};
use crate::integrate::variational::{self, Variational};
use crate::integrate::{self, Failure, Observer, Span, State, Tolerances, Work};
use crate::linalg::{Mat2, Mat2Ops};
use crate::metric::Metrics;
use crate::model::Gear;

/// Periods in one block of the error estimate.
const BLOCK: u32 = 4;

/// One period of the state and its tangent flow from phase 0: the end state
/// and the period's monodromy Φ. `saltation: false` exists only to show, in
/// a test, that the saltation term is needed.
pub(crate) fn tangent_period(
    gear: &Gear,
    tol: Tolerances,
    x: State,
    saltation: bool,
    obs: &mut impl Observer<6>,
) -> Result<(State, Mat2, Work), (Failure, Work)> {
    let sys = Variational { gear, saltation };
    let span = Span {
        t: 0.0,
        t_end: gear.period(),
        h0: initial_step(gear),
    };
    let y = variational::start([x.p, x.v]);
    let (y, mode, w) = integrate::advance_system(&sys, tol, span, y, x.mode, obs)?;
    let end = State {
        p: y[0],
        v: y[1],
        mode,
    };
    Ok((end, variational::matrix(&y), w))
}

/// The running QR of the product of the periods' monodromies.
#[derive(Clone, Debug)]
pub(crate) struct Tangent {
    /// The two orthonormal tangent vectors, as columns.
    q: Mat2,
    /// Σ ln R11 and Σ ln R22 so far.
    sums: [f64; 2],
    /// Σ ln R11 of each completed block, and of the one being filled.
    blocks: Vec<f64>,
    block_sum: f64,
    periods: u32,
    /// The excitation period.
    t: f64,
}

impl Tangent {
    pub fn new(t: f64) -> Tangent {
        Tangent {
            q: [[1.0, 0.0], [0.0, 1.0]],
            sums: [0.0; 2],
            blocks: Vec::new(),
            block_sum: 0.0,
            periods: 0,
            t,
        }
    }

    /// Carries the tangent vectors over one period of monodromy `phi`.
    pub fn push(&mut self, phi: &Mat2) {
        let q = &self.q;
        // M = Φ·Q, column by column
        let a = phi.apply([q[0][0], q[1][0]]);
        let b = phi.apply([q[0][1], q[1][1]]);
        let r11 = a[0].hypot(a[1]);
        let q1 = [a[0] / r11, a[1] / r11];
        let r12 = q1[0] * b[0] + q1[1] * b[1];
        let b = [b[0] - r12 * q1[0], b[1] - r12 * q1[1]];
        let r22 = b[0].hypot(b[1]);
        let q2 = [b[0] / r22, b[1] / r22];
        self.q = [[q1[0], q2[0]], [q1[1], q2[1]]];
        let l1 = r11.ln();
        self.sums[0] += l1;
        self.sums[1] += r22.ln();
        self.block_sum += l1;
        self.periods += 1;
        if self.periods.is_multiple_of(BLOCK) {
            self.blocks.push(self.block_sum);
            self.block_sum = 0.0;
        }
    }

    /// The exponents over the periods pushed so far; the error is infinite
    /// with fewer than two blocks.
    pub fn exponents(&self) -> Lyapunov {
        let time = f64::from(self.periods) * self.t;
        let block_time = f64::from(BLOCK) * self.t;
        let n = self.blocks.len() as f64;
        let error = if self.blocks.len() >= 2 {
            let est: Vec<f64> = self.blocks.iter().map(|s| s / block_time).collect();
            let mean = est.iter().sum::<f64>() / n;
            let var = est.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / (n - 1.0);
            (var / n).sqrt()
        } else {
            f64::INFINITY
        };
        Lyapunov {
            largest: self.sums[0] / time,
            second: self.sums[1] / time,
            error,
        }
    }
}

/// What a measured window says about a point that found no period.
pub(super) struct Window {
    pub metrics: Metrics,
    pub lyapunov: Lyapunov,
}

/// Marches `periods` periods from the point's state with the tangent flow,
/// measuring the metrics and the exponents on the way (the state's steps are
/// the plain march's: only p and v are under error control).
/// The exponents are over every window `tangent` has seen.
pub(super) fn measure_window(
    ps: &mut PointSolver,
    periods: u32,
    tangent: &mut Tangent,
) -> Result<Window, Stop> {
    let gear = ps.gear;
    let mut meas = ps.measurer(&gear);
    for _ in 0..periods {
        ps.go_on()?;
        let r = tangent_period(&gear, ps.settings.tol, ps.at.x, true, &mut meas);
        ps.periods += 1;
        let (x, phi) = match r {
            Ok((x, phi, w)) => {
                ps.work += w;
                (x, phi)
            }
            Err((f, w)) => {
                ps.work += w;
                return Err(Stop::Failed(f));
            }
        };
        tangent.push(&phi);
        ps.at.x = x;
        ps.at.phase += 1;
        ps.reached(x);
    }
    Ok(Window {
        metrics: ps.keep(meas),
        lyapunov: tangent.exponents(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_constant_linear_map_has_its_log_eigenvalues() {
        // Φ = diag(2, 0.5) rotated: exponents ln 2 / T and ln 0.5 / T.
        let (c, s) = (0.6f64, 0.8f64);
        let rot = [[c, -s], [s, c]];
        let d = [[2.0, 0.0], [0.0, 0.5]];
        let mul = |a: &Mat2, b: &Mat2| {
            let mut r = [[0.0; 2]; 2];
            for i in 0..2 {
                for j in 0..2 {
                    r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j];
                }
            }
            r
        };
        let rot_t = [[c, s], [-s, c]];
        let phi = mul(&mul(&rot, &d), &rot_t);
        let mut tg = Tangent::new(3.0);
        for _ in 0..400 {
            tg.push(&phi);
        }
        let l = tg.exponents();
        // the first period's misalignment decays as 0.25^k: O(1/N) bias
        assert!((l.largest - 2f64.ln() / 3.0).abs() < 1e-3, "{l:?}");
        assert!((l.second - 0.5f64.ln() / 3.0).abs() < 1e-3, "{l:?}");
        // the sum is the log determinant exactly, every period
        assert!((l.largest + l.second).abs() < 1e-14, "{l:?}");
        assert!(l.error < 1e-3, "{l:?}");
    }
}
