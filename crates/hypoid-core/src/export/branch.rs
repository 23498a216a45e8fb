//! Writers for continued branches: one row per branch point. A CSV of no
//! rows still has its header, so that a reader sees the columns.

use super::columns::{self, ColumnError, Columns};
use super::{csv_of, finite};
use crate::branch::{Boundary, BoundaryPoint, Branch, BranchPoint, ContParam, End, Event, EventAt};
use crate::metric::{Metric, Metrics};
use crate::param::ParamId;
use crate::sweep::{Floquet, Impact};
use crate::units::Scales;
use serde::ser::{Serialize, SerializeStruct, Serializer};

/// A branch point as a row: `branch`, `index`, the parameter (named as in
/// files: `omega`, `rk`, …), the metric columns, `impact`, `period`,
/// `max_multiplier`, `stable`, `event`. An event is a row of its own at its
/// located orbit, between the two computed points it lies between, with no
/// `index` (that numbers the computed points); a computed point's `event`
/// is one at the point itself: the branch's end or a branch point.
struct Row<'a> {
    branch: usize,
    index: Option<usize>,
    param: ContParam,
    point: BranchPoint,
    units: Option<&'a Scales>,
}

impl Serialize for Row<'_> {
    fn serialize<S: Serializer>(&self, ser: S) -> Result<S::Ok, S::Error> {
        let p = &self.point;
        let mut s = ser.serialize_struct("BranchRow", Metric::ALL.len() + 8 + super::SI_FIELDS)?;
        s.serialize_field("branch", &self.branch)?;
        s.serialize_field("index", &self.index)?;
        s.serialize_field(self.param.name(), &tidy(p.mu))?;
        for &m in Metric::ALL {
            s.serialize_field(m.name(), &finite(m.of(&p.metrics)))?;
        }
        s.serialize_field("impact", &p.impact)?;
        s.serialize_field("period", &p.period)?;
        s.serialize_field("max_multiplier", &finite(p.floquet.max_modulus()))?;
        s.serialize_field(
            "stable",
            &p.floquet.max_modulus().is_finite().then(|| p.stable()),
        )?;
        s.serialize_field("event", &p.event)?;
        if let Some(u) = self.units {
            let omega = (self.param == ContParam::Omega).then_some(p.mu);
            super::si_fields(&mut s, u, omega, &p.metrics)?;
        }
        s.end()
    }
}

/// The located events of `br` between its points `index − 1` and `index`,
/// in the order the branch passes them, each as its orbit (where no orbit
/// converged, only μ is known: the metrics are empty).
pub(super) fn events_before(br: &Branch, index: usize) -> Vec<(&EventAt, BranchPoint)> {
    let Some(prev) = index.checked_sub(1).and_then(|i| br.points.get(i)) else {
        return Vec::new();
    };
    let from = |p: &BranchPoint| {
        (p.x[0] - prev.x[0])
            .hypot(p.x[1] - prev.x[1])
            .hypot(p.mu - prev.mu)
    };
    let mut out: Vec<(&EventAt, BranchPoint)> = br
        .events
        .iter()
        .filter(|e| e.index == index && e.event != Event::BranchPoint)
        .map(|e| {
            let p = e.point.unwrap_or(BranchPoint {
                mu: e.mu,
                event: Some(e.event),
                period: prev.period,
                impact: prev.impact,
                ..PLACEHOLDER
            });
            (e, p)
        })
        .collect();
    out.sort_by(|a, b| from(&a.1).total_cmp(&from(&b.1)));
    out
}

fn rows<'a>(branches: &'a [Branch], units: Option<&'a Scales>) -> impl Iterator<Item = Row<'a>> {
    branches.iter().enumerate().flat_map(move |(b, br)| {
        br.points.iter().enumerate().flat_map(move |(i, point)| {
            let row = |index, point| Row {
                branch: b,
                index,
                param: br.param,
                point,
                units,
            };
            let mut out: Vec<Row> = events_before(br, i)
                .into_iter()
                .map(|(_, p)| row(None, p))
                .collect();
            out.push(row(Some(i), *point));
            out
        })
    })
}

