//! The basin map's figure: every initial state (p0, p0′) of a grid at one
//! ω coloured by the attractor its trajectory settles on (grey: none within
//! the budget, black: diverged), each attractor's strobe points marked by a
//! ring, an unstable orbit listed beside them by a triangle; the legend
//! beside the map names each with its period, impact class, F RMS and
//! fraction ± SE. `figure --basins`, `reproduce` and the explorer's `f`
//! draw with [`basin_figure`].

use super::axes;
use super::canvas::{Kind, Painter, render_with};
use super::data::{Axes, Look, Series, Sketch, num};
use super::error::Painted;
use super::legend::{Entry, Ink, Key, Swatch};
use super::style::{Place, Style};
use hypoid_core::Impact;
use hypoid_core::basin::{Attractor, AttractorKind, Basins, DIVERGED, NO_ATTRACTOR};
use plotters::coord::Shift;
use plotters::prelude::*;

/// The attractors' colours by id, cycled: Okabe and Ito's qualitative
/// palette, safe for colour-blind readers (its black is [`DIVERGED_RGB`]'s).
pub const PALETTE: [RGBColor; 7] = [
    RGBColor(0, 114, 178),
    RGBColor(230, 159, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(86, 180, 233),
    RGBColor(213, 94, 0),
    RGBColor(240, 228, 66),
];
/// Cells that reached no attractor within the budget.
pub const NONE_RGB: RGBColor = RGBColor(190, 190, 190);
/// Cells whose trajectory diverged.
pub const DIVERGED_RGB: RGBColor = RGBColor(0, 0, 0);

/// A cell label's colour.
pub fn colour(label: i32) -> RGBColor {
    match label {
        DIVERGED => DIVERGED_RGB,
        l if l >= 0 => PALETTE[l as usize % PALETTE.len()],
        _ => NONE_RGB,
    }
}

/// The map at one ω, titled.
pub struct BasinMap<'a> {
    pub title: String,
    pub basins: &'a Basins,
}

/// The basin map of `basins` as a file of `kind`, `size` figure pixels
/// (the legend's room included), in `style`.
pub fn basin_figure(
    kind: Kind,
    size: (u32, u32),
    style: &Style,
    basins: &Basins,
    title: &str,
) -> Painted<Vec<u8>> {
    let map = BasinMap {
        title: title.to_string(),
        basins,
    };
    render_with(kind, size, style, &map)
}

/// Figure pixels the legend beside the map takes, about.
pub const KEY: u32 = 380;

/// An impact class in words.
pub fn class(i: Impact) -> &'static str {
    match i {
        Impact::None => "no impact",
        Impact::Single => "single-sided",
        Impact::Double => "double-sided",
    }
}

/// What an attractor (or listed orbit) is, in words: `period 1,
/// double-sided, F RMS 2.787`.
pub fn describe(a: &Attractor) -> String {
    let what = match (a.kind, a.period) {
        (AttractorKind::Chaotic, _) => format!(
            "chaotic (λ1 {:.3})",
            a.lyapunov.map_or(f64::NAN, |l| l.largest)
        ),
        (AttractorKind::QuasiPeriodic, _) => "quasi-periodic".into(),
        (AttractorKind::Saddle, m) => format!("saddle, period {}", m.unwrap_or(1)),
        (AttractorKind::Unstable, m) => format!("unstable, period {}", m.unwrap_or(1)),
        (AttractorKind::Periodic, m) => format!("period {}", m.unwrap_or(1)),
    };
    format!("{what}, {}, F RMS {:.3}", class(a.impact), a.metrics.f_rms)
}

/// A fraction and its standard error as percentages.
pub fn percent(f: f64, se: f64) -> String {
    format!("{:.1} ± {:.1} %", 100.0 * f, 100.0 * se)
}

