//! The amplitude spectrum of a trace, in harmonics of the mesh frequency:
//! a period-m orbit shows lines at multiples of 1/m, chaos a broad floor.

use crate::sweep::trace::Trace;
use rustfft::{FftPlanner, num_complex::Complex};
use std::cell::RefCell;

thread_local! {
    /// Plans by length, kept: a sweep takes two spectra a point, of few
    /// lengths (96 m samples), and planning one anew cost more than the
    /// transform (the explorer's sweep, `hypoid bench --latency`).
    static PLANNER: RefCell<FftPlanner<f64>> = RefCell::new(FftPlanner::new());
}

/// Which signal of a trace.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Signal {
    /// The dynamic mesh force F.
    Force,
    /// The relative displacement p.
    Displacement,
}

/// One-sided amplitudes: `amplitude[k]` at `order[k]` mesh harmonics.
#[derive(Clone, Debug, PartialEq)]
pub struct Spectrum {
    pub signal: Signal,
    /// The mean (order 0), apart: it would dwarf every line.
    pub mean: f64,
    pub order: Vec<f64>,
    pub amplitude: Vec<f64>,
}

/// The spectrum of `signal` over the whole mesh periods the trace spans,
/// resampled at `per_period` uniform points a period (the trace also holds
/// contact switches), then transformed. Orders up to `max_order`. `None`
/// for a trace shorter than a period.
pub fn spectrum(tr: &Trace, signal: Signal, per_period: usize, max_order: f64) -> Option<Spectrum> {
    let ys = match signal {
        Signal::Force => &tr.f,
        Signal::Displacement => &tr.p,
    };
    let (t0, t1) = (*tr.t.first()?, *tr.t.last()?);
    let period = 2.0 * std::f64::consts::PI / tr.omega;
    // (a hair of slack: the last sample sits on the period's end)
    let periods = ((t1 - t0) / period + 1e-6).floor() as usize;
    if tr.t.len() < 2 {
        return None;
    }
    let dt = period / per_period as f64;
    let uniform: Vec<f64> = (0..periods * per_period)
        .map(|i| interpolate(&tr.t, ys, t0 + i as f64 * dt))
        .collect();
    uniform_spectrum(&uniform, per_period, max_order, signal)
}

/// The spectrum of `ys`, `per_period` uniform samples a mesh period over
/// whole periods (a trailing part period is left out); `None` for less
/// than a period or fewer than 4 samples a period.
pub fn uniform_spectrum(
    ys: &[f64],
    per_period: usize,
    max_order: f64,
    signal: Signal,
) -> Option<Spectrum> {
    let periods = ys.len().checked_div(per_period)?;
    let n = periods * per_period;
    if periods == 0 || per_period < 4 {
        return None;
    }
    let mut buf: Vec<Complex<f64>> = ys[..n].iter().map(|&y| Complex::new(y, 0.0)).collect();
    PLANNER
        .with_borrow_mut(|p| p.plan_fft_forward(n))
        .process(&mut buf);
    // bin k is k / periods mesh harmonics; one-sided amplitude 2|X|/n
    let top = ((max_order * periods as f64) as usize).min(n / 2);
    let amplitude = (1..=top).map(|k| 2.0 * buf[k].norm() / n as f64).collect();
    let order = (1..=top).map(|k| k as f64 / periods as f64).collect();
    Some(Spectrum {
        signal,
        mean: buf[0].re / n as f64,
        order,
        amplitude,
    })
}

/// y at `t` by linear interpolation in the sorted times `ts`.
fn interpolate(ts: &[f64], ys: &[f64], t: f64) -> f64 {
    let i = ts.partition_point(|&x| x <= t);
    match i {
        0 => ys[0],
        i if i >= ts.len() => ys[ts.len() - 1],
        i => {
            let (a, b) = (ts[i - 1], ts[i]);
            let w = if b > a { (t - a) / (b - a) } else { 0.0 };
            ys[i - 1] + w * (ys[i] - ys[i - 1])
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A trace of `f(t)` over `periods` periods at ω, `per` samples each.
    fn trace(omega: f64, periods: u32, per: usize, f: impl Fn(f64) -> f64) -> Trace {
        let big_t = 2.0 * std::f64::consts::PI / omega;
        let t: Vec<f64> = (0..=periods as usize * per)
            .map(|i| i as f64 * big_t / per as f64)
            .collect();
        Trace {
            omega,
            d: 1.0,
            f: t.iter().map(|&t| f(t)).collect(),
            p: t.iter().map(|&t| -f(t)).collect(),
            v: vec![0.0; t.len()],
            t,
        }
    }

    #[test]
    fn a_cosine_at_the_mesh_frequency_is_one_line_of_its_amplitude() {
        let w = 0.8;
        let tr = trace(w, 4, 96, |t| {
            3.0 + 2.0 * (w * t).cos() + 0.5 * (3.0 * w * t).sin()
        });
        let s = spectrum(&tr, Signal::Force, 96, 8.0).unwrap();
        assert!((s.mean - 3.0).abs() < 1e-9, "{}", s.mean);
        let at = |order: f64| s.amplitude[s.order.iter().position(|&o| o == order).unwrap()];
        assert!((at(1.0) - 2.0).abs() < 1e-9, "{}", at(1.0));
        assert!((at(3.0) - 0.5).abs() < 1e-9, "{}", at(3.0));
        for (o, a) in s.order.iter().zip(&s.amplitude) {
            if *o != 1.0 && *o != 3.0 {
                assert!(*a < 1e-9, "a line at {o}: {a}");
            }
        }
        assert_eq!(s.order.last(), Some(&8.0));
    }

    #[test]
    fn a_period_two_orbit_shows_its_subharmonic() {
        let w = 1.3;
        let tr = trace(w, 4, 96, |t| (w * t).cos() + 0.3 * (0.5 * w * t).cos());
        let s = spectrum(&tr, Signal::Displacement, 96, 4.0).unwrap();
        let half = s.amplitude[s.order.iter().position(|&o| o == 0.5).unwrap()];
        assert!((half - 0.3).abs() < 1e-9, "{half}");
    }
}
