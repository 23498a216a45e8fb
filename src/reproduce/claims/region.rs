//! The "jump region" of a resonance, read two ways. Its fold pairs (each
//! the exact ends of a multi-valued band) may overlap, a softening S and a
//! hardening one sharing some ω, so their summed widths count that ω twice.
//! The region is read as the span from the first fold to the last (the
//! stretch of ω where the sweeps jump) and as the union of the pairs (the ω
//! where the response is multi-valued); a claim that the region widens or
//! narrows gets a verdict under each.

use super::{Claim, Look, Verdict, all_of, claim, describe_resonance, increasing};
use crate::reproduce::events::FoldPair;
use crate::reproduce::text;

/// A resonance's jump region, by its fold pairs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Region {
    /// From the lowest fold to the highest (0 without a fold pair).
    pub span: f64,
    /// The length of the union of the pairs' intervals.
    pub union: f64,
    /// The pairs' widths summed: overlaps counted twice.
    pub sum: f64,
}

impl Region {
    pub fn of(pairs: &[FoldPair]) -> Region {
        let mut iv: Vec<(f64, f64)> = pairs.iter().map(|p| (p.lo, p.hi)).collect();
        iv.sort_by(|a, b| a.0.total_cmp(&b.0));
        let span = match (iv.first(), iv.iter().map(|x| x.1).reduce(f64::max)) {
            (Some(first), Some(hi)) => hi - first.0,
            _ => 0.0,
        };
        // merge the sorted intervals, adding each merged run once
        let mut union = 0.0;
        let mut run: Option<(f64, f64)> = None;
        for (lo, hi) in iv {
            run = match run {
                Some((a, b)) if lo <= b => Some((a, b.max(hi))),
                Some((a, b)) => {
                    union += b - a;
                    Some((lo, hi))
                }
                None => Some((lo, hi)),
            };
        }
        if let Some((a, b)) = run {
            union += b - a;
        }
        Region {
            span,
            union,
            sum: pairs.iter().map(FoldPair::width).sum(),
        }
    }

    /// Of the period-1 fold pairs of a panel's primary resonance.
    pub fn resonance(l: &Look) -> Region {
        Region::of(&l.resonance_pairs())
    }
}

/// Which way the region should go across the panels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Trend {
    Wider,
    Narrower,
}

impl Trend {
    fn word(self) -> &'static str {
        match self {
            Trend::Wider => "wider",
            Trend::Narrower => "narrower",
        }
    }

    /// Whether `xs` go this way from each panel to the next.
    fn follows(self, xs: &[f64]) -> bool {
        match self {
            Trend::Wider => increasing(xs),
            Trend::Narrower => xs.windows(2).all(|w| w[1] < w[0]),
        }
    }
}

/// The verdict on the trend under both readings: holds under both, in part
/// under one, and the words of each.
pub fn trend(ls: &[&Look], want: Trend) -> (Verdict, String) {
    let regions: Vec<Region> = ls.iter().map(|l| Region::resonance(l)).collect();
    let reading = |name: &str, pick: fn(&Region) -> f64| {
        let xs: Vec<f64> = regions.iter().map(pick).collect();
        let holds = want.follows(&xs);
        let values: Vec<String> = ls
            .iter()
            .zip(&xs)
            .map(|(l, x)| format!("{} {}", l.letter(), text::w4(*x)))
            .collect();
        let words = format!(
            "{name} {} ({}: {})",
            values.join(", "),
            want.word(),
            if holds { "holds" } else { "does not hold" }
        );
        (holds, words)
    };
    let (by_span, span) = reading("from the first fold to the last", |r| r.span);
    let (by_union, union) = reading("the union of the fold pairs", |r| r.union);
    let sums: Vec<String> = ls
        .iter()
        .zip(&regions)
        .map(|(l, r)| format!("{} {}", l.letter(), text::w4(r.sum)))
        .collect();
    let words = format!(
        "jump region of the resonance {span}; {union}; the fold pairs' widths summed, which counts overlapping pairs twice, {}",
        sums.join(", ")
    );
    (Verdict::of(by_span && by_union, by_span || by_union), words)
}

/// The claim that the resonance's jump region goes `want` across `ls`, in
/// their order: the bands and folds of the first and the last panel, then
/// the region read both ways.
pub fn region_claim(paper: &str, ls: &[&Look], want: Trend) -> Claim {
    let (verdict, words) = trend(ls, want);
    let (first, last) = (ls[0], ls[ls.len() - 1]);
    claim(
        paper,
        format!(
            "{}; {}. So the {words}.",
            describe_resonance(first),
            describe_resonance(last)
        ),
        verdict,
        all_of(ls),
    )
}
