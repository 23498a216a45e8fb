//! Basin stability's figure: each attractor's fraction against ω with its
//! ±SE bars, one curve per piece of a continuation branch the core
//! matched it to (a branch with folds holds two coexisting attractors, one
//! on either side of its unstable middle: the piece tells them apart),
//! the double-sided curves drawn thick, the bands where the up and down
//! sweeps differ shaded.

use super::axes;
use super::basins::{PALETTE, class};
use super::canvas::Painter;
use super::data::{Axes, Look, Series, Sketch, num};
use super::error::Painted;
use super::legend::{Entry, Ink, Key, Swatch};
use super::style::Style;
use hypoid_core::basin::{AttractorKind, StabilityRow};
use hypoid_core::{Branch, Impact};
use plotters::coord::Shift;
use plotters::prelude::*;

/// What one curve follows along ω.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Follows {
    /// The `piece`-th stable run of branch `branch` (counted along it).
    Piece { branch: usize, piece: usize },
    /// An attractor on no branch: by its kind and period.
    Free { kind: u8, period: u32 },
}

/// One attractor's fractions along ω.
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    pub follows: Follows,
    pub label: String,
    /// Some point of it hits both flanks.
    pub double: bool,
    /// (ω, fraction, its SE), in increasing ω.
    pub points: Vec<(f64, f64, f64)>,
}

/// The branch and the piece along it of the core's piece number `g`
/// ([`hypoid_core::basin::BranchOrbit::piece`]: every branch's pieces
/// between changes of stability, numbered along the first branch, then
/// the second, …).
pub fn locate(branches: &[Branch], g: usize) -> Option<(usize, usize)> {
    let mut first = 0;
    for (i, b) in branches.iter().enumerate() {
        let changes = b
            .points
            .windows(2)
            .filter(|w| w[0].stable() != w[1].stable())
            .count();
        let pieces = if b.points.is_empty() { 0 } else { changes + 1 };
        if g < first + pieces {
            return Some((i, g - first));
        }
        first += pieces;
    }
    None
}

/// The rows grouped into curves, attractors matched across ω by the
/// stable piece of the branch they lie on; two attractors of one curve at
/// one ω (a symmetric pair) are summed, their SE that of the sum out of
/// `samples`.
pub fn curves(rows: &[StabilityRow], branches: &[Branch], samples: usize) -> Vec<Curve> {
    let mut out: Vec<Curve> = Vec::new();
    let n = samples.max(1) as f64;
    for r in rows {
        let a = &r.attractor;
        let follows = match a.branch.and_then(|g| locate(branches, g)) {
            Some((branch, piece)) => Follows::Piece { branch, piece },
            None => Follows::Free {
                kind: a.kind as u8,
                period: a.period.unwrap_or(0),
            },
        };
        let i = match out.iter().position(|c| c.follows == follows) {
            Some(i) => i,
            None => {
                out.push(Curve {
                    follows,
                    label: String::new(),
                    double: false,
                    points: Vec::new(),
                });
                out.len() - 1
            }
        };
        let c = &mut out[i];
        c.double |= a.impact == Impact::Double;
        match c.points.iter_mut().find(|p| p.0 == r.omega) {
            Some(p) => {
                p.1 += a.fraction;
                p.2 = (p.1 * (1.0 - p.1) / n).sqrt();
            }
            None => c.points.push((r.omega, a.fraction, a.fraction_se)),
        }
    }
    for c in &mut out {
        c.points.sort_by(|a, b| a.0.total_cmp(&b.0));
        c.label = label(c, rows, branches);
    }
    out.sort_by_key(|c| c.follows);
    out
}

