//! What the claims read of a panel: its bands, fold pairs, peaks and
//! superharmonic, split into the primary resonance and the frequencies
//! above it, and the words and commands the claims share.

use crate::reproduce::events::{FoldPair, fold_pairs};
use crate::reproduce::measure::{self, Band, WindowPeak, bands, peak_both};
use crate::reproduce::solve::{Case, Solved};
use crate::reproduce::text::{self, continue_cmd, sweep_cmd};
use hypoid_core::Impact;

/// Bands below this ω are the primary resonance's, above it the
/// "higher frequencies" of the paper (its superharmonic and subharmonic
/// responses).
pub const RESONANCE_END: f64 = 1.2;

/// The window a superharmonic peak near ω = 0.5 is looked for in.
pub const SUPER: (f64, f64) = (0.4, 0.6);

/// What the claims read of one panel.
pub struct Look<'a> {
    pub case: &'a Case,
    pub bands: Vec<Band>,
    pub pairs: Vec<FoldPair>,
}

impl<'a> Look<'a> {
    pub fn new(case: &'a Case) -> Look<'a> {
        Look {
            case,
            bands: bands(&case.panel.up, &case.panel.down),
            pairs: fold_pairs(&case.panel.branches),
        }
    }

    pub fn name(&self) -> &'static str {
        self.case.name
    }

    /// `(b)`.
    pub fn letter(&self) -> String {
        text::letter(self.case.name)
    }

    /// The larger peak F RMS of the two sweeps, and its ω.
    pub fn peak(&self) -> (f64, f64) {
        peak_both(&self.case.panel.up, &self.case.panel.down).unwrap_or((f64::NAN, f64::NAN))
    }

    pub fn peak_f(&self) -> f64 {
        self.peak().1
    }

    pub fn step(&self) -> f64 {
        self.case.settings.grid.step
    }

    /// The bands of the primary resonance.
    pub fn resonance(&self) -> Vec<Band> {
        self.bands
            .iter()
            .filter(|b| b.from < RESONANCE_END)
            .copied()
            .collect()
    }

    /// The bands at higher frequencies.
    pub fn high(&self) -> Vec<Band> {
        self.bands
            .iter()
            .filter(|b| b.from >= RESONANCE_END)
            .copied()
            .collect()
    }

    /// Width of the resonance's bands, at grid resolution.
    pub fn resonance_width(&self) -> f64 {
        measure::total_width(&self.resonance(), self.step())
    }

    /// The period-1 fold pairs of the primary resonance.
    pub fn resonance_pairs(&self) -> Vec<FoldPair> {
        self.pairs
            .iter()
            .filter(|p| p.period == 1 && p.lo < RESONANCE_END)
            .copied()
            .collect()
    }

    /// Their total width: the multi-valued part of the resonance, exactly.
    pub fn resonance_fold_width(&self) -> f64 {
        self.resonance_pairs()
            .iter()
            .map(super::super::events::FoldPair::width)
            .sum()
    }

    /// The largest change of F RMS between neighbouring points of either
    /// sweep below the resonance's end.
    pub fn resonance_jump(&self) -> f64 {
        let p = &self.case.panel;
        [&p.up, &p.down]
            .into_iter()
            .filter_map(|s| measure::biggest_jump(s, RESONANCE_END))
            .map(|(_, d)| d.abs())
            .fold(0.0, f64::max)
    }

    /// For each fold pair of the resonance, the resonance band it bounds:
    /// the one it overlaps most (within a grid step), if any.
    pub fn owners(&self) -> Vec<Option<usize>> {
        let bands = self.resonance();
        self.resonance_pairs()
            .iter()
            .map(|p| {
                bands
                    .iter()
                    .enumerate()
                    .map(|(k, b)| (k, p.overlap(b.from, b.to, self.step())))
                    .filter(|(_, o)| *o >= 0.0)
                    .max_by(|x, y| x.1.total_cmp(&y.1))
                    .map(|(k, _)| k)
            })
            .collect()
    }

