//! The order waterfall: for every point of a sweep, the amplitude spectrum
//! of F or p by order of the mesh frequency, over the steady state's whole
//! period (m mesh periods for a period-m orbit, so order 1/m is a line of
//! its own), or over the measured window where no period was found.
//!
//! Each row is taken from the uniform samples of F and p the sweep's own
//! measurement of the point took ([`Steady`]), not from a second run; the
//! explorer's spectrum at that ω is the same row.

use crate::model::Params;
use crate::spectrum::{Signal, Spectrum, spectrum};
use crate::sweep::steady::Steady;
use crate::sweep::trace::trace;
use crate::sweep::{
    Direction, Kind, Sampled, Status, SweepPoint, SweepSettings, Until, collect_both_sampled,
    collect_sampled,
};

/// Uniform samples per mesh period the spectrum is taken from: orders up
/// to 48 before aliasing, far above the default top order.
pub const SAMPLES_PER_PERIOD: usize = 96;
/// Top order by default.
pub const TOP_ORDER: f64 = 6.0;
/// The highest top order: above it the orders alias at
/// [`SAMPLES_PER_PERIOD`] samples a period (whose Nyquist order is 48).
pub const MAX_ORDER: f64 = 40.0;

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
    point.period.unwrap_or_else(|| settings.unsettled_window())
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

/// The lines of one point's spectrum.
pub fn lines<'a>(point: &'a SweepPoint, s: &'a Spectrum) -> impl Iterator<Item = OrderLine> + 'a {
    s.order
        .iter()
        .zip(&s.amplitude)
        .map(|(&order, &amplitude)| OrderLine {
            omega: point.omega,
            direction: point.direction,
            order,
            amplitude,
            period: point.period,
            kind: point.kind,
        })
}

/// The spectrum of a swept point from the samples its measurement took,
/// or, where it has none though it was solved (a safeguard: the samples
/// must be of the window its result was measured on), from a trace.
pub fn sampled_spectrum(
    params: &Params,
    settings: &SweepSettings,
    (point, steady): (&SweepPoint, Option<&Steady>),
    (signal, top): (Signal, f64),
) -> Option<Spectrum> {
    match steady {
        Some(s) => s.spectrum(signal, top),
        None => point_spectrum(params, settings, point, (signal, top), &|| false).ok(),
    }
}

/// The waterfall of the sweeps in `directions` (the up sweep's lines first
/// when both): every order of every solved point, in sweep order, from the
/// samples each point's measurement took; failed points have no lines.
pub fn waterfall(
    params: &Params,
    settings: &SweepSettings,
    directions: &[Direction],
    (signal, top): (Signal, f64),
) -> Vec<OrderLine> {
    waterfall_until(params, settings, directions, (signal, top), Until::NEVER)
}

/// [`waterfall`], until `until.cancel` says stop (then the lines so far),
/// each point told to `until.seen` as it is solved.
pub fn waterfall_until(
    params: &Params,
    settings: &SweepSettings,
    directions: &[Direction],
    (signal, top): (Signal, f64),
    until: Until,
) -> Vec<OrderLine> {
    let per = SAMPLES_PER_PERIOD;
    let one = |dir| collect_sampled(params, settings, dir, per, until);
    let (up, down): (Sampled, Sampled) = match directions {
        [Direction::Up] => (one(Direction::Up), Vec::new()),
        [Direction::Down] => (Vec::new(), one(Direction::Down)),
        _ => collect_both_sampled(params, settings, per, until),
    };
    let mut out = Vec::new();
    for (p, steady) in up.iter().chain(&down) {
        if (until.cancel)() {
            break;
        }
        if let Some(s) = sampled_spectrum(params, settings, (p, steady.as_ref()), (signal, top)) {
            out.extend(lines(p, &s));
        }
    }
    out
}