fn label(c: &Curve, rows: &[StabilityRow], branches: &[Branch]) -> String {
    let mine: Vec<&StabilityRow> = rows
        .iter()
        .filter(|r| {
            let a = &r.attractor;
            let on = a.branch.and_then(|g| locate(branches, g));
            match c.follows {
                Follows::Piece { branch, piece } => on == Some((branch, piece)),
                Follows::Free { kind, period } => {
                    on.is_none() && a.kind as u8 == kind && a.period.unwrap_or(0) == period
                }
            }
        })
        .collect();
    let mut classes: Vec<Impact> = mine.iter().map(|r| r.attractor.impact).collect();
    classes.sort_by_key(|i| *i as u8);
    classes.dedup();
    let classes: Vec<&str> = classes.into_iter().map(class).collect();
    let what = match mine.first().map(|r| (r.attractor.kind, r.attractor.period)) {
        Some((AttractorKind::Periodic, Some(m))) => format!("period {m}"),
        Some((AttractorKind::Chaotic, _)) => "chaotic".into(),
        Some((AttractorKind::QuasiPeriodic, _)) => "quasi-periodic".into(),
        _ => "orbit".into(),
    };
    let on = match c.follows {
        Follows::Piece { branch, piece } => {
            // the stable parts counted from 1 along the branch
            let first_unstable = branches[branch].points.first().is_some_and(|p| !p.stable());
            let part = if first_unstable {
                piece.div_ceil(2)
            } else {
                piece / 2 + 1
            };
            format!("branch {branch}, stable part {part}: ")
        }
        Follows::Free { .. } => String::new(),
    };
    format!("{on}{what}, {}", classes.join("/"))
}

/// The figure: curves over the ω range, bands shaded.
pub struct Stability {
    pub title: String,
    pub curves: Vec<Curve>,
    /// Where the up and down sweeps differ: (first, last ω of the band).
    pub bands: Vec<(f64, f64)>,
    /// The ω grid: its range and step (a band is shaded half a step
    /// beyond its end points).
    pub from: f64,
    pub to: f64,
    pub step: f64,
}

const BAND: RGBColor = RGBColor(225, 225, 225);
const X_DESC: &str = "ω (excitation / natural frequency)";
const Y_DESC: &str = "basin fraction";

fn curve_colour(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

fn width(c: &Curve) -> f64 {
    if c.double { 3.0 } else { 1.5 }
}

/// The pieces of a curve between ω where it is missing (one grid step
/// apart at most).
fn runs(c: &Curve, step: f64) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut last = f64::NEG_INFINITY;
    for &(w, f, _) in &c.points {
        if w - last > 1.5 * step || out.is_empty() {
            out.push(Vec::new());
        }
        out.last_mut().expect("a run").push((w, f));
        last = w;
    }
    out
}

