//! The 0–1 test for chaos (Gottwald and Melbourne, 2004; the correlation
//! form of 2009) on a scalar sequence: the stroboscopic samples of a point.
//!
//! The samples drive a planar walk (p_c, q_c) at angle c per step. A regular
//! sequence gives a bounded walk, a chaotic one diffuses; K is the
//! correlation of the walk's mean square displacement with the lag, near 0
//! for regular motion and near 1 for chaos. The median over many angles c
//! discards the few that resonate with a periodic sequence. It needs no
//! phase-space reconstruction, so it is an opinion independent of the
//! exponents.

use std::f64::consts::PI;

/// Fewest samples the test is run on: below this the lag range (a tenth of
/// the samples) is too short for a correlation.
pub const MIN_SAMPLES: usize = 40;
/// Angles c, spread over (π/5, 4π/5) away from the resonances at 0 and π.
const ANGLES: usize = 48;

/// K of the 0–1 test, or `None` for fewer than [`MIN_SAMPLES`] samples or
/// a constant sequence.
pub fn chaos01(samples: &[f64]) -> Option<f64> {
    let n = samples.len();
    if n < MIN_SAMPLES {
        return None;
    }
    // Taking out the mean removes the walk's drift term (the oscillating
    // correction V_osc of the 2009 paper, which is (Eφ)² times a bounded term).
    let mean = samples.iter().sum::<f64>() / n as f64;
    let phi: Vec<f64> = samples.iter().map(|x| x - mean).collect();
    let var = phi.iter().map(|x| x * x).sum::<f64>() / n as f64;
    if var.partial_cmp(&(1e-300)) != Some(std::cmp::Ordering::Greater) {
        return None;
    }
    let ncut = n / 10;
    let mut ks: Vec<f64> = (0..ANGLES)
        .map(|i| {
            // an irrational offset keeps the angles off rational multiples of π
            let u = (i as f64 + 0.5 + 0.123_456_789 * (i % 3) as f64) / ANGLES as f64;
            k_for_angle(&phi, PI / 5.0 + u * 3.0 * PI / 5.0, ncut)
        })
        .collect();
    ks.sort_by(f64::total_cmp);
    Some(ks[ks.len() / 2])
}

/// K_c: the correlation of the lag n with the mean square displacement
/// M_c(n) of the walk, for n = 1..=ncut.
fn k_for_angle(phi: &[f64], c: f64, ncut: usize) -> f64 {
    let mut p = Vec::with_capacity(phi.len());
    let mut q = Vec::with_capacity(phi.len());
    let (mut sp, mut sq) = (0.0, 0.0);
    for (j, x) in phi.iter().enumerate() {
        let a = (j + 1) as f64 * c;
        sp += x * a.cos();
        sq += x * a.sin();
        p.push(sp);
        q.push(sq);
    }
    let n = phi.len();
    let m: Vec<f64> = (1..=ncut)
        .map(|lag| {
            let s: f64 = (0..n - lag)
                .map(|j| (p[j + lag] - p[j]).powi(2) + (q[j + lag] - q[j]).powi(2))
                .sum();
            s / (n - lag) as f64
        })
        .collect();
    let xi: Vec<f64> = (1..=ncut).map(|l| l as f64).collect();
    correlation(&xi, &m)
}

/// Pearson correlation; 0 where either side is constant.
fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        sab += (x - ma) * (y - mb);
        saa += (x - ma) * (x - ma);
        sbb += (y - mb) * (y - mb);
    }
    if saa > 0.0 && sbb > 0.0 {
        sab / (saa * sbb).sqrt()
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn logistic(r: f64, n: usize) -> Vec<f64> {
        let mut x = 0.312_345;
        (0..n + 100)
            .map(|_| {
                x = r * x * (1.0 - x);
                x
            })
            .skip(100)
            .collect()
    }

    #[test]
    fn the_logistic_map_at_r4_is_chaotic() {
        // Fully developed chaos (Lyapunov exponent ln 2): K → 1 as N grows;
        // Gottwald–Melbourne report K ≈ 0.99 for a few thousand samples.
        let k = chaos01(&logistic(4.0, 2000)).unwrap();
        assert!(k > 0.9, "K = {k}");
        // and the short windows a sweep point has still lean clearly to 1
        let k = chaos01(&logistic(4.0, 200)).unwrap();
        assert!(k > 0.7, "K = {k}");
    }

    #[test]
    fn periodic_sequences_are_regular() {
        // a period-2 and a period-3 sequence, and the logistic map's stable
        // period-4 orbit at r = 3.5
        let p2: Vec<f64> = (0..1000).map(|j| f64::from(j % 2)).collect();
        let p3: Vec<f64> = (0..1000).map(|j| [0.1, 0.7, 0.4][j % 3]).collect();
        for (name, s) in [("p2", p2), ("p3", p3), ("r=3.5", logistic(3.5, 1000))] {
            let k = chaos01(&s).unwrap();
            assert!(k.abs() < 0.15, "{name}: K = {k}");
        }
    }

    #[test]
    fn a_quasi_periodic_sequence_is_regular() {
        // an irrational rotation: bounded walk, K ≈ 0
        let s: Vec<f64> = (0..1000)
            .map(|j| (f64::from(j) * 2.0 * PI * 0.618_033_988_7).sin())
            .collect();
        let k = chaos01(&s).unwrap();
        assert!(k.abs() < 0.2, "K = {k}");
    }

    #[test]
    fn too_short_or_constant_sequences_get_no_verdict() {
        assert_eq!(chaos01(&[0.5; 10]), None);
        assert_eq!(chaos01(&[0.5; 100]), None);
    }
}
