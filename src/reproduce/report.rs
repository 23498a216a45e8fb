//! The report's Markdown: for each figure its images, a table of what was
//! measured of every panel, and the paper's claims beside the measurements.

use super::claims::{Claim, Verdict};
use super::events::{self, fold_pairs};
use super::measure::{self, bands, class_runs, peak, total_width};
use super::solve::{Case, Solved};
use super::text::{self, continue_cmd, f, span, sweep_cmd, w};
use hypoid_core::{Event, Impact};

/// The paper whose figures these are (docs/MODEL.md §1).
pub const PAPER: &str = "Effect of tooth mesh stiffness asymmetric nonlinearity for drive and coast sides on hypoid gear dynamics";

const TITLE: &str = "# What the paper's figures show, reproduced\n";

const HEAD: &str = "\
Every figure of the paper this program reproduces (a hypoid gear pair
with asymmetric drive/coast mesh stiffness and backlash; docs/MODEL.md)
solved again with its presets, and each of the paper's statements about
it beside what was measured here. Written by `hypoid reproduce`; the numbers are
measurements, not a pass mark: where a statement holds only in part, the
measurement says how far.

How to read the tables:
- **F RMS** is the RMS of the dynamic mesh force about its mean (the
  paper's ordinate), ↑ the increasing-frequency sweep, ↓ the decreasing one.
- **up ≠ down** are the bands of ω where the two sweeps end on different
  steady states (another F RMS by more than 0.1 %, another impact class or
  period): the multi-valued regions between the jumps. A point whose
  steady state is unsettled (the `kind` column: over its budget before it
  settled, a transient) is no branch: it is left out of the bands and the
  jumps and counted as unknown. A band is
  *softening* where the increasing sweep is on the lower branch (it jumps
  up at the band's top), *hardening* where it is on the upper one. Its
  width counts one grid step (0.01) per point.
- **fold pairs** are the two folds of a continued branch joined by its
  unstable middle (`hypoid continue`): the exact ends of a multi-valued
  band. No fold pair where the sweeps differ means the difference is
  something else (another period, a chaotic band).
- **the jump region** of a resonance is read two ways, and a claim that
  it widens or narrows gets a verdict under each (holds under both, in
  part under one): the span from its first fold to its last, and the
  union of its fold pairs. Their widths summed would count twice the ω
  where a softening and a hardening pair overlap.
- **little change** is read point by point: the share of the grid points
  (both sweeps) whose F RMS lies within 10 % of the baseline's, and the
  median difference, not the ratio of two peaks (a peak at the tip of a
  hardening branch moves a lot with a small shift of its fold).
- **biggest jump** is the largest change of F RMS between neighbouring
  settled points of a sweep, and the ω it lands on.
- **double-sided** lists where a sweep hits the coast flank too (in the
  models without backlash, where the flanks never separate: where the
  coast flank carries the load for part of the period, p < 0).

Each claim names the commands that recompute its numbers; `hypoid
reproduce -o DIR` writes this folder again (`--only fig12,fig05` for some
figures). Every panel is solved on its preset's grid.
";

/// How many of a figure's claims hold, hold in part and do not.
pub struct Score {
    pub title: String,
    pub holds: usize,
    pub partly: usize,
    pub no: usize,
}

impl Score {
    pub fn of(title: &str, claims: &[Claim]) -> Score {
        let n = |v| claims.iter().filter(|c| c.verdict == v).count();
        Score {
            title: title.to_string(),
            holds: n(Verdict::Holds),
            partly: n(Verdict::Partly),
            no: n(Verdict::No),
        }
    }
}

/// The scorecard: each figure's verdicts, and the total.
fn scorecard(scores: &[Score]) -> String {
    let mut s =
        String::from("| figure | holds | holds in part | does not hold |\n|---|---|---|---|\n");
    for c in scores {
        s += &format!("| {} | {} | {} | {} |\n", c.title, c.holds, c.partly, c.no);
    }
    let sum = |f: fn(&Score) -> usize| scores.iter().map(f).sum::<usize>();
    s += &format!(
        "| **all** | **{}** | **{}** | **{}** |\n",
        sum(|c| c.holds),
        sum(|c| c.partly),
        sum(|c| c.no)
    );
    s
}

fn runs(points: &[hypoid_core::SweepPoint], class: Impact) -> String {
    let items = class_runs(points, class)
        .into_iter()
        .map(|(a, b)| span(a, b))
        .collect();
    text::list(items, 3, "none")
}

fn jump_cell(points: &[hypoid_core::SweepPoint]) -> String {
    measure::biggest_jump(points, f64::INFINITY)
        .map_or("—".into(), |(om, d)| format!("{d:+.2} at {}", w(om)))
}

fn peak_cell(points: &[hypoid_core::SweepPoint]) -> String {
    peak(points).map_or("—".into(), |(om, v)| format!("{} ({})", f(v), w(om)))
}

/// One row of a figure's table.
fn row(c: &Case) -> String {
    let p = &c.panel;
    let step = c.settings.grid.step;
    let b = bands(&p.up, &p.down);
    let band_cell = text::list(b.iter().map(text::band).collect(), 4, "none");
    let pairs = text::list(
        fold_pairs(&p.branches).iter().map(text::pair).collect(),
        4,
        "none",
    );
    let count = |e| events::located(&p.branches, e).len();
    let unknown = measure::unknown(&p.up, &p.down).len();
    let unknown = if unknown > 0 {
        format!(" ({unknown} pts unknown)")
    } else {
        String::new()
    };
    format!(
        "| {} | {} | {} | {} | {} / {} | {band_cell}{unknown} | {:.2} | {pairs} | {} / {} | {} ↑ / {} ↓ |",
        text::letter(c.name),
        c.name,
        peak_cell(&p.up),
        peak_cell(&p.down),
        jump_cell(&p.up),
        jump_cell(&p.down),
        total_width(&b, step),
        count(Event::PeriodDoubling),
        count(Event::Grazing),
        runs(&p.up, Impact::Double),
        runs(&p.down, Impact::Double),
    )
}

fn table(fig: &Solved) -> String {
    let mut s = String::from(
        "| panel | preset | peak F RMS ↑ (ω) | peak F RMS ↓ (ω) | biggest jump ↑ / ↓ | up ≠ down | width | fold pairs (width) | period doublings / grazings | double-sided ω |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
    );
    for c in &fig.cases {
        s += &row(c);
        s.push('\n');
    }
    s
}

/// The LTV counterparts' resonances, where the paper draws them.
fn ltv(fig: &Solved) -> String {
    let items: Vec<String> = fig
        .cases
        .iter()
        .filter_map(|c| {
            let (om, v) = peak(c.ltv.as_deref()?)?;
            Some(format!(
                "{} {} at ω = {}",
                text::letter(c.name),
                f(v),
                w(om)
            ))
        })
        .collect();
    if items.is_empty() {
        return String::new();
    }
    format!(
        "\nThe LTV counterparts' peak F RMS (`hypoid sweep --preset NAME --set model=ltv`): {}.\n",
        items.join(", ")
    )
}

fn traces(fig: &Solved) -> String {
    if fig.traces.is_empty() {
        return String::new();
    }
    let mut s = String::from(
        "\n| ω | impact class | p min | p max | F RMS | image |\n|---|---|---|---|---|---|\n",
    );
    for t in &fig.traces {
        s += &format!(
            "| {} | {} | {:.3} | {:.3} | {} | [{}]({}) |\n",
            t.omega,
            text::class(t.point.impact),
            t.p_min,
            t.p_max,
            f(t.point.metrics.f_rms),
            t.image,
            t.image
        );
    }
    s
}

fn claim(i: usize, c: &Claim) -> String {
    let cmds: Vec<String> = c.commands.iter().map(|c| format!("`{c}`")).collect();
    format!(
        "{}. **Paper:** {}  \n   **Measured:** {}  \n   **So:** {}.  \n   Recompute: {}\n",
        i + 1,
        c.paper,
        c.measured,
        c.verdict.word(),
        cmds.join(", ")
    )
}

/// A figure's section.
pub fn section(fig: &Solved, title: &str, claims: &[Claim]) -> String {
    let mut s = format!("\n## {title}\n\n");
    s += &format!("![{}]({})\n\n", fig.id, fig.images[0]);
    let names: Vec<&str> = fig.cases.iter().map(|c| c.name).collect();
    let g = fig.cases[0].settings.grid;
    s += &format!(
        "Image: `hypoid figure {} --branches -o {}`{}. {}: `{}`, `{}`{}. Grid: ω {}–{} in steps of {}; {}.\n\n",
        if fig.cases.len() > 1 {
            fig.id.clone()
        } else {
            format!("--preset {}", fig.id)
        },
        fig.images[0],
        if fig.traces.is_empty() {
            String::new()
        } else {
            format!(
                "; the time histories `hypoid figure --preset {} --trace Ω -o …`",
                fig.id
            )
        },
        if names.len() > 1 {
            "Per panel"
        } else {
            "The numbers"
        },
        sweep_cmd(names[0]),
        continue_cmd(names[0]),
        if names.len() > 1 {
            format!(" (and so for {})", names[1..].join(", "))
        } else {
            String::new()
        },
        g.from,
        g.to,
        g.step,
        text::down_start(&fig.cases)
    );
    s += &table(fig);
    s += &ltv(fig);
    s += &traces(fig);
    s += &super::basins::section(fig);
    if !claims.is_empty() {
        s += "\n### The paper's claims and what was measured\n\n";
        for (i, c) in claims.iter().enumerate() {
            s += &claim(i, c);
            s.push('\n');
        }
    }
    s
}

/// The whole README: the title, the paper, the scorecard, the head, then
/// the figures' sections.
pub fn document(scores: &[Score], sections: &[String]) -> String {
    let mut s = format!("{TITLE}\nThe paper: *\"{PAPER}\"*.\n\n");
    s += "How far each figure's claims hold, as measured below:\n\n";
    s += &scorecard(scores);
    s.push('\n');
    s += HEAD;
    for sec in sections {
        s += sec;
    }
    s
}
