//! Writers for sweeps and traces (CSV, JSON, aligned table): text only.
//! Writing files (atomically, under a lock, piece by piece) is the shell's
//! (`hypoid::files`), as trippy-core keeps no file formats of its own.

mod basins;
mod branch;
mod codim2;
pub mod columns;
mod events;
mod waterfall;

pub use basins::{
    ATTRACTOR_LINE, attractor_line, attractors_columns, attractors_csv, attractors_json,
    attractors_table, basins_columns, basins_csv, basins_json, stability_columns, stability_csv,
    stability_json, stability_table,
};
pub use branch::{
    boundaries_columns, boundaries_csv, boundaries_json, branches_columns, branches_csv,
    branches_json, branches_table,
};
pub use codim2::{boundary_events_columns, boundary_events_csv};
pub use events::{events_columns, events_csv};
pub use waterfall::{waterfall_columns, waterfall_csv, waterfall_json};

use crate::metric::Metric;
use crate::names::Named;
use crate::sweep::trace::{Sample, Trace};
use crate::sweep::{Direction, Status, SweepPoint};
use crate::units::Scales;
use serde::ser::{Serialize, SerializeStruct, Serializer};
pub(crate) use si::{SI_FIELDS, si_fields};
use std::io::Write;

mod hysteresis;
mod meta;
mod si;

pub use hysteresis::differ;

pub use meta::Meta;

/// One output row: a point of one sweep direction. The header is this row's
/// serialized field names, one column per [`Metric`] among them, so a new
/// metric is a new column without an edit here. NaN metrics of failed points
/// are empty cells in CSV and null in JSON.
struct Row<'a>(&'a SweepPoint, Option<&'a Scales>);

/// A finite value, or nothing.
fn finite(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

impl Serialize for Row<'_> {
    fn serialize<S: Serializer>(&self, ser: S) -> Result<S::Ok, S::Error> {
        let mut s = ser.serialize_struct("Row", POINT_FIELDS + SI_FIELDS)?;
        point_fields(&mut s, self.0)?;
        if let Some(u) = self.1 {
            si_fields(&mut s, u, Some(self.0.omega), &self.0.metrics)?;
        }
        s.end()
    }
}

/// How many fields [`point_fields`] serializes.
pub(crate) const POINT_FIELDS: usize = Metric::ALL.len() + 14;

/// A point's columns, in the order of `sweep`'s CSV: also the middle of a
/// map's row.
pub(crate) fn point_fields<S: SerializeStruct>(s: &mut S, p: &SweepPoint) -> Result<(), S::Error> {
    let ok = p.status == Status::Ok;
    s.serialize_field("omega", &p.omega)?;
    s.serialize_field("direction", &p.direction)?;
    for &m in Metric::ALL {
        s.serialize_field(m.name(), &finite(m.of(&p.metrics)))?;
    }
    s.serialize_field("impact", &ok.then_some(p.impact))?;
    s.serialize_field("periods", &p.periods)?;
    s.serialize_field("period", &p.period)?;
    s.serialize_field("rhs_evals", &p.work.rhs_evals)?;
    s.serialize_field("status", &p.status)?;
    s.serialize_field("solved_by", &p.solved_by)?;
    s.serialize_field("newton_iterations", &p.newton_iterations)?;
    s.serialize_field("max_multiplier", &p.floquet.map(|f| f.max_modulus()))?;
    s.serialize_field("stable", &p.floquet.map(|f| f.stable()))?;
    s.serialize_field("kind", &p.kind)?;
    s.serialize_field("lyapunov", &p.lyapunov.map(|l| l.largest))?;
    s.serialize_field("chaos01", &p.chaos01)?;
    Ok(())
}

/// A trace's rows as typed columns, as [`trace_csv`] writes them.
pub fn trace_columns(
    tr: &Trace,
    units: Option<&Scales>,
) -> Result<columns::Columns, columns::ColumnError> {
    columns::columns(trace_rows(tr, units))
}

