//! The events of continued branches, one row each: `branch`, `kind`,
//! `omega`, the parameter's column when it is not ω, the multiplier that
//! crossed (`multiplier_re`, `multiplier_im`), `p_min`, and the stability of
//! the branch on either side (`stable_before`, `stable_after`: its computed
//! points before and after the event, in the branch's order). The branch's
//! last point is no event. A CSV of no events still has its header.

use super::branch::{events_before, header_of};
use super::columns::{self, ColumnError, Columns};
use super::{csv_of, finite};
use crate::branch::{Branch, BranchPoint, ContParam, Event, EventAt};
use serde::ser::{Serialize, SerializeStruct, Serializer};

struct EventRow<'a> {
    branch: usize,
    param: ContParam,
    /// The fixed frequency when the parameter is not ω.
    omega: f64,
    event: &'a EventAt,
    /// The event's orbit, if it converged.
    point: Option<BranchPoint>,
    before: Option<bool>,
    after: Option<bool>,
}

impl Serialize for EventRow<'_> {
    fn serialize<S: Serializer>(&self, ser: S) -> Result<S::Ok, S::Error> {
        let mut s = ser.serialize_struct("EventRow", 9)?;
        let e = self.event;
        s.serialize_field("branch", &self.branch)?;
        s.serialize_field("kind", &e.event)?;
        match self.param {
            ContParam::Omega => s.serialize_field("omega", &e.mu)?,
            ContParam::Param(id) => {
                s.serialize_field("omega", &self.omega)?;
                s.serialize_field(id.name(), &e.mu)?;
            }
        }
        let m = self.point.map(|p| e.event.crossing(&p.floquet));
        s.serialize_field("multiplier_re", &m.and_then(|m| finite(m.0)))?;
        s.serialize_field("multiplier_im", &m.and_then(|m| finite(m.1)))?;
        s.serialize_field("p_min", &self.point.and_then(|p| finite(p.metrics.p_min)))?;
        s.serialize_field("stable_before", &self.before)?;
        s.serialize_field("stable_after", &self.after)?;
        s.end()
    }
}

/// The rows of one branch, in the branch's order.
fn rows_of<'a>(b: usize, br: &'a Branch, omega: f64) -> Vec<EventRow<'a>> {
    let stable = |i: Option<usize>| i.and_then(|i| br.points.get(i)).map(BranchPoint::stable);
    let row = |event: &'a EventAt, point, before, after| EventRow {
        branch: b,
        param: br.param,
        omega,
        event,
        point,
        before,
        after,
    };
    let mut out = Vec::new();
    for i in 0..br.points.len() {
        for (e, _) in events_before(br, i) {
            out.push(row(e, e.point, stable(i.checked_sub(1)), stable(Some(i))));
        }
        // a branch point is a point of the branch: the branch of the half
        // period goes on past it
        for e in br
            .events
            .iter()
            .filter(|e| e.index == i && e.event == Event::BranchPoint)
        {
            out.push(row(e, e.point, stable(i.checked_sub(1)), stable(Some(i))));
        }
    }
    out
}

fn event_rows(omega: f64, branches: &[Branch]) -> Vec<EventRow<'_>> {
    branches
        .iter()
        .enumerate()
        .flat_map(|(b, br)| rows_of(b, br, omega))
        .collect()
}

/// `f` of the row that names the columns of no event: the columns from the
/// serializer, so they cannot drift from the rows.
fn no_event<R>(param: ContParam, f: impl FnOnce(EventRow) -> R) -> R {
    let none = EventAt {
        event: Event::Fold,
        mu: f64::NAN,
        index: 0,
        point: None,
    };
    f(EventRow {
        branch: 0,
        param,
        omega: f64::NAN,
        event: &none,
        point: None,
        before: None,
        after: None,
    })
}

/// The events of branches continued in `param` (`omega`: the fixed
/// frequency when `param` is not ω).
pub fn events_csv(param: ContParam, omega: f64, branches: &[Branch]) -> String {
    let rows = event_rows(omega, branches);
    if rows.is_empty() {
        return no_event(param, |r| header_of(r));
    }
    csv_of(rows)
}

/// The same rows as typed columns, named and ordered as the CSV's.
pub fn events_columns(
    param: ContParam,
    omega: f64,
    branches: &[Branch],
) -> Result<Columns, ColumnError> {
    let rows = event_rows(omega, branches);
    if rows.is_empty() {
        return no_event(param, |r| columns::header(r));
    }
    columns::columns(rows)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::param::ParamId;

    #[test]
    fn no_events_still_give_the_columns_the_issue_names() {
        assert_eq!(
            events_csv(ContParam::Omega, 1.0, &[]),
            "branch,kind,omega,multiplier_re,multiplier_im,p_min,stable_before,stable_after\n"
        );
        assert_eq!(
            events_csv(ContParam::Param(ParamId::Rk), 1.0, &[]),
            "branch,kind,omega,rk,multiplier_re,multiplier_im,p_min,stable_before,stable_after\n"
        );
    }
}
