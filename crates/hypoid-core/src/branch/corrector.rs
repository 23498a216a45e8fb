//! Newton on the period map with a parameter: G(x, μ) = P^m(x; μ) − x = 0,
//! bordered by the pseudo-arclength condition t·(u − u_pred) = 0, where
//! u = (p, v, μ). ∂G/∂x = Φ − I comes from the variational equations with
//! the saltation matrix at every contact switch; ∂G/∂μ from a central
//! difference of the plain map.

use super::{BranchPoint, ContParam, Family};
use crate::integrate::{Failure, Tolerances, Work};
use crate::linalg::{Mat2, Mat2Ops};
use crate::metric::Metrics;
use crate::model::Params;
use crate::sweep::measure::Measure;
use crate::sweep::period::march_periods;
use crate::sweep::period::period_map;
use crate::sweep::{Floquet, Impact};

/// Relative step of the difference quotient in μ, one-sided from the map the
/// variational equations rode along (its state is the plain map's: the
/// steps are controlled on the state alone). The maps are accurate to the
/// integration tolerance (1e-8): the quotient is good to ~1e-4, which only
/// steers Newton and the tangent; the solution itself is G = 0 to full
/// accuracy.
const DMU_STEP: f64 = 1e-4;
/// A residual below this (relative) makes the next iteration likely the
/// last: it is measured on the way, as shooting does.
const LIKELY_LAST: f64 = 1e-4;
/// A shorter period is seen when its map closes this much more loosely than
/// the convergence tolerance (as the sweeps' least period).
const LEAST_SLACK: f64 = 1e3;
/// Newton iterations per correction.
const MAX_ITERATIONS: usize = 8;

/// The orbit problem: the case, the parameter, the period.
#[derive(Clone, Copy)]
pub(crate) struct Problem<'a> {
    pub params: &'a Params,
    pub param: ContParam,
    /// The frequency when the parameter is not ω.
    pub omega: f64,
    pub m: usize,
    pub tol: Tolerances,
    /// Convergence of G, relative to the state as the sweeps judge it.
    pub settle_tol: f64,
}

impl<'a> Family<'a> {
    /// The orbit problem of period `m` in this family.
    pub(crate) fn problem(&self, m: usize) -> Problem<'a> {
        Problem {
            params: self.params,
            param: self.param,
            omega: self.omega,
            m,
            tol: self.settings.tol,
            settle_tol: self.settings.settle_tol,
        }
    }
}

/// G and its Jacobian at one u.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Linear {
    pub u: [f64; 3],
    pub g: [f64; 2],
    /// Φ of the m-period map.
    pub phi: Mat2,
    /// ∂P/∂μ.
    pub dmu: [f64; 2],
    /// The orbit's metrics, when this map was measured.
    pub metrics: Option<Metrics>,
    /// The least d | m after which the trajectory is back at x: below m, a
    /// branch of period m has met the branch of period d.
    pub least: usize,
}

impl Linear {
    /// The unit null vector of [Φ − I | ∂P/∂μ]: the branch's direction.
    pub fn tangent(&self) -> [f64; 3] {
        let [a0, a1] = self.phi.shifted(-1.0);
        let (r0, r1) = ([a0[0], a0[1], self.dmu[0]], [a1[0], a1[1], self.dmu[1]]);
        let t = [
            r0[1] * r1[2] - r0[2] * r1[1],
            r0[2] * r1[0] - r0[0] * r1[2],
            r0[0] * r1[1] - r0[1] * r1[0],
        ];
        let n = (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt();
        t.map(|c| c / n)
    }
}

fn scale(x: [f64; 2]) -> f64 {
    1.0f64.max(x[0].abs()).max(x[1].abs())
}

impl Problem<'_> {
    /// Measures the orbit at a converged u.
    pub fn measured(&self, lin: &Linear, work: &mut Work) -> Result<BranchPoint, Failure> {
        let [p, v, mu] = lin.u;
        let gear = self.param.gear(self.params, self.omega, mu);
        let metrics = if let Some(m) = lin.metrics {
            m
        } else {
            let mut meas = Measure::new(&gear, &self.params_at(mu));
            march_periods(&gear, self.tol, ([p, v], self.m), &mut meas, work)?;
            meas.metrics()
        };
        Ok(BranchPoint {
            mu,
            x: [p, v],
            period: self.m,
            metrics,
            impact: Impact::classify(metrics.p_min, gear.d),
            floquet: Floquet::from_monodromy(lin.phi),
            event: None,
        })
    }

    /// The plain m-period map, for the difference quotient.
    fn state_map(&self, x: [f64; 2], mu: f64, work: &mut Work) -> Result<[f64; 2], Failure> {
        let gear = self.param.gear(self.params, self.omega, mu);
        march_periods(&gear, self.tol, (x, self.m), &mut (), work)
    }