/// Rows as CSV text, the header first.
pub(crate) fn csv_of<T: Serialize>(rows: impl IntoIterator<Item = T>) -> String {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        // Only I/O can fail, and a Vec does not.
        w.serialize(r).expect("rows serialize to memory");
    }
    let bytes = w.into_inner().expect("an in-memory writer flushes");
    String::from_utf8(bytes).expect("CSV of numbers and names is UTF-8")
}

/// One CSV row per point, in the order given.
pub fn csv(points: &[SweepPoint]) -> String {
    csv_units(points, None)
}

/// The same, with the SI columns after the others when `units` are given.
pub fn csv_units(points: &[SweepPoint], units: Option<&Scales>) -> String {
    csv_of(points.iter().map(|p| Row(p, units)))
}

/// The same rows as typed columns, named and ordered as the CSV's.
pub fn sweep_columns(
    points: &[SweepPoint],
    units: Option<&Scales>,
) -> Result<columns::Columns, columns::ColumnError> {
    columns::columns(points.iter().map(|p| Row(p, units)))
}

/// The same rows in a JSON document: `{"meta": …, "points": [rows]}`.
pub fn json(points: &[SweepPoint], meta: &Meta, units: Option<&Scales>) -> String {
    let rows: Vec<_> = points.iter().map(|p| Row(p, units)).collect();
    meta.document(rows)
}

/// The metrics of the side-by-side table.
const TABLE_METRICS: [Metric; 3] = [Metric::FRms, Metric::FMax, Metric::PMin];

/// Human-readable table. With both directions the sweeps stand side by side
/// at each ω, and `<>` marks where they differ: the multi-valued region.
pub fn table(points: &[SweepPoint]) -> String {
    let up: Vec<_> = points
        .iter()
        .filter(|p| p.direction == Direction::Up)
        .collect();
    let mut down: Vec<_> = points
        .iter()
        .filter(|p| p.direction == Direction::Down)
        .collect();
    down.sort_by(|a, b| a.omega.total_cmp(&b.omega));
    let cell = |p: &SweepPoint| {
        let class = if p.status == Status::Ok {
            p.impact.name()
        } else {
            p.status.name()
        };
        let per = p.period.map_or_else(|| "-".into(), |m| m.to_string());
        let values: String = TABLE_METRICS
            .iter()
            .map(|m| format!("{:>10.5} ", m.of(&p.metrics)))
            .collect();
        format!("{values}{class:<7} {per:>3}")
    };
    let labels: String = TABLE_METRICS
        .iter()
        .map(|m| format!("{:>10} ", m.label()))
        .collect();
    let head = format!("{labels}{:<7} {:>3}", "impact", "m");
    let width = head.chars().count();
    let mut out = String::new();
    if !up.is_empty() && !down.is_empty() && up.len() == down.len() {
        out += &format!(
            "{:>7}  {:<width$}  {:<width$}\n",
            "", "increasing ω", "decreasing ω"
        );
        out += &format!("{:>7}  {head}  {head}\n", "ω");
        for (u, d) in up.iter().zip(&down) {
            let mark = if differ(u, d) == Some(true) { "<>" } else { "" };
            out += &format!("{:>7.4}  {}  {} {mark}\n", u.omega, cell(u), cell(d));
        }
    } else {
        out += &format!("{:>7} {:<4}  {head}\n", "ω", "dir");
        for p in points {
            out += &format!("{:>7.4} {:<4}  {}\n", p.omega, p.direction.name(), cell(p));
        }
    }
    out
}

/// One stroboscopic point of a steady state: the orbit diagram's dot.
#[derive(serde::Serialize)]
pub struct StrobeRow {
    pub omega: f64,
    pub direction: Direction,
    /// Which period after the point's end state.
    pub k: usize,
    pub p: f64,
    pub v: f64,
}

