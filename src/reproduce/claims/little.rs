//! "Little change", point by point. A peak's ratio is fragile where the
//! peak is the tip of a hardening branch (a small shift of its fold moves
//! it a lot), so the claims read little change over the whole response:
//! the share of the grid points (both sweeps) whose F RMS lies within
//! [`LITTLE`] of the baseline's, and the median difference.

use super::{Claim, LITTLE, Look, Verdict, claim, peaks, sweeps_of};
use crate::reproduce::measure::{Spread, spread};
use crate::reproduce::text::{self, pct};

/// "Little" holds where at least this share of the points lies within
/// [`LITTLE`]; in part where the median difference does.
pub const SHARE: f64 = 0.9;

/// The spread of `l` about `base`, both sweeps.
pub fn spread_of(base: &Look, l: &Look) -> Spread {
    let (b, p) = (&base.case.panel, &l.case.panel);
    spread([&b.up, &b.down], [&p.up, &p.down], LITTLE)
}

/// The verdict on little change over several spreads: every one, or every
/// median.
pub fn verdict(spreads: &[Spread]) -> Verdict {
    Verdict::of(
        spreads.iter().all(|s| s.share() >= SHARE),
        spreads.iter().all(|s| s.median <= LITTLE),
    )
}

/// `(b) 97 % within 10 %, median 1.2 %`.
pub fn words(name: &str, s: &Spread) -> String {
    format!(
        "{name} {:.0} % of {} points within {:.0} %, median difference {}",
        100.0 * s.share(),
        s.points,
        100.0 * LITTLE,
        text::rel(s.median)
    )
}

/// How "little" is read, said once per claim.
pub fn reading() -> String {
    format!(
        "\"little\" is read point by point: at least {:.0} % of the points (both sweeps) within {:.0} % of the baseline's F RMS; in part where the median difference is within {:.0} %",
        100.0 * SHARE,
        100.0 * LITTLE,
        100.0 * LITTLE
    )
}

/// Point by point, how little each of `to` differs from `from`: the words
/// (with how "little" is read) and the verdict.
pub fn pointwise(from: &Look, to: &[&Look]) -> (String, Verdict) {
    let spreads: Vec<Spread> = to.iter().map(|l| spread_of(from, l)).collect();
    let each: Vec<String> = to
        .iter()
        .zip(&spreads)
        .map(|(l, s)| words(&format!("{} against {}:", l.letter(), from.letter()), s))
        .collect();
    (
        format!("{} ({})", each.join("; "), reading()),
        verdict(&spreads),
    )
}

/// The claim that going from `from` to each of `to` changes the response
/// little; the peaks are stated beside it.
pub fn little_change(paper: &str, from: &Look, to: &[&Look]) -> Claim {
    let (each, verdict) = pointwise(from, to);
    let worst = to
        .iter()
        .map(|l| l.peak_f() / from.peak_f())
        .max_by(|x, y| (x - 1.0).abs().total_cmp(&(y - 1.0).abs()))
        .unwrap_or(1.0);
    let mut all = vec![from];
    all.extend_from_slice(to);
    claim(
        paper,
        format!(
            "{each}. Peak F RMS {} (largest change {}).",
            peaks(&all),
            pct(worst)
        ),
        verdict,
        sweeps_of(&all),
    )
}
