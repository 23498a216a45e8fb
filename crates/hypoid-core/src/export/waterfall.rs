//! The order waterfall as rows: `omega`, `direction`, `order`,
//! `amplitude`, `period`, `kind`; one per order per point. With SI scales,
//! `frequency_hz` (the order's frequency), `pinion_rpm`, and `amplitude_n`
//! (F) or `amplitude_um` (p) follow.

use super::{Meta, csv_of, finite};
use crate::spectrum::Signal;
use crate::units::Scales;
use crate::waterfall::OrderLine;
use serde::Serialize;

#[derive(Serialize)]
struct LineRow {
    omega: f64,
    direction: crate::sweep::Direction,
    order: f64,
    amplitude: Option<f64>,
    period: Option<u32>,
    kind: crate::sweep::Kind,
    #[serde(skip_serializing_if = "Option::is_none")]
    frequency_hz: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pinion_rpm: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    amplitude_n: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    amplitude_um: Option<f64>,
}

fn rows(lines: &[OrderLine], signal: Signal, units: Option<&Scales>) -> Vec<LineRow> {
    lines
        .iter()
        .map(|l| {
            let si = |f: fn(&Scales, f64) -> f64, x: f64| units.and_then(|u| finite(f(u, x)));
            let (n, um) = match signal {
                Signal::Force => (si(Scales::newtons, l.amplitude), None),
                Signal::Displacement => (None, si(Scales::micrometres, l.amplitude)),
            };
            LineRow {
                omega: l.omega,
                direction: l.direction,
                order: l.order,
                amplitude: finite(l.amplitude),
                period: l.period,
                kind: l.kind,
                frequency_hz: si(Scales::mesh_hz, l.order * l.omega),
                pinion_rpm: si(Scales::pinion_rpm, l.omega),
                amplitude_n: n,
                amplitude_um: um,
            }
        })
        .collect()
}

/// One row per line, the points' order kept; the SI columns with `units`.
pub fn waterfall_csv(lines: &[OrderLine], signal: Signal, units: Option<&Scales>) -> String {
    csv_of(rows(lines, signal, units))
}

/// The same rows as typed columns.
pub fn waterfall_columns(
    lines: &[OrderLine],
    signal: Signal,
    units: Option<&Scales>,
) -> Result<super::columns::Columns, super::columns::ColumnError> {
    super::columns::columns(rows(lines, signal, units))
}

/// `{"meta": …, "points": [rows]}`.
pub fn waterfall_json(
    lines: &[OrderLine],
    signal: Signal,
    units: Option<&Scales>,
    meta: &Meta,
) -> String {
    meta.document(rows(lines, signal, units))
}