/// The orbit diagram as CSV: omega, direction, k, p, v.
pub fn strobe_csv(rows: &[StrobeRow]) -> String {
    csv_of(rows)
}

pub fn strobe_json(rows: &[StrobeRow], meta: &Meta) -> String {
    meta.document(rows)
}

/// One sample of a trace, and in SI (seconds, µm, m/s, N) when asked.
struct TraceRow<'a> {
    s: Sample,
    units: Option<&'a Scales>,
}

impl Serialize for TraceRow<'_> {
    fn serialize<S: Serializer>(&self, ser: S) -> Result<S::Ok, S::Error> {
        let x = self.s;
        let mut s = ser.serialize_struct("TraceRow", 8)?;
        s.serialize_field("t", &x.t)?;
        s.serialize_field("p", &x.p)?;
        s.serialize_field("v", &x.v)?;
        s.serialize_field("f", &x.f)?;
        if let Some(u) = self.units {
            s.serialize_field("t_s", &u.seconds(x.t))?;
            s.serialize_field("p_um", &u.micrometres(x.p))?;
            s.serialize_field("v_m_s", &u.metres_per_second(x.v))?;
            s.serialize_field("f_n", &u.newtons(x.f))?;
        }
        s.end()
    }
}

/// A trace as CSV: t, p, v, F, then t_s, p_um, v_m_s, f_n with `units`.
pub fn trace_csv(tr: &Trace, units: Option<&Scales>) -> String {
    csv_of(trace_rows(tr, units))
}

/// A trace's rows, serialized one after the other, none held.
struct TraceRows<'a>(&'a Trace, Option<&'a Scales>);

impl Serialize for TraceRows<'_> {
    fn serialize<S: Serializer>(&self, ser: S) -> Result<S::Ok, S::Error> {
        ser.collect_seq(trace_rows(self.0, self.1))
    }
}

/// A trace's samples as rows.
fn trace_rows<'a>(tr: &'a Trace, units: Option<&'a Scales>) -> impl Iterator<Item = TraceRow<'a>> {
    (0..tr.t.len()).map(move |i| TraceRow {
        s: Sample {
            t: tr.t[i],
            p: tr.p[i],
            v: tr.v[i],
            f: tr.f[i],
        },
        units,
    })
}

/// The same CSV written a row at a time, as the samples are made.
pub struct TraceCsv<'w> {
    w: csv::Writer<&'w mut dyn Write>,
    units: Option<Scales>,
}

impl<'w> TraceCsv<'w> {
    pub fn new(w: &'w mut dyn Write, units: Option<Scales>) -> TraceCsv<'w> {
        TraceCsv {
            w: csv::Writer::from_writer(w),
            units,
        }
    }

    pub fn row(&mut self, s: Sample) -> std::io::Result<()> {
        let units = self.units.as_ref();
        // (an I/O error keeps its kind: a closed pipe is still a closed pipe)
        self.w
            .serialize(TraceRow { s, units })
            .map_err(|e| match e.into_kind() {
                csv::ErrorKind::Io(io) => io,
                other => std::io::Error::other(format!("{other:?}")),
            })
    }

    pub fn finish(mut self) -> std::io::Result<()> {
        self.w.flush()
    }
}

/// A trace as a JSON document, `{"meta": …, "points": [rows]}`, the rows
/// the CSV's (t, p, v, f, and in SI with `units`); the meta's `extra` adds
/// the backlash half-width `d` the contact surfaces p = ±d are at.
pub fn trace_json(tr: &Trace, meta: &Meta, units: Option<&Scales>) -> String {
    let mut meta = meta.clone();
    let extra = meta.extra.get_or_insert_with(|| serde_json::json!({}));
    if let Some(e) = extra.as_object_mut() {
        e.insert("d".into(), tr.d.into());
    }
    meta.document(TraceRows(tr, units))
}
