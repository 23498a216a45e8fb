//! Writers for continued branches: one row per branch point.

use super::{csv_of, finite};
use crate::branch::{Boundary, BoundaryPoint, Branch, BranchPoint, ContParam};
use crate::metric::Metric;
use crate::units::Scales;
use serde::ser::{Serialize, SerializeStruct, Serializer};

/// A branch point as a row: `branch`, `index`, the parameter (named as in
/// files: `omega`, `rk`, …), the metric columns, `impact`, `period`,
/// `max_multiplier`, `stable`, `event`.
struct Row<'a> {
    branch: usize,
    index: usize,
    param: ContParam,
    point: &'a BranchPoint,
    units: Option<&'a Scales>,
}

impl Serialize for Row<'_> {
    fn serialize<S: Serializer>(&self, ser: S) -> Result<S::Ok, S::Error> {
        let p = self.point;
        let mut s = ser.serialize_struct("BranchRow", Metric::ALL.len() + 8 + super::SI_FIELDS)?;
        s.serialize_field("branch", &self.branch)?;
        s.serialize_field("index", &self.index)?;
        s.serialize_field(self.param.name(), &p.mu)?;
        for &m in Metric::ALL {
            s.serialize_field(m.name(), &finite(m.of(&p.metrics)))?;
        }
        s.serialize_field("impact", &p.impact)?;
        s.serialize_field("period", &p.period)?;
        s.serialize_field("max_multiplier", &p.floquet.max_modulus())?;
        s.serialize_field("stable", &p.stable())?;
        s.serialize_field("event", &p.event)?;
        if let Some(u) = self.units {
            let omega = (self.param == ContParam::Omega).then_some(p.mu);
            super::si_fields(&mut s, u, omega, &p.metrics)?;
        }
        s.end()
    }
}

fn rows<'a>(branches: &'a [Branch], units: Option<&'a Scales>) -> impl Iterator<Item = Row<'a>> {
    branches.iter().enumerate().flat_map(move |(b, br)| {
        br.points.iter().enumerate().map(move |(i, point)| Row {
            branch: b,
            index: i,
            param: br.param,
            point,
            units,
        })
    })
}

/// With `units`, the SI columns follow (rpm and Hz where the parameter is ω).
pub fn branches_csv(branches: &[Branch], units: Option<&Scales>) -> String {
    csv_of(rows(branches, units))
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
            out += &format!(
                "{i:>5} {:>9.5} {:>10.5} {:>10.5} {:<7} {:>2} {:>8.4} {:<8} {}\n",
                p.mu,
                p.metrics.f_rms,
                p.metrics.p_min,
                p.impact.name(),
                p.period,
                p.floquet.max_modulus(),
                if p.stable() { "stable" } else { "UNSTABLE" },
                p.event.map(|e| e.name()).unwrap_or("")
            );
        }
    }
    out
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
        s.serialize_field(self.b.param.name(), &self.p.mu)?;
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

pub fn boundaries_csv(curves: &[Boundary]) -> String {
    csv_of(boundary_rows(curves))
}

pub fn boundaries_json(curves: &[Boundary], meta: &super::Meta) -> String {
    let rows: Vec<_> = boundary_rows(curves).collect();
    meta.document(rows)
}
