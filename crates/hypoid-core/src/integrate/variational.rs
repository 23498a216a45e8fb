//! The gear pair with its variational equations: the state (p, v) and the
//! 2×2 sensitivity Φ = ∂x(t)/∂x(0), whose value after a period is the
//! monodromy matrix (Newton shooting, Floquet multipliers).
//!
//! Layout: [p, v, Φ11, Φ21, Φ12, Φ22] (Φ column by column).

use super::System;
use crate::linalg::Mat2;
use crate::model::{Gear, Mode, Phase};

pub struct Variational<'a> {
    pub gear: &'a Gear,
    /// Apply the saltation matrix at switching events. Always on, except in
    /// the test that shows it is needed.
    pub saltation: bool,
}

/// The state and the identity sensitivity.
pub fn start(x: [f64; 2]) -> [f64; 6] {
    [x[0], x[1], 1.0, 0.0, 0.0, 1.0]
}

/// Φ as rows.
pub fn matrix(y: &[f64; 6]) -> Mat2 {
    [[y[2], y[4]], [y[3], y[5]]]
}

impl System<6> for Variational<'_> {
    fn gear(&self) -> &Gear {
        self.gear
    }

    #[inline(always)]
    fn rhs(&self, ph: Phase, y: &[f64; 6], mode: Mode) -> [f64; 6] {
        let (a, lk) = self.gear.accel_and_stiffness_at(ph, y[0], y[1], mode);
        let c = self.gear.zeta2();
        [
            y[1],
            a,
            y[3],
            -lk * (y[2] + c * y[3]),
            y[5],
            -lk * (y[4] + c * y[5]),
        ]
    }

    /// Φ ← S·Φ with S = [[1, 0], [Δa/v, 1]]: the velocity sensitivity picks up
    /// the jump of the acceleration, as the crossing time moves with the state.
    fn switch(&self, t: f64, mut y: [f64; 6], from: Mode, to: Mode) -> [f64; 6] {
        if self.saltation {
            let s = self.gear.saltation(t, from, to);
            y[3] += s * y[2];
            y[5] += s * y[4];
        }
        y
    }
}
