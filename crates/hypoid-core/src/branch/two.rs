//! Two-parameter boundaries: the folds, period doublings and grazings of
//! the ω-branches continued in a second parameter μ. Unknowns
//! z = (p, v, ω, μ); equations G(x, ω, μ) = P^m(x) − x = 0 and the event's
//! test function τ(z) = 0, bordered by the arclength condition. The
//! Jacobian is [Φ − I | ∂P/∂ω | ∂P/∂μ] over ∇τ, the last three columns and
//! ∇τ by one-sided differences (the solution is G = 0, τ = 0 regardless).

use super::codim2::Codim2Point;
use super::events::{Event, test_value};
use super::{ContinuationSettings, End, Seed};
use crate::integrate::{Failure, Work};
use crate::linalg::{Mat2, Mat2Ops};
use crate::model::{Gear, Params};
use crate::param::ParamId;
use crate::sweep::measure::Measure;
use crate::sweep::period::march_periods;
use crate::sweep::period::period_map;

/// Difference step, relative.
const H: f64 = 1e-5;
const MAX_ITERATIONS: usize = 10;
/// The test function counts as zero below this, or once Newton's
/// corrections fall below `STEP_TOL`: Φ carries ~1e-5 of integration noise.
const TAU_TOL: f64 = 1e-9;
const STEP_TOL: f64 = 1e-8;

/// One point of a boundary curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundaryPoint {
    pub omega: f64,
    pub mu: f64,
    pub x: [f64; 2],
    pub p_min: f64,
    /// The multiplier that does not cross: inside the unit circle, the
    /// event joins a stable orbit to an unstable one.
    pub other_multiplier: f64,
}

/// A boundary curve in the (ω, μ) plane.
#[derive(Clone, Debug, PartialEq)]
pub struct Boundary {
    pub kind: Event,
    pub param: ParamId,
    pub period: usize,
    /// The ω the event was located at on the ω-branch at μ = `seed`: the
    /// curve's seed, also when not one point of it could be corrected.
    pub located: f64,
    pub seed: f64,
    /// In the curve's order, from one end to the other.
    pub points: Vec<BoundaryPoint>,
    /// Its codimension-2 points, in the curve's order.
    pub codim2: Vec<Codim2Point>,
    /// Why it ends at its first point, and at its last.
    pub begin: End,
    pub end: End,
}

/// An event of an ω-branch to continue in a second parameter: the
/// parameter, the event's kind, and the orbit it was located at (its μ is
/// the ω there).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundaryStart {
    pub param: ParamId,
    pub kind: Event,
    pub orbit: Seed,
}

pub(super) struct System<'a> {
    pub(super) params: &'a Params,
    pub(super) param: ParamId,
    pub(super) m: usize,
    pub(super) kind: Event,
    /// The contact surface a grazing is on.
    pub(super) surface: f64,
    pub(super) s: &'a ContinuationSettings,
}

/// A corrected point with the Jacobian and monodromy there.
#[derive(Clone, Copy)]
pub(super) struct Corrected {
    pub(super) point: BoundaryPoint,
    pub(super) j: Jacobian,
    pub(super) phi: Mat2,
}

impl Corrected {
    /// (p, v, ω, μ).
    pub(super) fn z(&self) -> [f64; 4] {
        let p = &self.point;
        [p.x[0], p.x[1], p.omega, p.mu]
    }
}

/// The Jacobian of (G, τ): three rows over (p, v, ω, μ).
pub(super) type Jacobian = [[f64; 4]; 3];

pub(super) struct Value {
    g: [f64; 2],
    phi: Mat2,
    tau: f64,
    pub(super) p_min: f64,
}

