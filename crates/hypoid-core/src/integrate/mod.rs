//! Integration of the gear pair through its contact modes: adaptive
//! Dormand–Prince steps that never straddle a switching surface p = ±d.
//!
//! The right-hand side jumps where the flanks meet (the damping force engages),
//! so a step that crossed a surface is cut back to the crossing found on its
//! dense output, and integration restarts there in the new mode.

pub mod clock;
pub mod control;
pub mod dopri5;
pub mod events;
pub mod variational;

use crate::model::{Gear, Mode, Phase};
use clock::Clock;
use control::StepControl;
use dopri5::{Dense, Step, step};

/// Local error tolerances of the stepper.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Tolerances {
    pub rtol: f64,
    pub atol: f64,
}

impl Default for Tolerances {
    fn default() -> Self {
        Tolerances {
            // measured: F RMS within 1.3e-7 of a 100x tighter run (BENCHMARKS.md)
            rtol: 1e-8,
            atol: 1e-8,
        }
    }
}

/// State of the pair: displacement, velocity, and the contact mode it is in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    pub p: f64,
    pub v: f64,
    pub mode: Mode,
}

/// How an integration gave up.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FailureKind {
    /// The state became non-finite or grew without bound.
    Diverged,
    /// The step size collapsed, or the number of steps exploded.
    StepCollapse,
}

/// Why an integration gave up, and where: the time it had reached (on the
/// clock of the call, which a period map restarts at 0 each period).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Failure {
    pub kind: FailureKind,
    pub t: f64,
}

/// Receives every accepted piece of trajectory, already cut at switching events.
pub trait Observer<const N: usize = 2> {
    /// The dense output over θ ∈ [0, th_end] of one step, in `mode`.
    fn piece(&mut self, dense: &Dense<N>, th_end: f64, mode: Mode);
    /// A switching event at time `t`.
    fn event(&mut self, _t: f64, _from: Mode, _to: Mode) {}
}

impl<const N: usize> Observer<N> for () {
    fn piece(&mut self, _: &Dense<N>, _: f64, _: Mode) {}
}

/// Counts of work done.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Work {
    pub rhs_evals: u64,
    pub steps: u64,
    pub rejected: u64,
    pub events: u64,
}

impl std::ops::AddAssign for Work {
    fn add_assign(&mut self, o: Work) {
        self.rhs_evals += o.rhs_evals;
        self.steps += o.steps;
        self.rejected += o.rejected;
        self.events += o.events;
    }
}

/// What is integrated: the gear pair's state (p, v) first, possibly followed
/// by quantities carried along it (the variational equations).
pub trait System<const N: usize> {
    fn gear(&self) -> &Gear;
    /// Right-hand side in a contact mode, at excitation phase `ph`.
    fn rhs(&self, ph: Phase, y: &[f64; N], mode: Mode) -> [f64; N];
    /// The carried quantities just after a switching event on the surface.
    fn switch(&self, _t: f64, y: [f64; N], _from: Mode, _to: Mode) -> [f64; N] {
        y
    }
    /// Components under error control: the state's; carried ones follow it.
    const CONTROLLED: usize = 2;
}

impl System<2> for Gear {
    fn gear(&self) -> &Gear {
        self
    }
    #[inline(always)]
    fn rhs(&self, ph: Phase, y: &[f64; 2], mode: Mode) -> [f64; 2] {
        [y[1], self.accel_and_stiffness_at(ph, y[0], y[1], mode).0]
    }
}

/// Bound beyond which a state counts as diverged.
const BLOWUP: f64 = 1e8;
/// Cap on steps in one call (a period), against endless chatter.
const MAX_STEPS: u64 = 200_000;

/// Integrates from `t` to `t_end`, starting step control afresh with `h0`, so
/// that the map from one period boundary to the next is a smooth function of
/// the state (a controller carried across periods makes it jitter).
pub fn advance(
    gear: &Gear,
    tol: Tolerances,
    t: f64,
    t_end: f64,
    state: State,
    h0: f64,
    obs: &mut impl Observer<2>,
) -> Result<(State, Work), (Failure, Work)> {
    let (y, mode, work) = advance_system(
        gear,
        tol,
        Span { t, t_end, h0 },
        [state.p, state.v],
        state.mode,
        obs,
    )?;
    Ok((
        State {
            p: y[0],
            v: y[1],
            mode,
        },
        work,
    ))
}