    /// The parameters at μ (for measuring).
    pub fn params_at(&self, mu: f64) -> Params {
        let mut p = self.params.clone();
        if let ContParam::Param(id) = self.param {
            p.set(id, mu);
        }
        p
    }

    /// G, Φ and ∂P/∂μ at u; the orbit measured along the way if `measure`.
    pub fn linearize(
        &self,
        u: [f64; 3],
        measure: bool,
        work: &mut Work,
    ) -> Result<Linear, Failure> {
        let (x, mu) = ([u[0], u[1]], u[2]);
        let gear = self.param.gear(self.params, self.omega, mu);
        let (pm, metrics) = if measure {
            let params = self.params_at(mu);
            let mut meas = Measure::new(&gear, &params);
            let pm = period_map(&gear, self.tol, (x, self.m), true, work, &mut meas)?;
            (pm, Some(meas.metrics()))
        } else {
            (
                period_map(&gear, self.tol, (x, self.m), true, work, &mut ())?,
                None,
            )
        };
        let h = DMU_STEP * mu.abs().max(1.0);
        let hi = self.state_map(x, mu + h, work)?;
        let back = |e: &[f64; 2]| (e[0] - x[0]).abs().max((e[1] - x[1]).abs()) / scale(x);
        let least = (1..self.m)
            .filter(|d| self.m.is_multiple_of(*d))
            .find(|d| back(&pm.strobe[d - 1].0) <= LEAST_SLACK * self.settle_tol.max(1e-10))
            .unwrap_or(self.m);
        Ok(Linear {
            u,
            g: [pm.end[0] - x[0], pm.end[1] - x[1]],
            phi: pm.phi,
            dmu: [(hi[0] - pm.end[0]) / h, (hi[1] - pm.end[1]) / h],
            metrics,
            least,
        })
    }

    /// Newton from `pred` on G = 0 and t·(u − pred) = 0. `None` if it does
    /// not converge; the iterations taken with the converged linearization.
    pub fn correct(
        &self,
        pred: [f64; 3],
        t: [f64; 3],
        work: &mut Work,
    ) -> Result<Option<(Linear, usize)>, Failure> {
        let mut u = pred;
        let mut last = f64::INFINITY;
        for it in 0..MAX_ITERATIONS {
            let lin = self.linearize(u, last < LIKELY_LAST, work)?;
            let x = [u[0], u[1]];
            let residual = lin.g[0].abs().max(lin.g[1].abs()) / scale(x);
            if residual <= self.settle_tol {
                return Ok(Some((lin, it)));
            }
            if it >= 2 && residual > last {
                return Ok(None);
            }
            last = residual;
            let along: f64 = (0..3).map(|i| t[i] * (u[i] - pred[i])).sum();
            let [a0, a1] = lin.phi.shifted(-1.0);
            let a = [[a0[0], a0[1], lin.dmu[0]], [a1[0], a1[1], lin.dmu[1]], t];
            let Some(d) = solve3(a, [-lin.g[0], -lin.g[1], -along]) else {
                return Ok(None);
            };
            u = [u[0] + d[0], u[1] + d[1], u[2] + d[2]];
        }
        Ok(None)
    }
}

/// a·x = b by Cramer's rule; `None` when a is singular.
fn solve3(a: [[f64; 3]; 3], b: [f64; 3]) -> Option<[f64; 3]> {
    let det3 = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det3(a);
    if !d.is_finite() || d.abs() < 1e-14 {
        return None;
    }
    let col = |j: usize| {
        let mut m = a;
        for i in 0..3 {
            m[i][j] = b[i];
        }
        det3(m) / d
    };
    Some([col(0), col(1), col(2)])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cramer_solves_a_three_by_three_system() {
        let a = [[2.0, 1.0, -1.0], [-3.0, -1.0, 2.0], [-2.0, 1.0, 2.0]];
        let x = solve3(a, [8.0, -11.0, -3.0]).unwrap();
        for (got, want) in x.iter().zip([2.0, 3.0, -1.0]) {
            assert!((got - want).abs() < 1e-12, "{x:?}");
        }
        assert!(
            solve3(
                [[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 0.0, 1.0]],
                [1.0; 3]
            )
            .is_none()
        );
    }

    #[test]
    fn the_tangent_is_orthogonal_to_both_rows() {
        let lin = Linear {
            u: [0.0; 3],
            g: [0.0; 2],
            phi: [[0.3, 0.2], [-0.1, 0.5]],
            dmu: [1.5, -0.7],
            metrics: None,
            least: 1,
        };
        let t = lin.tangent();
        let r0 = [-0.7, 0.2, 1.5];
        let r1 = [-0.1, -0.5, -0.7];
        let dot = |a: [f64; 3]| a.iter().zip(&t).map(|(x, y)| x * y).sum::<f64>();
        assert!(dot(r0).abs() < 1e-14 && dot(r1).abs() < 1e-14);
        assert!((t.iter().map(|c| c * c).sum::<f64>() - 1.0).abs() < 1e-14);
    }
}