impl System<'_> {
    fn gear(&self, z: &[f64; 4]) -> (Gear, Params) {
        let mut p = self.params.clone();
        p.set(self.param, z[3]);
        (Gear::new(&p, z[2]), p)
    }

    pub(super) fn value(&self, z: &[f64; 4], work: &mut Work) -> Result<Value, Failure> {
        let (gear, params) = self.gear(z);
        let mut meas = Measure::new(&gear, &params);
        let x = [z[0], z[1]];
        let pm = period_map(&gear, self.s.tol, (x, self.m), true, work, &mut meas)?;
        let p_min = meas.metrics().p_min;
        // the ω-branches' test functions; a grazing stays on its surface
        let tau = match self.kind {
            Event::Grazing => p_min - self.surface,
            kind => test_value(kind, pm.phi, p_min, None).unwrap_or(f64::NAN),
        };
        Ok(Value {
            g: [pm.end[0] - x[0], pm.end[1] - x[1]],
            phi: pm.phi,
            tau,
            p_min,
        })
    }

    fn state(&self, z: &[f64; 4], work: &mut Work) -> Result<[f64; 2], Failure> {
        let (gear, _) = self.gear(z);
        march_periods(&gear, self.s.tol, ([z[0], z[1]], self.m), &mut (), work)
    }

    /// The 3×4 Jacobian of (G, τ) at z, whose value there is `v`.
    fn jacobian(&self, z: &[f64; 4], v: &Value, work: &mut Work) -> Result<Jacobian, Failure> {
        let end = [v.g[0] + z[0], v.g[1] + z[1]];
        let mut j = [[0.0; 4]; 3];
        let a = v.phi.shifted(-1.0);
        j[0][..2].copy_from_slice(&a[0]);
        j[1][..2].copy_from_slice(&a[1]);
        for k in 2..4 {
            let h = H * z[k].abs().max(1.0);
            let mut zk = *z;
            zk[k] += h;
            let e = self.state(&zk, work)?;
            j[0][k] = (e[0] - end[0]) / h;
            j[1][k] = (e[1] - end[1]) / h;
        }
        for k in 0..4 {
            let h = H * z[k].abs().max(1.0);
            let mut zk = *z;
            zk[k] += h;
            j[2][k] = (self.value(&zk, work)?.tau - v.tau) / h;
        }
        Ok(j)
    }

    /// Newton on (G, τ) = 0 and t·(z − pred) = 0.
    pub(super) fn correct(
        &self,
        pred: [f64; 4],
        t: [f64; 4],
        work: &mut Work,
    ) -> Result<Option<Corrected>, Failure> {
        let mut z = pred;
        for _ in 0..MAX_ITERATIONS {
            let v = self.value(&z, work)?;
            let j = self.jacobian(&z, &v, work)?;
            let scale = 1.0f64.max(z[0].abs()).max(z[1].abs());
            let along: f64 = (0..4).map(|i| t[i] * (z[i] - pred[i])).sum();
            let a = [j[0], j[1], j[2], t];
            let Some(d) = solve4(a, [-v.g[0], -v.g[1], -v.tau, -along]) else {
                return Ok(None);
            };
            let small_g = v.g[0].abs().max(v.g[1].abs()) / scale <= self.s.settle_tol;
            let step = d.iter().fold(0.0f64, |m, c| m.max(c.abs()));
            if small_g && (v.tau.abs() <= TAU_TOL || step <= STEP_TOL) {
                let det = v.phi.det();
                // the multiplier that does not cross: the product over the crossing one
                let crossing = if self.kind == Event::PeriodDoubling {
                    -1.0
                } else {
                    1.0
                };
                // (a grazing crosses no multiplier: its largest modulus)
                let other = match self.kind {
                    Event::Fold | Event::PeriodDoubling => det / crossing,
                    _ => crate::sweep::Floquet::from_monodromy(v.phi).max_modulus(),
                };
                let point = BoundaryPoint {
                    omega: z[2],
                    mu: z[3],
                    x: [z[0], z[1]],
                    p_min: v.p_min,
                    other_multiplier: other,
                };
                return Ok(Some(Corrected {
                    point,
                    j,
                    phi: v.phi,
                }));
            }
            z = [0, 1, 2, 3].map(|i| z[i] + d[i]);
        }
        Ok(None)
    }
}

/// The unit null vector of a 3×4 matrix (signed 3×3 minors).
pub(super) fn null4(j: &Jacobian) -> [f64; 4] {
    let minor = |skip: usize| {
        let c: Vec<usize> = (0..4).filter(|&k| k != skip).collect();
        let m = |r: usize, k: usize| j[r][c[k]];
        m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1))
            - m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0))
            + m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0))
    };
    let t = [minor(0), -minor(1), minor(2), -minor(3)];
    let n = t.iter().map(|c| c * c).sum::<f64>().sqrt();
    t.map(|c| c / n)
}

/// a·x = b by Gaussian elimination with partial pivoting.
fn solve4(mut a: [[f64; 4]; 4], mut b: [f64; 4]) -> Option<[f64; 4]> {
    for c in 0..4 {
        let p = (c..4).max_by(|&i, &k| a[i][c].abs().total_cmp(&a[k][c].abs()))?;
        // (NaN counts as singular)
        if a[p][c].abs().is_nan() || a[p][c].abs() <= 1e-14 {
            return None;
        }
        a.swap(c, p);
        b.swap(c, p);
        for r in c + 1..4 {
            let f = a[r][c] / a[c][c];
            let pivot = a[c];
            for (x, y) in a[r].iter_mut().zip(pivot).skip(c) {
                *x -= f * y;
            }
            b[r] -= f * b[c];
        }
    }
    let mut x = [0.0; 4];
    for r in (0..4).rev() {
        let s: f64 = (r + 1..4).map(|k| a[r][k] * x[k]).sum();
        x[r] = (b[r] - s) / a[r][r];
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::branch::{Family, boundary, branches};
    use crate::sweep::SweepSettings;

    /// A curve cut by the cap on points says so, and where it started.
    #[test]
    fn a_curve_at_its_cap_on_points_says_so() {
        let mut params = crate::preset::Preset::load("fig02c").unwrap().1.params;
        params.rk = 0.25;
        let s = ContinuationSettings::default();
        let family = Family::in_omega(&params, s);
        let (bs, _) = branches(&family, &SweepSettings::default(), &[], &|| false);
        let (b, e) = bs
            .iter()
            .flat_map(|b| b.events.iter().map(move |e| (b, e)))
            .find(|(_, e)| e.event == Event::Fold)
            .expect("fig02c has folds");
        let q = &b.points[e.index];
        let along = ContinuationSettings {
            from: 0.25,
            to: 2.0,
            initial_step: 0.02,
            max_points: 3,
            ..ContinuationSettings::default()
        };
        let start = BoundaryStart {
            param: ParamId::Rk,
            kind: Event::Fold,
            orbit: Seed {
                x: q.x,
                mu: e.mu,
                m: q.period,
            },
        };
        let curve = boundary(
            &params,
            start,
            (0.2, 2.0),
            &along,
            &mut Work::default(),
            &|| false,
        );
        assert_eq!(curve.points.len(), 3);
        assert_eq!(curve.end, End::MaxPoints);
        assert_eq!(curve.located, e.mu);
    }
}
