//! Attractors, basins and basin stability as rows. An attractor's row:
//! `id`, `kind`, `period`, `impact`, the metric columns, `x0_p`, `x0_v`,
//! `max_multiplier`, `lyapunov`, `fraction`, `fraction_se`, `branch`. A
//! basin cell's: `p0`, `v0`, `attractor`, `period`, `impact`, `f_rms` (of
//! the attractor reached), `periods`. A stability row: `omega`, then the
//! attractor's row with `attractor` for its id. A basins file's head
//! carries each attractor as a `# attractor: {json}` line, its strobe points
//! too, so that the shards of one run can be matched attractor by attractor.

use super::columns::{ColumnError, Columns, columns};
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

/// The columns of [`attractors_csv`], from the same rows.
pub fn attractors_columns(attractors: &[Attractor]) -> Result<Columns, ColumnError> {
    columns(attractor_rows(attractors))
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

/// One row per cell done, in the cells' order (v outer, p inner); the
/// column names alone where none is.
pub fn basins_csv(b: &Basins) -> String {
    let text = csv_of(
        b.cells
            .iter()
            .filter(|c| c.is_done())
            .map(|c| cell_row(b, c)),
    );
    if text.is_empty() {
        return first_line(csv_of([CellRow {
            p0: 0.0,
            v0: 0.0,
            attractor: 0,
            period: None,
            impact: None,
            f_rms: None,
            periods: 0,
        }]));
    }
    text
}

/// The columns of [`basins_csv`], from the same rows (the cells done).
pub fn basins_columns(b: &Basins) -> Result<Columns, ColumnError> {
    columns(
        b.cells
            .iter()
            .filter(|c| c.is_done())
            .map(|c| cell_row(b, c)),
    )
}

/// The column names of a CSV text, with the line end.
fn first_line(csv: String) -> String {
    csv.lines()
        .next()
        .map(|l| format!("{l}\n"))
        .unwrap_or_default()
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

/// One row per attractor per ω; the column names alone where none is.
pub fn stability_csv(rows: &[StabilityRow]) -> String {
    if rows.is_empty() {
        let blank = Attractor {
            id: 0,
            kind: crate::basin::AttractorKind::Periodic,
            period: None,
            impact: crate::sweep::Impact::None,
            metrics: crate::sweep::Metrics::NAN,
            x0: [0.0; 2],
            floquet: None,
            lyapunov: None,
            strobe: Vec::new(),
            fraction: 0.0,
            fraction_se: 0.0,
            branch: None,
        };
        return first_line(csv_of(stability_rows(&[StabilityRow {
            omega: 0.0,
            attractor: blank,
        }])));
    }
    csv_of(stability_rows(rows))
}

/// The columns of [`stability_csv`], from the same rows.
pub fn stability_columns(rows: &[StabilityRow]) -> Result<Columns, ColumnError> {
    columns(stability_rows(rows))
}

/// `{"meta": …, "points": [stability rows]}`.
pub fn stability_json(rows: &[StabilityRow], meta: &Meta) -> String {
    meta.document(stability_rows(rows).collect::<Vec<_>>())
}

/// `# attractor: {json}`: the attractor's row and its strobe points, one
/// line (the identity `hypoid merge` matches across shards).
pub fn attractor_line(a: &Attractor) -> String {
    let mut v = serde_json::to_value(AttractorRow { omega: None, a }).expect("a row serializes");
    if let serde_json::Value::Object(m) = &mut v {
        m.insert("strobe".into(), serde_json::json!(a.strobe));
    }
    format!("{ATTRACTOR_LINE}{v}")
}

/// The prefix of [`attractor_line`].
pub const ATTRACTOR_LINE: &str = "# attractor: ";

/// Aligned columns for a terminal: one line per attractor per ω.
pub fn stability_table(rows: &[StabilityRow]) -> String {
    use crate::names::Named;
    let mut out = format!(
        "{:>8} {:>3} {:>6} {:<14} {:>6} {:<7} {:>10} {:>17}\n",
        "ω", "id", "branch", "kind", "period", "impact", "F RMS", "fraction"
    );
    for r in rows {
        let a = &r.attractor;
        out += &format!(
            "{:>8} {:>3} {:>6} {:<14} {:>6} {:<7} {:>10.6} {:>8.4} ± {:.4}\n",
            crate::short(r.omega),
            a.id,
            a.branch.map_or("-".into(), |b| b.to_string()),
            a.kind.name(),
            a.period.map_or("-".into(), |m| m.to_string()),
            a.impact.name(),
            a.metrics.f_rms,
            a.fraction,
            a.fraction_se
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::Grid;

    #[test]
    fn files_with_no_rows_still_name_their_columns_as_the_issue_lists_them() {
        let g = Grid {
            from: 0.0,
            to: 1.0,
            step: 0.5,
        };
        let empty = Basins {
            omega: 1.0,
            p: g,
            v: g,
            attractors: Vec::new(),
            cells: Vec::new(),
            done: 0,
            work: crate::integrate::Work::default(),
        };
        assert_eq!(
            basins_csv(&empty),
            "p0,v0,attractor,period,impact,f_rms,periods\n"
        );
        let head = stability_csv(&[]);
        assert!(
            head.starts_with("omega,attractor,kind,period,impact,f_rms,")
                && head.ends_with(",fraction,fraction_se,branch\n")
                && head.lines().count() == 1,
            "{head}"
        );
    }
}
