//! Where a case's two sweeps differ: the multi-valued bands and which way
//! each leans, from the up and down points at each ω of the grid. The
//! reproduce report measures them; basin stability's figure shades them.

use crate::SweepPoint;
use crate::map::differ;

/// Which way a band where the sweeps differ leans: the increasing sweep on
/// the lower branch (it jumps up at the band's top, the decreasing one down
/// at its foot) is a softening jump; on the upper branch a hardening one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lean {
    Softening,
    Hardening,
}

impl Lean {
    pub fn word(self) -> &'static str {
        match self {
            Lean::Softening => "softening",
            Lean::Hardening => "hardening",
        }
    }
}

/// A maximal run of grid points where the up and down sweeps differ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Band {
    pub from: f64,
    pub to: f64,
    pub points: usize,
    pub lean: Lean,
    /// The two sweeps settled to different periods somewhere in the band.
    pub periods_differ: bool,
}

impl Band {
    /// The ω span at grid resolution: each differing point stands for one
    /// step, so a one-point band is one step wide, not zero.
    pub fn width(&self, step: f64) -> f64 {
        self.points as f64 * step
    }
}

/// The up point and the down point at each ω of the grid, in increasing ω
/// (both sweeps hold their points in sweep order, so down runs backwards).
pub fn pairs<'a>(
    up: &'a [SweepPoint],
    down: &'a [SweepPoint],
) -> impl Iterator<Item = (&'a SweepPoint, &'a SweepPoint)> {
    let n = up.len().min(down.len());
    (0..n)
        .map(move |i| (&up[i], &down[down.len() - 1 - i]))
        .filter(|(u, d)| u.omega == d.omega)
}

/// The bands where the sweeps differ, each of one lean; a point where that
/// is unknown ends a band.
pub fn bands(up: &[SweepPoint], down: &[SweepPoint]) -> Vec<Band> {
    let mut out = Vec::new();
    let mut run: Vec<(&SweepPoint, &SweepPoint)> = Vec::new();
    let mut close = |run: &mut Vec<(&SweepPoint, &SweepPoint)>| {
        if let (Some(first), Some(last)) = (run.first(), run.last()) {
            let above: f64 = run
                .iter()
                .map(|(u, d)| u.metrics.f_rms - d.metrics.f_rms)
                .sum();
            out.push(Band {
                from: first.0.omega,
                to: last.0.omega,
                points: run.len(),
                lean: if above > 0.0 {
                    Lean::Hardening
                } else {
                    Lean::Softening
                },
                periods_differ: run.iter().any(|(u, d)| u.period != d.period),
            });
        }
        run.clear();
    };
    let above = |(u, d): (&SweepPoint, &SweepPoint)| u.metrics.f_rms >= d.metrics.f_rms;
    for (u, d) in pairs(up, down) {
        if differ(u, d) != Some(true) {
            close(&mut run);
            continue;
        }
        // a softening band may run straight into a hardening one: where the
        // sweeps cross, one band ends and the next begins
        if run.last().is_some_and(|&last| above(last) != above((u, d))) {
            close(&mut run);
        }
        run.push((u, d));
    }
    close(&mut run);
    out
}
