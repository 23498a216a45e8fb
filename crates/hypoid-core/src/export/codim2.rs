//! The events of boundary curves: one row per codimension-2 point and per
//! curve end, `hypoid boundaries --events`. A CSV of no rows still has its
//! header.

use super::branch::header_of;
use super::columns::{self, ColumnError, Columns};
use super::csv_of;
use crate::branch::{Boundary, BoundaryPoint, Codim2Point, End, Event};
use crate::names::Named;
use crate::param::ParamId;
use serde::ser::{Serialize, SerializeStruct, Serializer};

/// One row: `branch` (the curve's index), `kind` (a codimension-2 kind, or
/// at a curve's end why it ends there: `range`, `max_points`, …), `omega`,
/// the parameter, `multiplier_re`, `multiplier_im` (the multiplier on the
/// unit circle), `p_min`, `stable_before`, `stable_after`.
struct EventRow {
    branch: usize,
    param: ParamId,
    point: Codim2Point,
    /// The row's kind when it is a curve's end.
    end: Option<End>,
}

impl Serialize for EventRow {
    fn serialize<S: Serializer>(&self, ser: S) -> Result<S::Ok, S::Error> {
        let p = &self.point;
        let mut s = ser.serialize_struct("EventRow", 9)?;
        s.serialize_field("branch", &self.branch)?;
        s.serialize_field("kind", self.end.map_or(p.kind.name(), Named::name))?;
        s.serialize_field("omega", &super::finite(p.omega))?;
        s.serialize_field(self.param.name(), &super::finite(p.mu))?;
        s.serialize_field("multiplier_re", &p.multiplier.map(|m| m.0))?;
        s.serialize_field("multiplier_im", &p.multiplier.map(|m| m.1))?;
        s.serialize_field("p_min", &super::finite(p.p_min))?;
        s.serialize_field("stable_before", &p.stable_before)?;
        s.serialize_field("stable_after", &p.stable_after)?;
        s.end()
    }
}

/// A curve's end at `q` as a row's point: the curve's multiplier, and on a
/// grazing curve the stability on its side of the end (`inside_after`: the
/// curve lies after the point).
fn end_point(c: &Boundary, q: &BoundaryPoint, inside_after: bool) -> Codim2Point {
    let stable = (c.kind == Event::Grazing).then_some(q.other_multiplier < 1.0);
    Codim2Point {
        kind: crate::branch::Codim2::Turn,
        omega: q.omega,
        mu: q.mu,
        multiplier: match c.kind {
            Event::Fold => Some((1.0, 0.0)),
            Event::PeriodDoubling => Some((-1.0, 0.0)),
            _ => None,
        },
        p_min: q.p_min,
        stable_before: if inside_after { None } else { stable },
        stable_after: if inside_after { stable } else { None },
    }
}

fn rows(param: ParamId, curves: &[Boundary]) -> Vec<EventRow> {
    let mut out = Vec::new();
    for (branch, c) in curves.iter().enumerate() {
        let row = |point, end| EventRow {
            branch,
            param,
            point,
            end,
        };
        let (Some(first), Some(last)) = (c.points.first(), c.points.last()) else {
            continue;
        };
        // an end at a codimension-2 point is that point's row
        if c.begin != End::Codim2 {
            out.push(row(end_point(c, first, true), Some(c.begin)));
        }
        out.extend(c.codim2.iter().map(|p| row(*p, None)));
        if c.end != End::Codim2 {
            out.push(row(end_point(c, last, false), Some(c.end)));
        }
    }
    out
}

/// The row that names the columns of no event.
fn no_event(param: ParamId) -> EventRow {
    let nan = Codim2Point {
        kind: crate::branch::Codim2::Cusp,
        omega: f64::NAN,
        mu: f64::NAN,
        multiplier: None,
        p_min: f64::NAN,
        stable_before: None,
        stable_after: None,
    };
    EventRow {
        branch: 0,
        param,
        point: nan,
        end: None,
    }
}

/// The events of `curves` in the (ω, `param`) plane.
pub fn boundary_events_csv(param: ParamId, curves: &[Boundary]) -> String {
    let rows = rows(param, curves);
    if rows.is_empty() {
        return header_of(no_event(param));
    }
    csv_of(rows)
}

/// The same rows as typed columns, named and ordered as the CSV's.
pub fn boundary_events_columns(
    param: ParamId,
    curves: &[Boundary],
) -> Result<Columns, ColumnError> {
    let rows = rows(param, curves);
    if rows.is_empty() {
        return columns::header(no_event(param));
    }
    columns::columns(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_events_still_give_the_header() {
        assert_eq!(
            boundary_events_csv(ParamId::Rk, &[]),
            "branch,kind,omega,rk,multiplier_re,multiplier_im,p_min,stable_before,stable_after\n"
        );
    }
}
