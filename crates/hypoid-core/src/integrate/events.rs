//! Switching-surface events: where a step's dense output leaves its contact mode.

use super::dopri5::Dense;
use crate::model::Mode;

/// A surface p = `level` that the current mode must not cross; `side` is +1
/// when the mode lies above it (p ≥ level) and −1 when below.
#[derive(Clone, Copy, Debug)]
pub struct Surface {
    pub level: f64,
    pub side: f64,
    /// The mode the trajectory enters when it crosses.
    pub next: Mode,
}

/// The (at most two) surfaces bounding a mode with dead zone half-width `d`.
pub fn surfaces(mode: Mode, d: f64) -> ([Option<Surface>; 2], usize) {
    let s = |level, side, next| Some(Surface { level, side, next });
    if d == 0.0 {
        return match mode {
            Mode::Drive => ([s(0.0, 1.0, Mode::Coast), None], 1),
            Mode::Coast => ([s(0.0, -1.0, Mode::Drive), None], 1),
            Mode::Free => ([None, None], 0),
        };
    }
    match mode {
        Mode::Drive => ([s(d, 1.0, Mode::Free), None], 1),
        Mode::Coast => ([s(-d, -1.0, Mode::Free), None], 1),
        Mode::Free => ([s(d, -1.0, Mode::Drive), s(-d, 1.0, Mode::Coast)], 2),
    }
}

/// Subintervals a step is sampled in: fine enough to see a contact entered and
/// left within one step, which a sign check at the step's ends misses.
const SAMPLES: usize = 4;

/// Signed distance inside the mode: ≥ 0 while the mode holds.
#[inline(always)]
fn inside<const N: usize>(s: &Surface, dense: &Dense<N>, th: f64) -> f64 {
    s.side * (dense.component(0, th) - s.level)
}

/// Its rate of change, from the dense velocity.
#[inline(always)]
fn inside_rate<const N: usize>(s: &Surface, dense: &Dense<N>, th: f64) -> f64 {
    s.side * dense.component(1, th)
}

/// Root of `g` in [a, b] with g(a) and g(b) of opposite signs (Illinois).
fn illinois(g: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let (mut ga, mut gb) = (g(a), g(b));
    let mut side = 0;
    for _ in 0..100 {
        let c = (a * gb - b * ga) / (gb - ga);
        if !(c > a.min(b) && c < a.max(b)) || (b - a).abs() < 1e-15 {
            return if ga.abs() < gb.abs() { a } else { b };
        }
        let gc = g(c);
        if gc == 0.0 {
            return c;
        }
        if (gc > 0.0) == (gb > 0.0) {
            b = c;
            gb = gc;
            if side == -1 {
                ga *= 0.5;
            }
            side = -1;
        } else {
            a = c;
            ga = gc;
            if side == 1 {
                gb *= 0.5;
            }
            side = 1;
        }
        if (b - a).abs() < 1e-14 {
            break;
        }
    }
    // return the end still inside the mode
    if ga > 0.0 || gb > 0.0 {
        if ga >= gb { a } else { b }
    } else {
        0.5 * (a + b)
    }
}

/// First θ in (0, 1] where the step leaves its mode through `s`, if it does.
/// `started_on` says the step starts on this very surface (just switched).
fn first_exit<const N: usize>(s: &Surface, dense: &Dense<N>, started_on: bool) -> Option<f64> {
    let mut a = 0.0;
    let mut ga = inside(s, dense, 0.0);
    if started_on {
        ga = 0.0;
    }
    let mut ra = inside_rate(s, dense, 0.0);
    for j in 1..=SAMPLES {
        let b = j as f64 / SAMPLES as f64;
        let gb = inside(s, dense, b);
        let rb = inside_rate(s, dense, b);
        let g = |th| inside(s, dense, th);
        if gb < 0.0 {
            if ga > 0.0 {
                return Some(illinois(g, a, b));
            }
            // ga == 0 on a surface just entered: the way out starts after the
            // interior maximum of g, if there is one.
            if ra > 0.0 && rb < 0.0 {
                let m = illinois(|th| inside_rate(s, dense, th), a, b);
                if g(m) > 0.0 {
                    return Some(illinois(g, m, b));
                }
            }
            return Some(a.max(1e-12));
        }
        // Both ends inside: a minimum in between may still poke through.
        if ra < 0.0 && rb > 0.0 {
            let m = illinois(|th| inside_rate(s, dense, th), a, b);
            if g(m) < 0.0 {
                return Some(if ga > 0.0 { illinois(g, a, m) } else { m });
            }
        }
        a = b;
        ga = gb;
        ra = rb;
    }
    None
}

/// The earliest exit of a step through any surface of its mode.
pub fn earliest_exit<const N: usize>(
    surfaces: &[Option<Surface>; 2],
    n: usize,
    dense: &Dense<N>,
    started_on: Option<f64>,
) -> Option<(f64, Surface)> {
    let mut best: Option<(f64, Surface)> = None;
    for s in surfaces.iter().take(n).flatten() {
        let on = started_on == Some(s.level);
        if let Some(th) = first_exit(s, dense, on)
            && best.is_none_or(|(b, _)| th < b)
        {
            best = Some((th, *s));
        }
    }
    best
}
