//! The paper's claims about each figure, in short, each with what was
//! measured for it and how far it holds. The per-figure modules state the
//! claims; this one holds what they measure with.

mod little;
mod look;
mod models;
mod phase;
pub mod region;
mod rk;
mod small;
mod unequal;
mod variation;

pub use look::{
    Look, RESONANCE_END, SUPER, all_of, describe_resonance, increasing, looks, peaks, sweeps_of,
};

use super::measure::{self, Compare, compare, no_double};
use super::solve::{Case, Solved};
use super::text::{self, sweep_cmd};

/// How far a claim holds, as the measurement shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    Holds,
    Partly,
    No,
}

impl Verdict {
    pub fn word(self) -> &'static str {
        match self {
            Verdict::Holds => "holds",
            Verdict::Partly => "holds in part",
            Verdict::No => "does not hold",
        }
    }

    /// Holds if both hold, fails if neither does, else in part.
    pub fn and(self, other: Verdict) -> Verdict {
        match (self, other) {
            (Verdict::Holds, Verdict::Holds) => Verdict::Holds,
            (Verdict::No, Verdict::No) => Verdict::No,
            _ => Verdict::Partly,
        }
    }

    fn of(all: bool, some: bool) -> Verdict {
        match (all, some) {
            (true, _) => Verdict::Holds,
            (false, true) => Verdict::Partly,
            _ => Verdict::No,
        }
    }
}

/// One claim: the paper's words in short, the measurement, its verdict, and
/// the commands that recompute it.
pub struct Claim {
    pub paper: String,
    pub measured: String,
    pub verdict: Verdict,
    pub commands: Vec<String>,
}

fn claim(paper: &str, measured: String, verdict: Verdict, commands: Vec<String>) -> Claim {
    Claim {
        paper: paper.into(),
        measured,
        verdict,
        commands,
    }
}

/// The figure's title and its claims; `done` are the figures solved before
/// it (a claim comparing two figures uses the other when it was run).
pub fn of(fig: &Solved, done: &[Solved]) -> (String, Vec<Claim>) {
    let number = fig.id.trim_start_matches("fig").trim_start_matches('0');
    // the claims name the paper's panels by position
    if PANELS
        .iter()
        .any(|(id, n)| *id == fig.id && *n != fig.cases.len())
    {
        return (
            format!("Fig. {number}: its presets are not the paper's panels; no claim checked"),
            Vec::new(),
        );
    }
    let other = |id: &str| {
        let panels = PANELS.iter().find(|p| p.0 == id).map(|p| p.1);
        done.iter()
            .find(|f| f.id == id && Some(f.cases.len()) == panels)
    };
    let (title, claims) = match fig.id.as_str() {
        "fig02" => ("rk, light load", rk::fig02(fig)),
        "fig03" => (
            "rk = 1, light load: the impact classes in time",
            rk::fig03(fig),
        ),
        "fig04" => ("rk, heavy load", rk::fig04(fig, other("fig02"))),
        "fig05" => ("k1a = k2a, light load", variation::fig05(fig)),
        "fig06" => (
            "k1a = k2a, heavy load",
            variation::fig06(fig, other("fig05")),
        ),
        "fig07" => ("k1a ≠ k2a, light load", variation::fig07(fig)),
        "fig08" => (
            "k1a ≠ k2a, heavy load",
            variation::fig08(fig, other("fig07")),
        ),
        "fig09" => ("phase angles φk1, φk2, light load", phase::fig09(fig)),
        "fig10" => (
            "phase angles φk1, φk2, heavy load",
            phase::fig10(fig, other("fig09")),
        ),
        "fig12" => ("model variants against the LTV model", models::fig12(fig)),
        _ => ("", Vec::new()),
    };
    (format!("Fig. {number}: {title}"), claims)
}

/// The paper's panels per figure.
const PANELS: [(&str, usize); 10] = [
    ("fig02", 4),
    ("fig03", 1),
    ("fig04", 4),
    ("fig05", 4),
    ("fig06", 4),
    ("fig07", 5),
    ("fig08", 5),
    ("fig09", 7),
    ("fig10", 7),
    ("fig12", 6),
];

/// Claims read "little change" as F RMS within this relative difference
/// (`little.rs` says over how many points).
pub const LITTLE: f64 = 0.10;

