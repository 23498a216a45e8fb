//! The SI columns `--units si` adds after a row's own: pinion speed and mesh
//! frequency where the row has an ω, then every metric in N or µm, each
//! column named with its unit.

use crate::metric::{Metric, Metrics};
use crate::units::Scales;
use serde::ser::SerializeStruct;

/// Most fields [`si_fields`] adds.
pub(crate) const SI_FIELDS: usize = Metric::ALL.len() + 2;

pub(crate) fn si_fields<S: SerializeStruct>(
    s: &mut S,
    scales: &Scales,
    omega: Option<f64>,
    m: &Metrics,
) -> Result<(), S::Error> {
    if let Some(w) = omega {
        s.serialize_field("pinion_rpm", &scales.pinion_rpm(w))?;
        s.serialize_field("mesh_hz", &scales.mesh_hz(w))?;
    }
    for &id in Metric::ALL {
        let v = id.of(m);
        let si = if id.is_force() {
            scales.newtons(v)
        } else {
            scales.micrometres(v)
        };
        s.serialize_field(id.si_name(), &super::finite(si))?;
    }
    Ok(())
}
