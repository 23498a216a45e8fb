//! What is measured of a panel's two sweeps: where they differ (the
//! multi-valued bands and which way they lean), peaks, the impact classes'
//! ω ranges, and how two panels compare point by point. Pure functions of
//! the sweep points; the continued branches are `events.rs`'s.

pub use hypoid_core::bands::{Band, Lean, bands, pairs};
use hypoid_core::map::differ;
use hypoid_core::{Impact, Status, SweepPoint};

fn ok(p: &SweepPoint) -> bool {
    p.status == Status::Ok && p.metrics.f_rms.is_finite()
}

/// Solved and settled: a steady state whose readings count (an unsettled
/// point is a transient).
fn steady(p: &SweepPoint) -> bool {
    ok(p) && p.kind.settled()
}

/// Grid points where it is unknown whether the sweeps differ (a point
/// failed or is unsettled, or neither settled to a period).
pub fn unknown(up: &[SweepPoint], down: &[SweepPoint]) -> Vec<f64> {
    pairs(up, down)
        .filter(|(u, d)| differ(u, d).is_none())
        .map(|(u, _)| u.omega)
        .collect()
}

/// The total width of the bands, at grid resolution.
pub fn total_width(bands: &[Band], step: f64) -> f64 {
    bands.iter().map(|b| b.width(step)).fold(0.0, |a, b| a + b)
}

/// The largest F RMS of a sweep and its ω.
pub fn peak(points: &[SweepPoint]) -> Option<(f64, f64)> {
    points
        .iter()
        .filter(|p| ok(p))
        .map(|p| (p.omega, p.metrics.f_rms))
        .max_by(|a, b| a.1.total_cmp(&b.1))
}

/// The larger peak of the two sweeps.
pub fn peak_both(up: &[SweepPoint], down: &[SweepPoint]) -> Option<(f64, f64)> {
    [peak(up), peak(down)]
        .into_iter()
        .flatten()
        .max_by(|a, b| a.1.total_cmp(&b.1))
}

fn by_omega(points: &[SweepPoint]) -> Vec<&SweepPoint> {
    let mut v: Vec<&SweepPoint> = points.iter().filter(|p| ok(p)).collect();
    v.sort_by(|a, b| a.omega.total_cmp(&b.omega));
    v
}

/// The ω ranges (first and last point of each maximal run) where a sweep's
/// steady states are of `class`.
pub fn class_runs(points: &[SweepPoint], class: Impact) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    let mut open = false;
    for p in by_omega(points) {
        match (p.impact == class, open) {
            (true, true) => out.last_mut().expect("an open run").1 = p.omega,
            (true, false) => out.push((p.omega, p.omega)),
            _ => {}
        }
        open = p.impact == class;
    }
    out
}

/// Points of a sweep of `class`, optionally above some ω.
pub fn class_count(points: &[SweepPoint], class: Impact, above: f64) -> usize {
    points
        .iter()
        .filter(|p| ok(p) && p.impact == class && p.omega > above)
        .count()
}

/// A local maximum of F RMS inside a window of ω, and its prominence: how
/// far it stands above the higher of the two lowest points on either side
/// within the window.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindowPeak {
    pub omega: f64,
    pub f_rms: f64,
    pub prominence: f64,
}

/// The most prominent local maximum of the sweep strictly inside
/// `lo..=hi` (a maximum at the window's edge is the flank of another peak).
pub fn window_peak(points: &[SweepPoint], lo: f64, hi: f64) -> Option<WindowPeak> {
    let (om, w): (Vec<f64>, Vec<f64>) = by_omega(points)
        .into_iter()
        .filter(|p| (lo..=hi).contains(&p.omega))
        .map(|p| (p.omega, p.metrics.f_rms))
        .unzip();
    let low = |s: &[f64]| s.iter().copied().fold(f64::INFINITY, f64::min);
    (1..w.len().saturating_sub(1))
        .filter(|&i| w[i] > w[i - 1] && w[i] >= w[i + 1])
        .map(|i| WindowPeak {
            omega: om[i],
            f_rms: w[i],
            prominence: w[i] - low(&w[..i]).max(low(&w[i + 1..])),
        })
        .max_by(|a, b| a.prominence.total_cmp(&b.prominence))
}

/// The largest step of F RMS between neighbouring points of a sweep (in
/// sweep order) below ω = `below`, and the ω it lands on: the size of its
/// biggest jump. A step to or from an unsettled point is no jump between
/// steady states.
pub fn biggest_jump(points: &[SweepPoint], below: f64) -> Option<(f64, f64)> {
    points
        .windows(2)
        .filter(|w| steady(&w[0]) && steady(&w[1]) && w[0].omega < below && w[1].omega < below)
        .map(|w| (w[1].omega, w[1].metrics.f_rms - w[0].metrics.f_rms))
        .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs()).max(1e-12)
}

/// How two panels' sweeps of one direction compare point by point.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Compare {
    /// Points compared (solved in both).
    pub points: usize,
    /// Largest relative difference of F RMS, and its ω.
    pub max_rel: f64,
    pub at: f64,
    /// Points within 1e-3 relative (the same steady state).
    pub same: usize,
}

/// Compares `a` and `b` (the same grid, the same direction) at the points
/// `keep` accepts.
pub fn compare(
    a: &[SweepPoint],
    b: &[SweepPoint],
    keep: impl Fn(&SweepPoint, &SweepPoint) -> bool,
) -> Compare {
    let mut c = Compare::default();
    for (x, y) in a.iter().zip(b) {
        if !(ok(x) && ok(y) && x.omega == y.omega && keep(x, y)) {
            continue;
        }
        c.points += 1;
        let r = rel(x.metrics.f_rms, y.metrics.f_rms);
        c.same += usize::from(r <= 1e-3);
        if r > c.max_rel {
            (c.max_rel, c.at) = (r, x.omega);
        }
    }
    c
}

/// Neither point hits the coast flank.
pub fn no_double(x: &SweepPoint, y: &SweepPoint) -> bool {
    x.impact != Impact::Double && y.impact != Impact::Double
}

/// How far one panel's F RMS lies from another's point by point: the
/// reading of "little change" that a single peak (often the tip of a
/// hardening branch, which a small shift of its fold moves a lot) cannot
/// give.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Spread {
    /// Points compared: solved and settled in both, both sweeps.
    pub points: usize,
    /// Of them, within `tol` relative.
    pub within: usize,
    /// The median relative difference.
    pub median: f64,
}

impl Spread {
    /// The share of the points within the tolerance (1 when none compared:
    /// nothing differs).
    pub fn share(&self) -> f64 {
        if self.points == 0 {
            1.0
        } else {
            self.within as f64 / self.points as f64
        }
    }
}

/// The spread of `b` about `a` (each an up and a down sweep on one grid):
/// up against up, down against down, at each ω both solved and settled.
pub fn spread(a: [&[SweepPoint]; 2], b: [&[SweepPoint]; 2], tol: f64) -> Spread {
    let mut d: Vec<f64> = a
        .iter()
        .zip(b)
        .flat_map(|(x, y)| x.iter().zip(y))
        .filter(|(x, y)| x.omega == y.omega && steady(x) && steady(y))
        .map(|(x, y)| rel(x.metrics.f_rms, y.metrics.f_rms))
        .collect();
    d.sort_by(f64::total_cmp);
    let n = d.len();
    let median = match n {
        0 => 0.0,
        _ if n % 2 == 1 => d[n / 2],
        _ => 0.5 * (d[n / 2 - 1] + d[n / 2]),
    };
    Spread {
        points: n,
        within: d.iter().filter(|r| **r <= tol).count(),
        median,
    }
}