/// A hardening jump whose folds lie closer than this is a sliver: one grid
/// point of the sweeps, invisible in a figure at the paper's resolution.
pub const NARROW: f64 = 0.02;

/// The claim that the resonance has a softening and a hardening jump: the
/// bands of each lean, and how wide the hardening one's folds are apart
/// (a fold pair no grid point falls in counts as a sliver of one).
pub fn jump_pair(paper: &str, l: &Look) -> Claim {
    let soft = !l.leaning(measure::Lean::Softening).is_empty();
    let hard = !l.leaning(measure::Lean::Hardening).is_empty();
    let hidden = l.owners().iter().any(Option::is_none);
    let widest = l
        .pairs_leaning(measure::Lean::Hardening)
        .iter()
        .map(super::events::FoldPair::width)
        .fold(0.0, f64::max);
    let note = match (hard, widest) {
        (true, w) if w > 0.0 && w < NARROW => format!(
            " The hardening jump's folds are only {} apart: a sliver one grid point of the sweeps wide.",
            text::w4(w)
        ),
        (true, 0.0) => {
            " The hardening band has no fold pair: the sweeps differ there in period, not across an S.".into()
        }
        (false, _) if hidden => {
            " No hardening band on the grid; the fold pair between grid points is all there is of one.".into()
        }
        _ => String::new(),
    };
    claim(
        paper,
        format!("{}.{note}", describe_resonance(l)),
        Verdict::of(soft && hard && widest >= NARROW, soft && (hard || hidden)),
        l.commands(),
    )
}

/// How `other` differs from `base` where neither hits the coast flank, and
/// where one does: both sweeps together.
pub fn off_coast(base: &Case, other: &Case) -> (Compare, Compare) {
    let (b, o) = (&base.panel, &other.panel);
    let add = |x: Compare, y: Compare| Compare {
        points: x.points + y.points,
        same: x.same + y.same,
        max_rel: x.max_rel.max(y.max_rel),
        at: if x.max_rel >= y.max_rel { x.at } else { y.at },
    };
    let clear = add(
        compare(&b.up, &o.up, no_double),
        compare(&b.down, &o.down, no_double),
    );
    let hit = |x: &hypoid_core::SweepPoint, y: &hypoid_core::SweepPoint| !no_double(x, y);
    let coast = add(compare(&b.up, &o.up, hit), compare(&b.down, &o.down, hit));
    (clear, coast)
}

/// Whether ω lies in a band of either panel or where one finds no period.
fn multi_valued(a: &Look, b: &Look, omega: f64) -> bool {
    [a, b].iter().any(|l| {
        l.bands.iter().any(|x| (x.from..=x.to).contains(&omega))
            || measure::unknown(&l.case.panel.up, &l.case.panel.down).contains(&omega)
    })
}

/// The claim that a parameter of the coast flank changes only the
/// double-sided response: `base` against each of `others`.
pub fn only_double_sided(paper: &str, base: &Look, others: &[&Look]) -> Claim {
    let mut parts = Vec::new();
    let mut all = true;
    let mut some = false;
    for o in others {
        let (clear, coast) = off_coast(base.case, o.case);
        let share = clear.same as f64 / clear.points.max(1) as f64;
        all &= share >= 0.95;
        some |= share >= 0.8;
        parts.push(format!(
            "{} against {}: of the {} points (both sweeps) where neither hits the coast flank, {} have the same F RMS (within 0.1 %){}; where one does ({} points) F RMS differs by up to {}",
            o.letter(),
            base.letter(),
            clear.points,
            clear.same,
            if clear.same < clear.points {
                format!(
                    ", the rest by up to {} at ω = {}{}",
                    text::rel(clear.max_rel),
                    text::w(clear.at),
                    if multi_valued(base, o, clear.at) {
                        " (where the sweeps of a panel differ or find no period: the sweep arrives there on another branch)"
                    } else {
                        ""
                    }
                )
            } else {
                String::new()
            },
            coast.points,
            text::rel(coast.max_rel)
        ));
    }
    let mut cmds = vec![sweep_cmd(base.name())];
    cmds.extend(others.iter().map(|o| sweep_cmd(o.name())));
    claim(paper, parts.join("; ") + ".", Verdict::of(all, some), cmds)
}