    /// The fold pairs of resonance bands of one lean.
    pub fn pairs_leaning(&self, lean: measure::Lean) -> Vec<FoldPair> {
        let bands = self.resonance();
        self.resonance_pairs()
            .into_iter()
            .zip(self.owners())
            .filter(|(_, o)| o.is_some_and(|k| bands[k].lean == lean))
            .map(|(p, _)| p)
            .collect()
    }

    /// Resonance bands of one lean.
    pub fn leaning(&self, lean: measure::Lean) -> Vec<Band> {
        self.resonance()
            .into_iter()
            .filter(|b| b.lean == lean)
            .collect()
    }

    /// Points of both sweeps of `class` above ω.
    pub fn count(&self, class: Impact, above: f64) -> usize {
        let p = &self.case.panel;
        measure::class_count(&p.up, class, above) + measure::class_count(&p.down, class, above)
    }

    /// The most prominent local maximum of F RMS near ω = 0.5, of either sweep.
    pub fn superharmonic(&self) -> Option<WindowPeak> {
        let p = &self.case.panel;
        [&p.up, &p.down]
            .into_iter()
            .filter_map(|s| measure::window_peak(s, SUPER.0, SUPER.1))
            .max_by(|a, b| a.prominence.total_cmp(&b.prominence))
    }

    /// The commands of this panel's numbers.
    pub fn commands(&self) -> Vec<String> {
        vec![sweep_cmd(self.name()), continue_cmd(self.name())]
    }
}

/// The looks of a figure's panels, in order.
pub fn looks(fig: &Solved) -> Vec<Look<'_>> {
    fig.cases.iter().map(Look::new).collect()
}

/// The sweeps' commands of several panels.
pub fn sweeps_of(looks: &[&Look]) -> Vec<String> {
    looks.iter().map(|l| sweep_cmd(l.name())).collect()
}

/// Both sweeps' commands and the continuations of several panels.
pub fn all_of(looks: &[&Look]) -> Vec<String> {
    looks.iter().flat_map(|l| l.commands()).collect()
}

/// `(a) 2.31, (b) 2.83`: a figure's peaks.
pub fn peaks(looks: &[&Look]) -> String {
    let items: Vec<String> = looks
        .iter()
        .map(|l| format!("{} {}", l.letter(), text::f(l.peak_f())))
        .collect();
    items.join(", ")
}

/// Strictly increasing.
pub fn increasing(xs: &[f64]) -> bool {
    xs.windows(2).all(|w| w[1] > w[0])
}

/// The resonance's bands in words, each with the fold pair at its ends or
/// "no fold" (then the sweeps differ in period or class, not by a jump
/// between the ends of an S), the fold pairs between grid points, and the
/// biggest jump.
pub fn describe_resonance(l: &Look) -> String {
    let pairs = l.resonance_pairs();
    let owner = l.owners();
    let mut items = Vec::new();
    for (k, b) in l.resonance().iter().enumerate() {
        let folds: Vec<String> = pairs
            .iter()
            .zip(&owner)
            .filter(|(_, o)| **o == Some(k))
            .map(|(p, _)| text::pair(p))
            .collect();
        let folds = if folds.is_empty() {
            "no fold".into()
        } else {
            format!("folds {}", folds.join(", "))
        };
        items.push(format!("{} [{folds}]", text::band(b)));
    }
    let hidden: Vec<String> = pairs
        .iter()
        .zip(&owner)
        .filter(|(_, o)| o.is_none())
        .map(|(p, _)| text::pair(p))
        .collect();
    let mut s = format!("{}: ", l.letter());
    s += &if items.is_empty() {
        "the sweeps agree at the resonance".to_string()
    } else {
        format!(
            "the sweeps differ at {} (width {:.2})",
            items.join(", "),
            l.resonance_width()
        )
    };
    if !hidden.is_empty() {
        s += &format!(
            "; fold pair(s) {} that no grid point falls in",
            hidden.join(", ")
        );
    }
    s + &format!("; biggest jump {}", text::f(l.resonance_jump()))
}