/// What one call integrates over: from `t` to `t_end`, trying `h0` first.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Span {
    pub t: f64,
    pub t_end: f64,
    pub h0: f64,
}

/// [`advance`] for any [`System`]: components 0 and 1 are p and v.
pub fn advance_system<const N: usize, S: System<N>>(
    sys: &S,
    tol: Tolerances,
    span: Span,
    mut y: [f64; N],
    mut mode: Mode,
    obs: &mut impl Observer<N>,
) -> Result<([f64; N], Mode, Work), (Failure, Work)> {
    let Span { mut t, t_end, h0 } = span;
    let gear = sys.gear();
    let mut work = Work::default();
    let mut h = h0.min(t_end - t);
    let h_min = 1e-12 * (t_end - t).max(1.0);
    let mut on_surface: Option<f64> = None;
    let mut zero_events = 0u32;
    let mut control = StepControl::default();

    let clock = Clock::new(gear.omega);
    let clock = &clock;
    let rhs_for = |mode: Mode| move |t: f64, y: &[f64; N]| sys.rhs(clock.phase(t), y, mode);
    let with_events = !gear.symmetric_without_backlash();
    let (mut surf, mut nsurf) = events::surfaces(mode, gear.d);
    if !with_events {
        nsurf = 0;
    }
    let mut f = rhs_for(mode);
    let mut f0 = f(t, &y);
    work.rhs_evals += 1;

    while t < t_end {
        if work.steps + work.rejected > MAX_STEPS {
            return Err((
                Failure {
                    kind: FailureKind::StepCollapse,
                    t,
                },
                work,
            ));
        }
        let last = t + h >= t_end;
        let hh = if last { t_end - t } else { h };
        clock.anchor(t);
        let s: Step<N> = step(&mut f, t, &y, &f0, hh);
        work.rhs_evals += 6;
        let err = s.error_norm_of(S::CONTROLLED, tol.atol, tol.rtol);
        if !err.is_finite() || !s.y1.iter().all(|x| x.abs() < BLOWUP) {
            if hh <= h_min || !y.iter().all(|x| x.is_finite()) {
                return Err((
                    Failure {
                        kind: FailureKind::Diverged,
                        t,
                    },
                    work,
                ));
            }
            h = control.blew_up(hh);
            work.rejected += 1;
            continue;
        }
        if err > 1.0 {
            h = control.rejected(hh, err);
            work.rejected += 1;
            if h < h_min {
                return Err((
                    Failure {
                        kind: FailureKind::StepCollapse,
                        t,
                    },
                    work,
                ));
            }
            continue;
        }
        work.steps += 1;
        let dense = s.dense();
        let exit = if nsurf > 0 {
            events::earliest_exit(&surf, nsurf, &dense, on_surface)
        } else {
            None
        };
        let h_next = control.accepted(hh, err);
        match exit {
            None => {
                obs.piece(&dense, 1.0, mode);
                t = if last { t_end } else { t + hh };
                y = s.y1;
                f0 = s.f1;
                on_surface = None;
                zero_events = 0;
            }
            Some((th, surface)) => {
                obs.piece(&dense, th, mode);
                let te = dense.time(th);
                let mut ye = dense.eval(th);
                obs.event(te, mode, surface.next);
                work.events += 1;
                if th * hh < h_min {
                    zero_events += 1;
                    if zero_events > 50 {
                        return Err((
                            Failure {
                                kind: FailureKind::StepCollapse,
                                t,
                            },
                            work,
                        ));
                    }
                } else {
                    zero_events = 0;
                }
                t = if th >= 1.0 && last { t_end } else { te };
                // Sit exactly on the surface so the new mode starts inside itself.
                ye[0] = surface.level;
                y = sys.switch(t, ye, mode, surface.next);
                mode = surface.next;
                (surf, nsurf) = events::surfaces(mode, gear.d);
                f = rhs_for(mode);
                f0 = f(t, &y);
                work.rhs_evals += 1;
                on_surface = Some(surface.level);
            }
        }
        h = h_next;
    }
    Ok((y, mode, work))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Params, Variant};

    /// Free vibration of a time-invariant piecewise-linear oscillator: every
    /// segment has a closed form, so the switching times are known exactly.
    /// A failure says when it happened: a state that is not finite fails
    /// before its first step, at the time the call started from.
    #[test]
    fn a_failure_records_its_time() {
        let gear = Gear::new(&Params::default(), 1.0);
        let start = State {
            p: f64::NAN,
            v: 0.0,
            mode: Mode::Free,
        };
        let (f, _) =
            advance(&gear, Tolerances::default(), 2.5, 4.0, start, 0.1, &mut ()).unwrap_err();
        assert_eq!(
            f,
            Failure {
                kind: FailureKind::Diverged,
                t: 2.5
            }
        );
    }

    #[test]
    fn locates_contact_events_at_their_exact_times() {
        struct Log(Vec<(f64, Mode)>);
        impl Observer for Log {
            fn piece(&mut self, _: &Dense<2>, _: f64, _: Mode) {}
            fn event(&mut self, t: f64, _: Mode, to: Mode) {
                self.0.push((t, to));
            }
        }
        let zeta: f64 = 0.05;
        let rk: f64 = 1.24;
        let p = Params {
            model: Variant::Full,
            tp: 0.0,
            ea: 0.0,
            zeta,
            rk,
            k1a: 0.0,
            k2a: 0.0,
            lambda_pa: 0.0,
            lambda_ga: 0.0,
            ..Params::default()
        };
        let gear = Gear::new(&p, 1.0);
        let mut log = Log(vec![]);
        let v0 = 0.7;
        let start = State {
            p: 0.0,
            v: v0,
            mode: Mode::Free,
        };
        let tol = Tolerances {
            rtol: 1e-11,
            atol: 1e-11,
        };
        advance(&gear, tol, 0.0, 12.0, start, 0.1, &mut log).unwrap();

        // free flight to p = 1, drive contact (ωn = 1) for half a damped period,
        // free flight back to p = −1, coast contact (ωn = √rk) for half a period.
        let t1 = 1.0 / v0;
        let wd = (1.0 - zeta * zeta).sqrt();
        let t2 = t1 + std::f64::consts::PI / wd;
        let v2 = v0 * (-zeta * std::f64::consts::PI / wd).exp();
        let t3 = t2 + 2.0 / v2;
        let (wn, ze) = (rk.sqrt(), zeta * rk.sqrt());
        let t4 = t3 + std::f64::consts::PI / (wn * (1.0 - ze * ze).sqrt());
        let expect = [
            (t1, Mode::Drive),
            (t2, Mode::Free),
            (t3, Mode::Coast),
            (t4, Mode::Free),
        ];
        assert!(log.0.len() >= 4, "{:?}", log.0);
        for ((t, m), (te, me)) in log.0.iter().zip(expect) {
            assert_eq!(*m, me);
            assert!((t - te).abs() < 1e-8, "event at {t}, exact {te}");
        }
    }

    #[test]
    fn a_contact_entered_and_left_within_one_step_is_not_missed() {
        struct First(Option<(f64, Mode)>);
        impl Observer for First {
            fn piece(&mut self, _: &Dense<2>, _: f64, _: Mode) {}
            fn event(&mut self, t: f64, _: Mode, to: Mode) {
                self.0.get_or_insert((t, to));
            }
        }
        // Free flight under a constant load a = (1+η)·Tp: a parabola whose
        // minimum dips just below the coast flank p = −1 while both ends of
        // one long step lie above it. The dense output is exact for it.
        let eta = 0.74;
        let a = 0.25;
        let p = Params {
            tp: a / (1.0 + eta),
            eta,
            ea: 0.0,
            k1a: 0.0,
            k2a: 0.0,
            lambda_pa: 0.0,
            lambda_ga: 0.0,
            ..Params::default()
        };
        let gear = Gear::new(&p, 1.0);
        let mut first = First(None);
        let (p0, v0) = (-0.99, -0.1);
        let start = State {
            p: p0,
            v: v0,
            mode: Mode::Free,
        };
        let tol = Tolerances {
            rtol: 1e-3,
            atol: 1e-3,
        };
        advance(&gear, tol, 0.0, 3.0, start, 3.0, &mut first).unwrap();
        // p0 + v0·t + a·t²/2 = −1
        let c = p0 + 1.0;
        let exact = (-v0 - (v0 * v0 - 2.0 * a * c).sqrt()) / a;
        let (t, to) = first.0.expect("missed the contact");
        assert_eq!(to, Mode::Coast);
        assert!((t - exact).abs() < 1e-10, "event at {t}, exact {exact}");
    }
}