/// The parameter's value as written: the shortest decimal within two ulps
/// of it, so that a value reached by adding decimal steps (0.1 + 0.02)
/// reads as the decimal the steps mean (0.12, not 0.12000000000000001), as
/// a sweep's frequencies do; any other value exactly as it is.
fn tidy(x: f64) -> f64 {
    if !x.is_finite() || x == 0.0 {
        return x;
    }
    let ulp = f64::from_bits(x.abs().to_bits() + 1) - x.abs();
    (0..15)
        .filter_map(|digits| format!("{x:.digits$e}").parse::<f64>().ok())
        .find(|y| (y - x).abs() <= 2.0 * ulp)
        .unwrap_or(x)
}

/// The header line of a CSV of `T` rows, from one placeholder row.
pub(super) fn header_of<T: Serialize>(row: T) -> String {
    let text = csv_of([row]);
    text.lines()
        .next()
        .map_or(String::new(), |h| h.to_string() + "\n")
}

/// A point of no branch: its row gives the columns.
pub(super) const PLACEHOLDER: BranchPoint = BranchPoint {
    mu: f64::NAN,
    x: [f64::NAN; 2],
    period: 1,
    metrics: Metrics::NAN,
    impact: Impact::None,
    floquet: Floquet {
        multipliers: [(f64::NAN, f64::NAN); 2],
    },
    event: None,
};

/// The row that names the columns of no branch.
fn no_branch(param: ContParam, units: Option<&Scales>) -> Row<'_> {
    Row {
        branch: 0,
        index: Some(0),
        param,
        point: PLACEHOLDER,
        units,
    }
}

/// Branches continued in `param`; with `units`, the SI columns follow (rpm
/// and Hz where the parameter is ω).
pub fn branches_csv(param: ContParam, branches: &[Branch], units: Option<&Scales>) -> String {
    if branches.iter().all(|b| b.points.is_empty()) {
        return header_of(no_branch(param, units));
    }
    csv_of(rows(branches, units))
}

/// The same rows as typed columns, named and ordered as the CSV's.
pub fn branches_columns(
    param: ContParam,
    branches: &[Branch],
    units: Option<&Scales>,
) -> Result<Columns, ColumnError> {
    if branches.iter().all(|b| b.points.is_empty()) {
        return columns::header(no_branch(param, units));
    }
    columns::columns(rows(branches, units))
}

pub fn branches_json(branches: &[Branch], meta: &super::Meta, units: Option<&Scales>) -> String {
    let rows: Vec<_> = rows(branches, units).collect();
    meta.document(rows)
}

/// Aligned columns; unstable points and events stand out.
pub fn branches_table(branches: &[Branch]) -> String {
    use crate::names::Named;
    let mut out = String::new();
    for (b, br) in branches.iter().enumerate() {
        out += &format!(
            "branch {b}: {} points, ended: {}\n",
            br.points.len(),
            br.end.name()
        );
        out += &format!(
            "{:>5} {:>9} {:>10} {:>10} {:<7} {:>2} {:>8} {:<8} {}\n",
            "index",
            br.param.name(),
            Metric::FRms.label(),
            Metric::PMin.label(),
            "impact",
            "m",
            "max |μ|",
            "",
            "event"
        );
        for (i, p) in br.points.iter().enumerate() {
            for (_, e) in events_before(br, i) {
                out += &table_line("-", &e);
            }
            out += &table_line(&i.to_string(), p);
        }
    }
    out
}

/// One point of [`branches_table`].
fn table_line(index: &str, p: &BranchPoint) -> String {
    use crate::names::Named;
    format!(
        "{index:>5} {:>9.5} {:>10.5} {:>10.5} {:<7} {:>2} {:>8.4} {:<8} {}\n",
        p.mu,
        p.metrics.f_rms,
        p.metrics.p_min,
        p.impact.name(),
        p.period,
        p.floquet.max_modulus(),
        if p.stable() { "stable" } else { "UNSTABLE" },
        p.event.map_or("", super::super::names::Named::name)
    )
}

/// A boundary point as a row: `curve`, `kind`, `omega`, the parameter,
/// `p_min`, `other_multiplier`, `joins_stable`.
struct BoundaryRow<'a> {
    curve: usize,
    b: &'a Boundary,
    p: &'a BoundaryPoint,
}

