//! The order waterfall as rows: `omega`, `direction`, `order`,
//! `amplitude`, `period`, `kind`; one per order per point.

use super::{Meta, csv_of, finite};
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
}

fn rows(lines: &[OrderLine]) -> Vec<LineRow> {
    lines
        .iter()
        .map(|l| LineRow {
            omega: l.omega,
            direction: l.direction,
            order: l.order,
            amplitude: finite(l.amplitude),
            period: l.period,
            kind: l.kind,
        })
        .collect()
}

/// One row per line, the points' order kept.
pub fn waterfall_csv(lines: &[OrderLine]) -> String {
    csv_of(rows(lines))
}

/// `{"meta": …, "points": [rows]}`.
pub fn waterfall_json(lines: &[OrderLine], meta: &Meta) -> String {
    meta.document(rows(lines))
}
