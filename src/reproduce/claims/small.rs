//! Section 3.3's claims about the phase angles where the variation is small
//! or absent, measured on the panels solved again at k1a = k2a = k
//! (`variants.rs`): at k ≤ 0.05 the angles matter little; at k = 0 they
//! are gone from the equations, so every panel's sweeps are the same bit
//! for bit.

use super::little::{self, SHARE};
use super::{Claim, LITTLE, Verdict, claim, looks};
use crate::reproduce::measure::{Spread, spread};
use crate::reproduce::solve::Solved;
use crate::reproduce::text::{self, letter, sweep_at_cmd};
use crate::reproduce::variants::AtK;
use hypoid_core::SweepPoint;

/// The panels at one k, the baseline's angles first.
fn at(fig: &Solved, k: f64) -> Vec<&AtK> {
    fig.at_k.iter().filter(|v| v.k == k).collect()
}

/// The commands of the baseline and one other panel at k.
fn commands(fig: &Solved, k: f64) -> Vec<String> {
    fig.cases
        .iter()
        .map(|c| sweep_at_cmd(c.name, k))
        .take(2)
        .collect()
}

/// Points (both sweeps) whose F RMS differs in any bit, and the largest
/// relative difference.
fn bit_differences(a: &AtK, b: &AtK) -> (usize, usize, f64) {
    let pairs = |x: &[SweepPoint], y: &[SweepPoint]| -> Vec<(f64, f64)> {
        x.iter()
            .zip(y)
            .map(|(p, q)| (p.metrics.f_rms, q.metrics.f_rms))
            .collect()
    };
    let all: Vec<(f64, f64)> = [pairs(&a.up, &b.up), pairs(&a.down, &b.down)].concat();
    let differ = all.iter().filter(|(x, y)| x.to_bits() != y.to_bits());
    let worst = differ
        .clone()
        .map(|(x, y)| (x - y).abs() / x.abs().max(y.abs()).max(1e-12))
        .fold(0.0, f64::max);
    (all.len(), differ.count(), worst)
}

/// With no variation the phase angles do not enter the equations: every
/// panel's angles give the baseline's F RMS bit for bit.
pub fn zero(fig: &Solved, load: &str) -> Option<Claim> {
    let v = at(fig, 0.0);
    let (base, others) = v.split_first()?;
    let mut points = 0;
    let mut differ = 0;
    let mut worst = 0.0f64;
    for o in others {
        let (n, d, w) = bit_differences(base, o);
        (points, differ, worst) = (points + n, differ + d, worst.max(w));
    }
    let measured = if differ == 0 {
        format!(
            "at k1a = k2a = 0 the angles of (b)–{} give F RMS bit for bit the same as {}'s at every one of the {points} points compared (both sweeps, each panel against the baseline).",
            letter(v[v.len() - 1].name),
            letter(base.name)
        )
    } else {
        format!(
            "at k1a = k2a = 0, {differ} of {points} points differ from the baseline's F RMS, by up to {}.",
            text::rel(worst)
        )
    };
    Some(claim(
        &format!(
            "With no stiffness variation (k1a = k2a = 0) the phase angles have no effect at all ({load})."
        ),
        measured,
        Verdict::of(differ == 0, worst <= 1e-9),
        commands(fig, 0.0),
    ))
}

/// The worst of several spreads: the least share within, the largest
/// median.
fn worst(spreads: &[(String, Spread)]) -> String {
    let least = spreads
        .iter()
        .min_by(|a, b| a.1.share().total_cmp(&b.1.share()));
    let median = spreads.iter().map(|s| s.1.median).fold(0.0, f64::max);
    match least {
        Some((name, s)) => format!(
            "at worst {name} {:.0} % of the points within {:.0} %, median difference up to {}",
            100.0 * s.share(),
            100.0 * LITTLE,
            text::rel(median)
        ),
        None => "no panel".into(),
    }
}

/// With small variation (k ≤ 0.05) the angles matter little: each panel's
/// angles against the baseline's at each k, point by point, beside the
/// figure itself (k = 0.2) for contrast.
pub fn small(fig: &Solved, load: &str) -> Option<Claim> {
    let mut parts = Vec::new();
    let mut all = Vec::new();
    for k in crate::reproduce::variants::KS
        .into_iter()
        .filter(|k| *k > 0.0)
    {
        let v = at(fig, k);
        let (base, others) = v.split_first()?;
        let spreads: Vec<(String, Spread)> = others
            .iter()
            .map(|o| {
                let s = spread([&base.up, &base.down], [&o.up, &o.down], LITTLE);
                (letter(o.name), s)
            })
            .collect();
        parts.push(format!("k = {k}: {}", worst(&spreads)));
        all.extend(spreads.into_iter().map(|s| s.1));
    }
    let ls = looks(fig);
    let (base, others) = ls.split_first()?;
    let figure: Vec<(String, Spread)> = others
        .iter()
        .map(|l| (l.letter(), little::spread_of(base, l)))
        .collect();
    Some(claim(
        &format!(
            "With small stiffness variation (k1a = k2a ≤ 0.05) the phase angles matter little ({load})."
        ),
        format!(
            "every panel's angles against (a)'s at k1a = k2a = k, both sweeps: {}; at the figure's k = 0.2, for contrast: {} (\"little\": at least {:.0} % of the points within {:.0} %, in part where every median is).",
            parts.join("; "),
            worst(&figure),
            100.0 * SHARE,
            100.0 * LITTLE
        ),
        little::verdict(&all),
        commands(fig, 0.05),
    ))
}