impl Serialize for BoundaryRow<'_> {
    fn serialize<S: Serializer>(&self, ser: S) -> Result<S::Ok, S::Error> {
        let mut s = ser.serialize_struct("BoundaryRow", 7)?;
        s.serialize_field("curve", &self.curve)?;
        s.serialize_field("kind", &self.b.kind)?;
        s.serialize_field("omega", &self.p.omega)?;
        s.serialize_field(self.b.param.name(), &tidy(self.p.mu))?;
        s.serialize_field("p_min", &self.p.p_min)?;
        s.serialize_field("other_multiplier", &self.p.other_multiplier)?;
        // the multiplier that does not cross is inside the unit circle: the
        // event joins a stable orbit to an unstable one
        s.serialize_field("joins_stable", &(self.p.other_multiplier.abs() < 1.0))?;
        s.end()
    }
}

fn boundary_rows(curves: &[Boundary]) -> impl Iterator<Item = BoundaryRow<'_>> {
    curves
        .iter()
        .enumerate()
        .flat_map(|(curve, b)| b.points.iter().map(move |p| BoundaryRow { curve, b, p }))
}

/// `f` of the row that names the columns of no curve.
fn no_curve<R>(param: ParamId, f: impl FnOnce(BoundaryRow) -> R) -> R {
    let p = BoundaryPoint {
        omega: f64::NAN,
        mu: f64::NAN,
        x: [f64::NAN; 2],
        p_min: f64::NAN,
        other_multiplier: f64::NAN,
    };
    let b = Boundary {
        kind: Event::Fold,
        param,
        period: 1,
        located: f64::NAN,
        seed: f64::NAN,
        points: Vec::new(),
        codim2: Vec::new(),
        begin: End::Range,
        end: End::Range,
    };
    f(BoundaryRow {
        curve: 0,
        b: &b,
        p: &p,
    })
}

/// Boundary curves in the (ω, `param`) plane.
pub fn boundaries_csv(param: ParamId, curves: &[Boundary]) -> String {
    if curves.iter().all(|c| c.points.is_empty()) {
        return no_curve(param, |r| header_of(r));
    }
    csv_of(boundary_rows(curves))
}

/// The same rows as typed columns, named and ordered as the CSV's.
pub fn boundaries_columns(param: ParamId, curves: &[Boundary]) -> Result<Columns, ColumnError> {
    if curves.iter().all(|c| c.points.is_empty()) {
        return no_curve(param, |r| columns::header(r));
    }
    columns::columns(boundary_rows(curves))
}

pub fn boundaries_json(curves: &[Boundary], meta: &super::Meta) -> String {
    let rows: Vec<_> = boundary_rows(curves).collect();
    meta.document(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sum_of_decimal_steps_prints_as_its_decimal_and_other_values_exactly() {
        assert_eq!(0.1 + 0.2, 0.30000000000000004);
        assert_eq!(tidy(0.1 + 0.2), 0.3);
        assert_eq!(tidy(0.1 + 0.02), 0.12);
        assert_eq!(tidy(0.1 + 0.02 + 0.03), 0.15);
        // values that are no short decimal stay as they are, to the bit
        for x in [
            0.10174573529414639,
            1.0 / 3.0,
            std::f64::consts::PI,
            -2.0f64.sqrt(),
            1e-300,
        ] {
            assert_eq!(tidy(x).to_bits(), x.to_bits(), "{x}");
        }
        assert!(tidy(f64::NAN).is_nan());
    }

    #[test]
    fn no_rows_still_give_the_header() {
        let csv = branches_csv(ContParam::Param(ParamId::Rk), &[], None);
        assert!(csv.starts_with("branch,index,rk,"), "{csv}");
        assert_eq!(csv.lines().count(), 1);
        assert!(csv.trim_end().ends_with(",event"), "{csv}");
        let names = |cols: Columns| cols.into_iter().map(|c| c.0).collect::<Vec<_>>().join(",");
        let cols = branches_columns(ContParam::Param(ParamId::Rk), &[], None).unwrap();
        assert!(cols.iter().all(|c| c.1.is_empty()));
        assert_eq!(names(cols), csv.trim_end());
        let csv = boundaries_csv(ParamId::Tp, &[]);
        let cols = boundaries_columns(ParamId::Tp, &[]).unwrap();
        assert_eq!(names(cols), csv.trim_end());
        assert_eq!(
            csv,
            "curve,kind,omega,tp,p_min,other_multiplier,joins_stable\n"
        );
    }
}
