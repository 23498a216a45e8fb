//! The 2×2 algebra of the pair's state: the period maps' monodromy Φ, the
//! Newton corrections on P(x) − x, the Floquet test functions. One small
//! set of operations on the arrays the integrator already fills (rows of
//! `[[f64; 2]; 2]`), written once, each in the order of operations the
//! solvers had by hand, so that results stay the same to the last bit.

/// A state (p, v), or a direction in it.
pub type Vec2 = [f64; 2];
/// A 2×2 matrix, as rows.
pub type Mat2 = [[f64; 2]; 2];

/// The operations on a [`Mat2`].
pub trait Mat2Ops {
    fn det(&self) -> f64;
    fn trace(&self) -> f64;
    /// The matrix plus `s` times the identity: Φ − I is `shifted(-1.0)`.
    fn shifted(&self, s: f64) -> Mat2;
    /// x with a·x = b by Cramer's rule; `None` where |det a| < `least` or
    /// det a is not finite.
    fn solve(&self, b: Vec2, least: f64) -> Option<Vec2>;
    /// The matrix times `v`.
    fn apply(&self, v: Vec2) -> Vec2;
}

impl Mat2Ops for Mat2 {
    #[inline]
    fn det(&self) -> f64 {
        self[0][0] * self[1][1] - self[0][1] * self[1][0]
    }

    #[inline]
    fn trace(&self) -> f64 {
        self[0][0] + self[1][1]
    }

    #[inline]
    fn shifted(&self, s: f64) -> Mat2 {
        [[self[0][0] + s, self[0][1]], [self[1][0], self[1][1] + s]]
    }

    #[inline]
    fn solve(&self, b: Vec2, least: f64) -> Option<Vec2> {
        let det = self.det();
        if det.abs() < least || !det.is_finite() {
            return None;
        }
        Some([
            (self[1][1] * b[0] - self[0][1] * b[1]) / det,
            (self[0][0] * b[1] - self[1][0] * b[0]) / det,
        ])
    }

    #[inline]
    fn apply(&self, v: Vec2) -> Vec2 {
        [
            self[0][0] * v[0] + self[0][1] * v[1],
            self[1][0] * v[0] + self[1][1] * v[1],
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A rotation by θ scaled by r: det r², trace 2r·cos θ.
    #[test]
    fn det_and_trace_of_a_scaled_rotation() {
        let (r, th) = (1.5f64, 0.7f64);
        let a: Mat2 = [[r * th.cos(), -r * th.sin()], [r * th.sin(), r * th.cos()]];
        assert!((a.det() - r * r).abs() < 1e-14);
        assert!((a.trace() - 2.0 * r * th.cos()).abs() < 1e-14);
    }

    /// Shifting by s adds s to each eigenvalue: of a triangular matrix, the
    /// diagonal.
    #[test]
    fn a_shift_moves_the_diagonal() {
        let a: Mat2 = [[2.0, 5.0], [0.0, -3.0]];
        assert_eq!(a.shifted(-1.0), [[1.0, 5.0], [0.0, -4.0]]);
        assert_eq!(a.shifted(-1.0).det(), -4.0);
    }

    /// [[2, 1], [1, 3]]·(1, −2) = (0, −5), by hand.
    #[test]
    fn apply_multiplies_row_by_column() {
        let a: Mat2 = [[2.0, 1.0], [1.0, 3.0]];
        assert_eq!(a.apply([1.0, -2.0]), [0.0, -5.0]);
    }

    /// [[2, 1], [1, 3]]·(1, −2) = (0, −5): solving gives (1, −2) back; a
    /// singular matrix gives nothing.
    #[test]
    fn cramer_solves_and_refuses_the_singular() {
        let a: Mat2 = [[2.0, 1.0], [1.0, 3.0]];
        let x = a.solve([0.0, -5.0], 1e-12).unwrap();
        assert!(
            (x[0] - 1.0).abs() < 1e-15 && (x[1] + 2.0).abs() < 1e-15,
            "{x:?}"
        );
        assert!([[1.0, 2.0], [2.0, 4.0]].solve([1.0, 1.0], 1e-12).is_none());
        assert!(
            [[f64::NAN, 0.0], [0.0, 1.0]]
                .solve([1.0, 1.0], 1e-12)
                .is_none()
        );
    }
}
