//! The least period of an orbit Newton converged on over m periods.
//!
//! A sweep continues with the period of the previous point, so Newton may
//! run on the m-period map where the orbit already closes after d | m
//! periods (a period-1 orbit is a fixed point of every P^m). Reported as
//! period m its multipliers would be the d-map's to the power m/d, and the
//! two sweeps would disagree about one and the same orbit.

use super::period::PeriodMap;
use super::settle::dist;
use crate::linalg::Mat2;

/// How much closer than the convergence tolerance a shorter map must close:
/// the same slack as the stroboscopic test of marching.
const DIVISOR_SLACK: f64 = 10.0;

/// The least d dividing m (the periods of `pm`) after which the trajectory
/// from `x + shift` is back at `x + shift`, and the monodromy of that d-map.
/// `shift` moves the recorded trajectory of a switch-free map (by Φ(t)·shift,
/// as in `affine.rs`); zero for a trajectory integrated from the orbit.
pub(super) fn least_period(
    pm: &PeriodMap,
    x: [f64; 2],
    shift: [f64; 2],
    tol: f64,
) -> (usize, Mat2) {
    let m = pm.strobe.len();
    let start = [x[0] + shift[0], x[1] + shift[1]];
    for d in (1..m).filter(|d| m.is_multiple_of(*d)) {
        let (end, phi) = pm.strobe[d - 1];
        let moved = [
            end[0] + phi[0][0] * shift[0] + phi[0][1] * shift[1],
            end[1] + phi[1][0] * shift[0] + phi[1][1] * shift[1],
        ];
        if dist(&moved, &start) <= DIVISOR_SLACK * tol {
            return (d, phi);
        }
    }
    (m.max(1), pm.phi)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map(strobe: Vec<([f64; 2], Mat2)>) -> PeriodMap {
        let (end, phi) = *strobe.last().unwrap();
        PeriodMap { end, phi, strobe }
    }

    #[test]
    fn a_fixed_point_of_the_four_period_map_is_reported_at_its_least_period() {
        let id = [[1.0, 0.0], [0.0, 1.0]];
        let half = [[0.5, 0.0], [0.0, 0.5]];
        // period 2: back after 2 periods, not after 1
        let pm = map(vec![
            ([3.0, 1.0], half),
            ([1.0, 2.0], id),
            ([3.0, 1.0], half),
            ([1.0, 2.0], id),
        ]);
        assert_eq!(least_period(&pm, [1.0, 2.0], [0.0, 0.0], 1e-8), (2, id));
        // period 1
        let pm = map(vec![([1.0, 2.0], half); 3]);
        assert_eq!(least_period(&pm, [1.0, 2.0], [0.0, 0.0], 1e-8), (1, half));
        // a shifted trajectory: from x + δ, each end moves by Φ·δ
        let pm = map(vec![([1.5, 2.5], half), ([1.25, 2.25], half)]);
        assert_eq!(least_period(&pm, [1.0, 2.0], [1.0, 1.0], 1e-8), (1, half));
        assert_eq!(least_period(&pm, [1.0, 2.0], [0.0, 0.0], 1e-8).0, 2);
    }
}
