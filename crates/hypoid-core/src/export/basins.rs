//! Attractors, basins and basin stability as rows. An attractor's row:
//! `id`, `kind`, `period`, `impact`, the metric columns, `x0_p`, `x0_v`,
//! `max_multiplier`, `lyapunov`, `fraction`, `fraction_se`, `branch`. A
//! basin cell's: `p0`, `v0`, `attractor`, `period`, `impact`, `f_rms` (of
//! the attractor reached), `periods`. A stability row: `omega`, then the
//! attractor's row with `attractor` for its id.

use super::{Meta, csv_of, finite};
use crate::basin::{Attractor, Basins, Cell, StabilityRow};
use crate::metric::Metric;
use serde::Serialize;
use serde::ser::{SerializeStruct, Serializer};

/// Fields of an attractor's row after its metrics.
const ATTRACTOR_FIELDS: usize = Metric::ALL.len() + 10;

struct AttractorRow<'a> {
    omega: Option<f64>,
    a: &'a Attractor,
}

impl Serialize for AttractorRow<'_> {
    fn serialize<S: Serializer>(&self, ser: S) -> Result<S::Ok, S::Error> {
        let mut s = ser.serialize_struct("AttractorRow", ATTRACTOR_FIELDS + 1)?;
        let a = self.a;
        if let Some(w) = self.omega {
            s.serialize_field("omega", &w)?;
            s.serialize_field("attractor", &a.id)?;
        } else {
            s.serialize_field("id", &a.id)?;
        }
        s.serialize_field("kind", &a.kind)?;
        s.serialize_field("period", &a.period)?;
        s.serialize_field("impact", &a.impact)?;
        for &m in Metric::ALL {
            s.serialize_field(m.name(), &finite(m.of(&a.metrics)))?;
        }
        s.serialize_field("x0_p", &a.x0[0])?;
        s.serialize_field("x0_v", &a.x0[1])?;
        s.serialize_field("max_multiplier", &a.max_multiplier())?;
        s.serialize_field("lyapunov", &a.lyapunov.map(|l| l.largest))?;
        s.serialize_field("fraction", &a.fraction)?;
        s.serialize_field("fraction_se", &a.fraction_se)?;
        s.serialize_field("branch", &a.branch)?;
        s.end()
    }
}

#[derive(Serialize)]
struct CellRow {
    p0: f64,
    v0: f64,
    attractor: i32,
    period: Option<u32>,
    impact: Option<crate::sweep::Impact>,
    f_rms: Option<f64>,
    periods: u32,
}

fn cell_row(b: &Basins, c: &Cell) -> CellRow {
    let a = b.attractor(c.attractor);
    CellRow {
        p0: c.p0,
        v0: c.v0,
        attractor: c.attractor,
        period: a.and_then(|a| a.period),
        impact: a.map(|a| a.impact),
        f_rms: a.and_then(|a| finite(a.metrics.f_rms)),
        periods: c.periods,
    }
}

fn attractor_rows(attractors: &[Attractor]) -> impl Iterator<Item = AttractorRow<'_>> {
    attractors.iter().map(|a| AttractorRow { omega: None, a })
}

/// One row per attractor (and listed unstable orbit).
pub fn attractors_csv(attractors: &[Attractor]) -> String {
    csv_of(attractor_rows(attractors))
}

/// `{"meta": …, "points": [attractor rows]}`.
pub fn attractors_json(attractors: &[Attractor], meta: &Meta) -> String {
    meta.document(attractor_rows(attractors).collect::<Vec<_>>())
}

/// Aligned columns for a terminal.
pub fn attractors_table(attractors: &[Attractor]) -> String {
    use crate::names::Named;
    let mut out = format!(
        "{:>3} {:<14} {:>6} {:<7} {:>10} {:>10} {:>9} {:>10} {:>17}\n",
        "id", "kind", "period", "impact", "F RMS", "p min", "max |μ|", "λ1", "fraction"
    );
    let num = |x: Option<f64>| x.map_or("-".into(), |x| format!("{x:.6}"));
    for a in attractors {
        out += &format!(
            "{:>3} {:<14} {:>6} {:<7} {:>10.6} {:>10.6} {:>9} {:>10} {:>8.4} ± {:.4}\n",
            a.id,
            a.kind.name(),
            a.period.map_or("-".into(), |m| m.to_string()),
            a.impact.name(),
            a.metrics.f_rms,
            a.metrics.p_min,
            num(a.max_multiplier()),
            num(a.lyapunov.map(|l| l.largest)),
            a.fraction,
            a.fraction_se
        );
    }
    out
}

/// One row per cell done, in the cells' order (v outer, p inner).
pub fn basins_csv(b: &Basins) -> String {
    csv_of(
        b.cells
            .iter()
            .filter(|c| c.is_done())
            .map(|c| cell_row(b, c)),
    )
}

/// `{"meta": …, "attractors": [rows], "cells": [rows]}`.
pub fn basins_json(b: &Basins, meta: &Meta) -> String {
    #[derive(Serialize)]
    struct Doc<'a> {
        meta: &'a Meta,
        attractors: Vec<AttractorRow<'a>>,
        cells: Vec<CellRow>,
    }
    let doc = Doc {
        meta,
        attractors: attractor_rows(&b.attractors).collect(),
        cells: b
            .cells
            .iter()
            .filter(|c| c.is_done())
            .map(|c| cell_row(b, c))
            .collect(),
    };
    let mut s = serde_json::to_string_pretty(&doc).expect("a document serializes");
    s.push('\n');
    s
}

fn stability_rows(rows: &[StabilityRow]) -> impl Iterator<Item = AttractorRow<'_>> {
    rows.iter().map(|r| AttractorRow {
        omega: Some(r.omega),
        a: &r.attractor,
    })
}

/// One row per attractor per ω.
pub fn stability_csv(rows: &[StabilityRow]) -> String {
    csv_of(stability_rows(rows))
}

/// `{"meta": …, "points": [stability rows]}`.
pub fn stability_json(rows: &[StabilityRow], meta: &Meta) -> String {
    meta.document(stability_rows(rows).collect::<Vec<_>>())
}
