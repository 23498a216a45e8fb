//! Hysteresis: whether the up and down sweeps differ at one ω, the
//! `hysteresis` column of a map and the `<>` mark of the table. Here, in the
//! writers' layer, so that both formats (and the map above them) take it
//! from one place.

use crate::sweep::{Status, SweepPoint};

/// Whether the up and down sweeps differ at one cell: another impact class,
/// another period, or F RMS apart by more than 1e-3 relative. Unknown where
/// either point failed, either is unsettled (a transient is no branch, so
/// it makes no band), or neither settled to a period (a chaotic response
/// differs from run to run without being another branch).
pub fn differ(up: &SweepPoint, down: &SweepPoint) -> Option<bool> {
    if up.status != Status::Ok || down.status != Status::Ok {
        return None;
    }
    if !(up.kind.settled() && down.kind.settled()) {
        return None;
    }
    if up.period.is_none() && down.period.is_none() {
        return None;
    }
    let (a, b) = (up.metrics.f_rms, down.metrics.f_rms);
    let rel = (a - b).abs() / a.abs().max(b.abs()).max(1e-12);
    Some(up.impact != down.impact || up.period != down.period || rel > 1e-3)
}