impl BasinMap<'_> {
    /// Whether the cells are the grid's nodes (else random samples).
    fn on_grid(&self) -> bool {
        let b = self.basins;
        b.cells.len() == b.p.len() * b.v.len()
    }

    /// Each label's share of the cells done, with its standard error.
    fn share(&self, label: i32) -> (f64, f64) {
        let done = self.basins.cells.iter().filter(|c| c.is_done());
        let (n, k) = done.fold((0usize, 0usize), |(n, k), c| {
            (n + 1, k + usize::from(c.attractor == label))
        });
        let n = n.max(1) as f64;
        let f = k as f64 / n;
        (f, (f * (1.0 - f) / n).sqrt())
    }

    /// Runs of equal labels along each row of the grid: (p from, p to, v,
    /// label), the cells' edges; or each sample alone.
    fn runs(&self) -> Vec<(f64, f64, f64, i32)> {
        let b = self.basins;
        let (hp, np) = (b.p.step / 2.0, b.p.len());
        if !self.on_grid() {
            return b
                .cells
                .iter()
                .filter(|c| c.is_done())
                .map(|c| (c.p0 - hp, c.p0 + hp, c.v0, c.attractor))
                .collect();
        }
        let mut out: Vec<(f64, f64, f64, i32)> = Vec::new();
        for row in b.cells.chunks(np) {
            let mut open: Option<(f64, f64, f64, i32)> = None;
            for c in row {
                let here = c.is_done().then_some(c.attractor);
                match (&mut open, here) {
                    (Some(r), Some(l)) if r.3 == l => r.1 = c.p0 + hp,
                    _ => {
                        out.extend(open.take());
                        open = here.map(|l| (c.p0 - hp, c.p0 + hp, c.v0, l));
                    }
                }
            }
            out.extend(open);
        }
        out
    }

    fn entries(&self) -> Vec<Entry> {
        let b = self.basins;
        let mut e: Vec<Entry> = b
            .attractors
            .iter()
            .filter(|a| a.kind.attracts())
            .map(|a| {
                let label = format!(
                    "#{} {}: {}",
                    a.id,
                    describe(a),
                    percent(a.fraction, a.fraction_se)
                );
                Entry::new(Swatch::Dot(colour(a.id as i32), 5.0, true), label)
            })
            .collect();
        for (label, what) in [
            (NO_ATTRACTOR, "none within the budget"),
            (DIVERGED, "diverged"),
        ] {
            let (f, se) = self.share(label);
            if f > 0.0 {
                e.push(Entry::new(
                    Swatch::Dot(colour(label), 5.0, true),
                    format!("{what}: {}", percent(f, se)),
                ));
            }
        }
        let has = |k: &[AttractorKind]| b.attractors.iter().any(|a| k.contains(&a.kind));
        if has(&[AttractorKind::Periodic]) {
            e.push(Entry::new(
                Swatch::Dot(BLACK, 4.0, false),
                "an orbit's strobe points (t = 0)",
            ));
        }
        if has(&[AttractorKind::Chaotic, AttractorKind::QuasiPeriodic]) {
            e.push(Entry::new(
                Swatch::Dot(BLACK, 1.5, true),
                "a chaotic or quasi-periodic attractor's strobe cloud",
            ));
        }
        e.extend(b.attractors.iter().filter(|a| !a.kind.attracts()).map(|a| {
            Entry::new(
                Swatch::Triangle(BLACK, false),
                format!("{} (fraction 0)", describe(a)),
            )
        }));
        e
    }

    fn ranges(&self) -> (std::ops::Range<f64>, std::ops::Range<f64>) {
        let (p, v) = (self.basins.p, self.basins.v);
        (
            p.from - p.step / 2.0..p.to + p.step / 2.0,
            v.from - v.step / 2.0..v.to + v.step / 2.0,
        )
    }
}

const X_DESC: &str = "p(0) (units of b)";
const Y_DESC: &str = "p′(0)";
/// Strobe points of a chaotic attractor drawn at most.
const CLOUD: usize = 400;

impl Painter for BasinMap<'_> {
    fn paint<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>, style: &Style) -> Painted {
        let b = self.basins;
        let area = area.titled(&self.title, style.title())?;
        let entries = self.entries();
        let key = Key::new(&area, &entries, style)?;
        // the cells fill the axes: the legend goes beside them
        let beside = Style {
            legend: if style.legend == Place::None {
                Place::None
            } else {
                Place::Outside
            },
            ..*style
        };
        let (x, y) = self.ranges();
        let none = |_: &axes::Chart<'_, DB>| Ink::default();
        let (plot, spot) = axes::layout(&area, &key, (x.clone(), y.clone()), &beside, none)?;
        let mut chart = axes::build(&plot, x, y, style)?;
        axes::mesh(&mut chart, X_DESC, Y_DESC, style)?;
        let hv = b.v.step / 2.0;
        if self.on_grid() {
            chart.draw_series(self.runs().into_iter().map(|(a, z, v, l)| {
                Rectangle::new([(a, v - hv), (z, v + hv)], colour(l).filled())
            }))?;
        } else {
            chart.draw_series(
                b.cells.iter().filter(|c| c.is_done()).map(|c| {
                    Circle::new((c.p0, c.v0), style.px(1.5), colour(c.attractor).filled())
                }),
            )?;
        }
        for a in &b.attractors {
            let pts = a.strobe.iter().take(CLOUD).map(|s| (s[0], s[1]));
            if !a.kind.attracts() {
                chart.draw_series(
                    pts.map(|c| TriangleMarker::new(c, style.px(6.0), style.stroke(BLACK, 1.5))),
                )?;
            } else if a.kind == AttractorKind::Periodic {
                let rings: Vec<(f64, f64)> = pts.collect();
                chart.draw_series(
                    rings
                        .iter()
                        .map(|&c| Circle::new(c, style.px(4.0), WHITE.filled())),
                )?;
                chart.draw_series(
                    rings
                        .iter()
                        .map(|&c| Circle::new(c, style.px(4.0), style.stroke(BLACK, 1.5))),
                )?;
            } else {
                chart.draw_series(pts.map(|c| Circle::new(c, style.px(1.0), BLACK.filled())))?;
            }
        }
        axes::legend(&area, &key, &spot, &chart, style)
    }

    fn sketch(&self) -> Sketch {
        let b = self.basins;
        let hex = |c: RGBColor| format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2);
        let cells = b
            .cells
            .iter()
            .filter(|c| c.is_done())
            .map(|c| {
                vec![
                    num(c.p0),
                    num(c.v0),
                    hex(colour(c.attractor)),
                    c.attractor.to_string(),
                ]
            })
            .collect();
        let mut series = vec![Series {
            name: "cells".into(),
            label: None,
            look: Look::Cells,
            header: ["p0", "v0", "colour", "attractor"]
                .map(String::from)
                .to_vec(),
            rows: cells,
        }];
        for a in &b.attractors {
            let pts: Vec<(f64, f64)> = a.strobe.iter().map(|s| (s[0], s[1])).collect();
            let label = format!("#{} {}", a.id, describe(a));
            let look = if a.kind.attracts() {
                Look::Dots(BLACK, 'o', false)
            } else {
                Look::Dots(BLACK, '^', false)
            };
            series.push(Series::xy(
                &format!("attractor-{}", a.id),
                Some(&label),
                look,
                ["p0", "v0"],
                &pts,
            ));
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
