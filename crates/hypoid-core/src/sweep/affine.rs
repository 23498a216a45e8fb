//! The orbit of a period without a contact switch, by superposition.
//!
//! Within one contact mode the equation of motion is linear in (p, v), so
//! the period map is affine, P(x) = P(x0) + Φ·(x − x0), and one Newton step
//! lands on the orbit x* = x0 + δ. The Runge–Kutta steps that carried x0
//! and Φ are linear in the initial state too, so the trajectory from x* on
//! the same steps is x(t; x0) + Φ(t)·δ: its dense output is a combination
//! of the recorded one, and the orbit is measured without integrating it
//! again. It holds only while the shifted trajectory keeps to the mode.

use super::measure::Measure;
use crate::integrate::Observer;
use crate::integrate::dopri5::Dense;
use crate::metric::Metrics;
use crate::model::{Gear, Mode};

/// The pieces of the map x0 → P(x0) with its variational equations.
pub(super) struct Recorder {
    pieces: Vec<(Dense<6>, f64, Mode)>,
    events: u32,
}

impl Default for Recorder {
    fn default() -> Self {
        Recorder {
            // most periods take fewer steps: no regrowth, which was 4 % of a sweep
            pieces: Vec::with_capacity(256),
            events: 0,
        }
    }
}

impl Observer<6> for Recorder {
    fn piece(&mut self, dense: &Dense<6>, th_end: f64, mode: Mode) {
        self.pieces.push((*dense, th_end, mode));
    }
    fn event(&mut self, _: f64, _: Mode, _: Mode) {
        self.events += 1;
    }
}

/// Whether a trajectory that stayed in `mode` with these extremes of p
/// never needed a switch.
fn keeps_to(gear: &Gear, mode: Mode, m: &Metrics) -> bool {
    let d = gear.d;
    gear.symmetric_without_backlash()
        || match mode {
            Mode::Drive => m.p_min > d,
            Mode::Coast => m.p_max < -d,
            Mode::Free => m.p_min > -d && m.p_max < d,
        }
}

impl Recorder {
    /// `meas` of the trajectory from x0 + δ, if the recorded map had no
    /// switch and the shifted trajectory needs none either.
    pub fn shifted<'g>(
        &self,
        gear: &Gear,
        mut meas: Measure<'g>,
        delta: [f64; 2],
    ) -> Option<Measure<'g>> {
        let mode = self.pieces.first()?.2;
        if self.events > 0 {
            return None;
        }
        let [dp, dv] = delta;
        // layout [p, v, Φ11, Φ21, Φ12, Φ22]: x(t; x0 + δ) = x(t; x0) + Φ(t)·δ
        let shift = |c: &[f64; 6]| [c[0] + c[2] * dp + c[4] * dv, c[1] + c[3] * dp + c[5] * dv];
        for (dense, th_end, _) in &self.pieces {
            meas.piece(&dense.map(shift), *th_end, mode);
        }
        keeps_to(gear, mode, &meas.metrics()).then_some(meas)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate::{Tolerances, Work};
    use crate::model::Params;
    use crate::sweep::period::period_map;
    use crate::sweep::shoot::newton_step;

    /// The orbit measured by superposition against the orbit integrated
    /// afresh from x0 + δ and measured on its own steps.
    #[test]
    fn superposition_measures_the_orbit_a_fresh_integration_measures() {
        let params = Params::default(); // heavy load: the drive flank stays in contact
        let gear = Gear::new(&params, 0.7);
        let tol = Tolerances::default();
        let x0 = [params.static_deflection() + 0.3, -0.2];
        let mut rec = Recorder::default();
        let mut work = Work::default();
        let pm = period_map(&gear, tol, (x0, 1), true, &mut work, &mut rec).unwrap();
        // one Newton step on P(x) = x
        let r = [pm.end[0] - x0[0], pm.end[1] - x0[1]];
        let d = newton_step(&pm.phi, r).unwrap();
        let by_superposition = rec
            .shifted(&gear, Measure::new(&gear, &params), d)
            .expect("no contact change")
            .metrics();
        let x = [x0[0] + d[0], x0[1] + d[1]];
        let mut meas = Measure::new(&gear, &params);
        let again = period_map(&gear, tol, (x, 1), true, &mut work, &mut meas).unwrap();
        // x0 + δ is the orbit: the fresh integration closes on it
        // (to the settling tolerance, relative to the state as there)
        let scale = x[0].abs().max(x[1].abs()).max(1.0);
        let closes = (again.end[0] - x[0]).abs().max((again.end[1] - x[1]).abs()) / scale;
        assert!(closes < 1e-8, "{closes:e}, events {}", rec.events);
        let fresh = meas.metrics();
        for (a, b) in [
            (by_superposition.f_rms, fresh.f_rms),
            (by_superposition.f_mean, fresh.f_mean),
            (by_superposition.f_max, fresh.f_max),
            (by_superposition.p_min, fresh.p_min),
            (by_superposition.p_rms, fresh.p_rms),
        ] {
            assert!((a - b).abs() < 1e-7 * b.abs().max(1.0), "{a} vs {b}");
        }
    }

    #[test]
    fn a_trajectory_that_would_cross_a_contact_surface_is_refused() {
        // light load: the orbit separates from the drive flank
        let params = Params {
            tp: 0.4,
            ..Params::default()
        };
        let gear = Gear::new(&params, 0.9);
        let x0 = [params.static_deflection(), 0.0];
        let mut rec = Recorder::default();
        let mut work = Work::default();
        period_map(
            &gear,
            Tolerances::default(),
            (x0, 1),
            true,
            &mut work,
            &mut rec,
        )
        .unwrap();
        // a shift far down into the backlash: the drive-mode law no longer holds
        assert!(
            rec.shifted(&gear, Measure::new(&gear, &params), [-2.0, 0.0])
                .is_none()
        );
    }
}
