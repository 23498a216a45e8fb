//! Time histories of a steady state (the paper's Fig. 3 b–d).

use super::period::one_period;
use super::{Start, Status, SweepPoint, SweepSettings, solve_point};
use crate::integrate::dopri5::Dense;
use crate::integrate::{Observer, State};
use crate::model::{Gear, Mode, Params};
use crate::sweep::Direction;

/// Samples of p, v and F over whole periods of a steady state.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Trace {
    pub omega: f64,
    /// Dead-zone half-width: the contact surfaces are p = ±d.
    pub d: f64,
    pub t: Vec<f64>,
    pub p: Vec<f64>,
    pub v: Vec<f64>,
    pub f: Vec<f64>,
}

impl Trace {
    /// The contact surfaces the trace moves between.
    pub fn surfaces(&self) -> impl Iterator<Item = f64> + Clone {
        crate::model::contact_surfaces(self.d)
    }
}

/// One sample of a trace: time, displacement, velocity and mesh force.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    pub t: f64,
    pub p: f64,
    pub v: f64,
    pub f: f64,
}

impl Trace {
    fn push(&mut self, s: Sample) {
        self.t.push(s.t);
        self.p.push(s.p);
        self.v.push(s.v);
        self.f.push(s.f);
    }
}

/// Uniform samples, plus every switching point so that contact kinks show.
struct Sampler<'a> {
    gear: &'a Gear,
    offset: f64,
    dt: f64,
    next: f64,
    each: &'a mut dyn FnMut(Sample),
}

impl Sampler<'_> {
    fn push(&mut self, dense: &Dense<2>, th: f64, mode: Mode) {
        let y = dense.eval(th);
        let t = dense.time(th);
        (self.each)(Sample {
            t: self.offset + t,
            p: y[0],
            v: y[1],
            f: self.gear.mesh_force(t, y[0], y[1], mode),
        });
    }
}

impl Observer for Sampler<'_> {
    fn piece(&mut self, dense: &Dense<2>, th_end: f64, mode: Mode) {
        let t_end = dense.time(th_end) + self.offset;
        while self.next <= t_end + 1e-12 {
            let th = ((self.next - self.offset - dense.t0) / dense.h).clamp(0.0, th_end);
            self.push(dense, th, mode);
            self.next += self.dt;
        }
        if th_end < 1.0 {
            self.push(dense, th_end, mode);
        }
    }
}

/// Most samples one trace may be asked for (about 320 MB of t, p, v, F):
/// the CLI's and Python's limit.
pub const MAX_TRACE_SAMPLES: u64 = 10_000_000;

/// Settles at `omega` from `start` (from rest if `None`, as a sweep's first
/// point), then samples `periods` periods, `per_period` samples each.
/// `cancel` is asked every period; a cancelled trace is `Status::Cancelled`.
pub fn trace(
    params: &Params,
    settings: &SweepSettings,
    omega: f64,
    start: Option<State>,
    periods: u32,
    per_period: usize,
    cancel: &dyn Fn() -> bool,
) -> Result<(SweepPoint, Trace), Status> {
    let mut out = Trace {
        omega,
        d: Gear::new(params, omega).d,
        ..Trace::default()
    };
    let shape = (periods, per_period);
    let point = trace_each(params, settings, omega, start, shape, cancel, &mut |s| {
        out.push(s);
    })?;
    Ok((point, out))
}

/// The same, each sample handed to `each` as it is made, so that a long
/// trace is never held: `shape` is (periods, samples per period). On an
/// `Err` the samples given so far are a part of the trace only.
pub fn trace_each(
    params: &Params,
    settings: &SweepSettings,
    omega: f64,
    start: Option<State>,
    (periods, per_period): (u32, usize),
    cancel: &dyn Fn() -> bool,
    each: &mut dyn FnMut(Sample),
) -> Result<SweepPoint, Status> {
    let gear = Gear::new(params, omega);
    let from = match start {
        None => Start::Rest,
        Some(state) => Start::Continue {
            state,
            period: None,
        },
    };
    let point = solve_point(params, settings, (0, Direction::Up, omega), from, cancel);
    if point.status != Status::Ok {
        return Err(point.status);
    }
    let big_t = gear.period();
    let mut s = Sampler {
        gear: &gear,
        offset: 0.0,
        dt: big_t / per_period.max(1) as f64,
        next: 0.0,
        each,
    };
    let mut x = point.end;
    for k in 0..periods {
        if cancel() {
            return Err(Status::Cancelled);
        }
        s.offset = f64::from(k) * big_t;
        match one_period(&gear, settings.tol, x, &mut s) {
            Ok((nx, _)) => x = nx,
            Err((failure, _)) => return Err(failure.into()),
        }
    }
    Ok(point)
}

/// The stroboscopic points x(kT) of a solved point's steady state, for the
/// orbit diagram: its m points for a period-m orbit (marched from its end
/// state), `periods` of them where no period was found.
pub fn strobe(
    params: &Params,
    settings: &SweepSettings,
    point: &SweepPoint,
    periods: usize,
) -> Result<Vec<[f64; 2]>, Status> {
    if point.status != Status::Ok {
        return Err(point.status);
    }
    let gear = Gear::new(params, point.omega);
    let n = point.period.map_or(periods, |m| m as usize).min(periods);
    let mut x = point.end;
    let mut out = Vec::with_capacity(n);
    for _ in 0..n {
        x = one_period(&gear, settings.tol, x, &mut ())
            .map_err(|(f, _)| Status::from(f))?
            .0;
        out.push([x.p, x.v]);
    }
    Ok(out)
}
