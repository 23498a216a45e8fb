//! Two claims of section 3.2 about the unequal variations k1a ≠ k2a
//! (Figs. 7 and 8) that the first reading of the paper left out: Fig. 7(a)
//! shows jumps and impacts clearly, and k1a's larger effect shows
//! especially at heavy load.

use super::{Claim, Look, NARROW, Verdict, claim, describe_resonance, sweeps_of};
use crate::reproduce::text::{self, pct};
use hypoid_core::Impact;

/// A jump is clear in a figure when F RMS steps by at least this share of
/// the panel's peak: a tenth of the ordinate's range, not a kink.
pub const CLEAR: f64 = 0.1;

/// Fig. 7(a): jumps (fold pairs at least [`NARROW`] apart, a step of at
/// least [`CLEAR`] of the peak) and tooth impacts (points of either sweep
/// that lose contact).
pub fn clear_jumps(a: &Look) -> Claim {
    let widest = a
        .resonance_pairs()
        .iter()
        .map(crate::reproduce::events::FoldPair::width)
        .fold(0.0, f64::max);
    let step = a.resonance_jump() / a.peak_f();
    let jumps = !a.resonance().is_empty() && widest >= NARROW && step >= CLEAR;
    let (single, double) = (a.count(Impact::Single, 0.0), a.count(Impact::Double, 0.0));
    let impacts = single + double > 0;
    claim(
        "Fig. 7(a) (k1a = k2a = 0.05) shows the jumps and the tooth impacts clearly.",
        format!(
            "{}: the widest fold pair {} apart, the biggest jump {:.0} % of the peak F RMS {} (\"clear\" is read as fold pairs at least {NARROW} apart and a jump of at least {:.0} % of the peak); {single} single-sided and {double} double-sided points (both sweeps).",
            describe_resonance(a),
            text::w4(widest),
            100.0 * step,
            text::f(a.peak_f()),
            100.0 * CLEAR
        ),
        Verdict::of(jumps && impacts, jumps || impacts),
        a.commands(),
    )
}

/// The peak's change from raising k1a ((a) → (c)) and k2a ((a) → (e)),
/// 0.05 to 0.2 each.
fn effects(l: &[Look]) -> (f64, f64) {
    let base = l[0].peak_f();
    (l[2].peak_f() / base, l[4].peak_f() / base)
}

/// Fig. 8 against Fig. 7: k1a moves the response more than k2a, and more
/// so at heavy load than at light.
pub fn especially_heavy(light: &[Look], heavy: &[Look]) -> Claim {
    let ((l1, l2), (h1, h2)) = (effects(light), effects(heavy));
    let more = |r1: f64, r2: f64| (r1 - 1.0).abs() > (r2 - 1.0).abs();
    let dominant = more(l1, l2) && more(h1, h2);
    let heavier = (h1 - 1.0).abs() > (l1 - 1.0).abs();
    claim(
        "k1a affects the response more than k2a, especially for the heavily loaded case.",
        format!(
            "raising k1a from 0.05 to 0.2 moves the peak {} at heavy load, {} at light load (Fig. 7); raising k2a the same {} and {}.",
            pct(h1),
            pct(l1),
            pct(h2),
            pct(l2)
        ),
        Verdict::of(dominant && heavier, dominant),
        sweeps_of(&[
            &light[0], &light[2], &light[4], &heavy[0], &heavy[2], &heavy[4],
        ]),
    )
}
