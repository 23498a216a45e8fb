//! The order waterfall: for every point of a sweep, the amplitude spectrum
//! of F or p by order of the mesh frequency, over the steady state's whole
//! period (m mesh periods for a period-m orbit, so order 1/m is a line of
//! its own), or over the measured window where no period was found.
//!
//! Each row is the trace of the point's steady state from its end state
//! (as the explorer's trace panel draws it) transformed by
//! [`crate::spectrum::spectrum`]: the explorer's spectrum at that ω is the
//! same row.

use crate::model::Params;
use crate::spectrum::{Signal, Spectrum, spectrum};
use crate::sweep::trace::trace;
use crate::sweep::{Direction, Kind, Status, SweepPoint, SweepSettings};

/// Uniform samples per mesh period the spectrum is taken from: orders up
/// to 48 before aliasing, far above the default top order.
pub const SAMPLES_PER_PERIOD: usize = 96;
/// Top order by default.
pub const TOP_ORDER: f64 = 6.0;

/// One line of the waterfall: a point's amplitude at one order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrderLine {
    pub omega: f64,
    pub direction: Direction,
    /// Multiples of the mesh frequency (1/m, 2/m, … for period m).
    pub order: f64,
    /// One-sided amplitude of the signal at that order (the model's units).
    pub amplitude: f64,
    pub period: Option<u32>,
    pub kind: Kind,
}

/// Mesh periods a point's spectrum spans: its period, or the window a
/// point without one is measured over.
pub fn window(point: &SweepPoint, settings: &SweepSettings) -> u32 {
    point
        .period
        .unwrap_or(settings.measure.max(settings.measure_unsettled))
}

/// The spectrum of one solved point's steady state; `Err` where the point
/// failed or its trace did.
pub fn point_spectrum(
    params: &Params,
    settings: &SweepSettings,
    point: &SweepPoint,
    (signal, top): (Signal, f64),
    cancel: &dyn Fn() -> bool,
) -> Result<Spectrum, Status> {
    if point.status != Status::Ok {
        return Err(point.status);
    }
    let periods = window(point, settings);
    let (_, tr) = trace(
        params,
        settings,
        point.omega,
        Some(point.end),
        periods,
        SAMPLES_PER_PERIOD,
        cancel,
    )?;
    spectrum(&tr, signal, SAMPLES_PER_PERIOD, top).ok_or(Status::Cancelled)
}

/// The waterfall of `points` (a sweep, either direction, in any order):
/// every order of every solved point, in the points' order; failed points
/// have no lines.
pub fn waterfall(
    params: &Params,
    settings: &SweepSettings,
    points: &[SweepPoint],
    (signal, top): (Signal, f64),
    cancel: &dyn Fn() -> bool,
) -> Vec<OrderLine> {
    let mut out = Vec::new();
    for p in points {
        if cancel() {
            break;
        }
        let Ok(s) = point_spectrum(params, settings, p, (signal, top), cancel) else {
            continue;
        };
        out.extend(
            s.order
                .iter()
                .zip(&s.amplitude)
                .map(|(&order, &amplitude)| OrderLine {
                    omega: p.omega,
                    direction: p.direction,
                    order,
                    amplitude,
                    period: p.period,
                    kind: p.kind,
                }),
        );
    }
    out
}