impl Painter for Stability {
    fn paint<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>, style: &Style) -> Painted {
        let area = area.titled(&self.title, style.title())?;
        let mut entries: Vec<Entry> = self
            .curves
            .iter()
            .enumerate()
            .map(|(i, c)| {
                let thick = if c.double { " (thick)" } else { "" };
                Entry::new(
                    Swatch::Line(curve_colour(i), width(c), None),
                    format!("{}{thick}", c.label),
                )
            })
            .collect();
        if !self.bands.is_empty() {
            entries.push(Entry::new(
                Swatch::Line(BAND, 10.0, None),
                "up ≠ down (coexistence)",
            ));
        }
        let key = Key::new(&area, &entries, style)?;
        let pad = self.step / 2.0;
        let (x, y) = (self.from - pad..self.to + pad, -0.02..1.05);
        let ink = |ch: &axes::Chart<'_, DB>| Ink {
            lines: self
                .curves
                .iter()
                .flat_map(|c| runs(c, self.step))
                .map(|r| r.iter().map(|&p| axes::px(ch, p)).collect())
                .collect(),
            ..Ink::default()
        };
        let (plot, spot) = axes::layout(&area, &key, (x.clone(), y.clone()), style, ink)?;
        let mut chart = axes::build(&plot, x, y, style)?;
        chart.draw_series(
            self.bands
                .iter()
                .map(|&(a, b)| Rectangle::new([(a - pad, 0.0), (b + pad, 1.0)], BAND.filled())),
        )?;
        axes::mesh(&mut chart, X_DESC, Y_DESC, style)?;
        for (i, c) in self.curves.iter().enumerate() {
            let col = curve_colour(i);
            let bar = pad / 3.0;
            for &(w, f, se) in &c.points {
                let (lo, hi) = ((f - se).max(0.0), (f + se).min(1.0));
                chart.draw_series([
                    PathElement::new(vec![(w, lo), (w, hi)], style.stroke(col, 1.0)),
                    PathElement::new(vec![(w - bar, lo), (w + bar, lo)], style.stroke(col, 1.0)),
                    PathElement::new(vec![(w - bar, hi), (w + bar, hi)], style.stroke(col, 1.0)),
                ])?;
            }
            for r in runs(c, self.step) {
                chart.draw_series(std::iter::once(PathElement::new(
                    r,
                    style.stroke(col, width(c)),
                )))?;
            }
        }
        axes::legend(&area, &key, &spot, &chart, style)
    }

    fn sketch(&self) -> Sketch {
        let mut series = Vec::new();
        for (i, c) in self.curves.iter().enumerate() {
            let col = curve_colour(i);
            series.push(Series {
                name: format!("curve-{i}"),
                label: Some(c.label.clone()),
                look: Look::Line(col, width(c), None),
                header: ["run", "omega", "fraction"].map(String::from).to_vec(),
                rows: runs(c, self.step)
                    .iter()
                    .enumerate()
                    .flat_map(|(k, r)| {
                        r.iter()
                            .map(move |&(w, f)| vec![k.to_string(), num(w), num(f)])
                    })
                    .collect(),
            });
            series.push(Series {
                name: format!("curve-{i}-se"),
                label: None,
                look: Look::Line(col, 1.0, None),
                header: ["run", "omega", "fraction"].map(String::from).to_vec(),
                rows: c
                    .points
                    .iter()
                    .enumerate()
                    .flat_map(|(k, &(w, f, se))| {
                        [f - se, f + se].map(|y| vec![k.to_string(), num(w), num(y)])
                    })
                    .collect(),
            });
        }
        Sketch {
            title: None,
            cols: 1,
            axes: vec![Axes {
                title: self.title.clone(),
                x: X_DESC.into(),
                y: Y_DESC.into(),
                series,
            }],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use hypoid_core::{BranchPoint, ContParam, End, Floquet, Metrics};

    fn point(mu: f64, p: f64, stable: bool) -> BranchPoint {
        let m = if stable { 0.5 } else { 1.5 };
        BranchPoint {
            mu,
            x: [p, 0.0],
            period: 1,
            metrics: Metrics::NAN,
            impact: Impact::None,
            floquet: Floquet {
                multipliers: [(m, 0.0), (0.1, 0.0)],
            },
            event: None,
        }
    }

    fn branch(points: Vec<BranchPoint>) -> Branch {
        Branch {
            param: ContParam::Omega,
            points,
            events: Vec::new(),
            end: End::Range,
        }
    }

    #[test]
    fn pieces_are_numbered_along_the_first_branch_then_the_next() {
        // an S: stable, a fold, unstable, a fold, stable (pieces 0, 1, 2);
        // then a branch stable throughout (piece 3) and an empty one
        let s = branch(vec![
            point(0.0, 0.0, true),
            point(1.0, 1.0, true),
            point(0.95, 1.1, false),
            point(0.2, 2.0, false),
            point(0.25, 2.1, true),
            point(1.2, 3.0, true),
        ]);
        let flat = branch(vec![point(0.0, 5.0, true), point(1.0, 5.0, true)]);
        let all = [s, flat, branch(Vec::new())];
        let found: Vec<Option<(usize, usize)>> = (0..5).map(|g| locate(&all, g)).collect();
        assert_eq!(
            found,
            [Some((0, 0)), Some((0, 1)), Some((0, 2)), Some((1, 0)), None]
        );
    }
}
