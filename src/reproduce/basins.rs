//! Which response the gear takes where two coexist: at the middle of every
//! band where the up and down sweeps differ, the share of random initial
//! states (a fixed seed) that settles on each attractor, and the
//! double-sided ones' share with its standard error; for Fig. 3 the basin
//! map at ω = 0.85 beside it.

use super::measure::{Band, bands};
use super::text::{self, w};
use crate::figure::basins::{BasinMap, describe, percent};
use crate::figure::{Kind, Panel, render};
use hypoid_core::ContinuationSettings;
use hypoid_core::basin::{Attractor, BasinSettings, Basins, Census, Progress};
use hypoid_core::{Grid, Impact, Params, SweepSettings};
use std::ops::ControlFlow;

/// Random initial states at each band's middle, and their seed.
pub const SAMPLES: usize = 300;
pub const SEED: u64 = 1;
/// The figures whose coexistence bands are read (the paper's Figs. 2 and 3).
pub const FIGURES: [&str; 2] = ["fig02", "fig03"];
/// The basin map the report draws: Fig. 3 at this ω.
pub const MAP_AT: f64 = 0.85;

/// One band's reading.
pub struct Reading {
    pub band: Band,
    /// The band's middle grid point.
    pub omega: f64,
    /// The attractors there, with their fractions of the samples.
    pub basins: Basins,
    /// The double-sided attractors' share and its SE (none there: 0).
    pub double: (f64, f64),
}

/// The grid point in the middle of a band (of the grid `g`).
pub fn middle(b: &Band, g: Grid) -> f64 {
    let first = ((b.from - g.from) / g.step).round() as usize;
    g.omega(first + b.points.saturating_sub(1) / 2)
}

/// The share of the attracting `attractors` that hit both flanks, out of
/// `n`, with its SE.
pub fn double_share(attractors: &[Attractor], n: usize) -> (f64, f64) {
    let f: f64 = attractors
        .iter()
        .filter(|a| a.kind.attracts() && a.impact == Impact::Double)
        .map(|a| a.fraction)
        .sum();
    (f, (f * (1.0 - f) / n.max(1) as f64).sqrt())
}

/// The case's sweeps and branches, as the panel holds them.
pub fn known_of(params: &Params, panel: &Panel, s: &SweepSettings) -> Census {
    Census {
        params: params.clone(),
        up: panel.up.clone(),
        down: panel.down.clone(),
        branches: panel.branches.clone(),
        cs: ContinuationSettings::over(s),
        step: s.grid.step,
    }
}

/// The samples at `omega` in the default box there (one thread: the
/// result does not depend on it).
pub fn sampled(s: &SweepSettings, k: &Census, omega: f64) -> Basins {
    let settings = BasinSettings {
        sweep: s.clone(),
        ..BasinSettings::default()
    };
    let mut unheard = |_: &Basins| ControlFlow::Continue(());
    let mut progress = Progress {
        cancel: &|| false,
        on_batch: &mut unheard,
    };
    k.basins_at(
        &settings,
        (omega, k.box_at(omega)),
        Some((SAMPLES, SEED)),
        &mut progress,
    )
}

/// Every coexistence band's reading.
pub fn readings(s: &SweepSettings, k: &Census) -> Vec<Reading> {
    bands(&k.up, &k.down)
        .into_iter()
        .map(|band| {
            let omega = middle(&band, s.grid);
            let basins = sampled(s, k, omega);
            let double = double_share(&basins.attractors, basins.cells.len());
            Reading {
                band,
                omega,
                basins,
                double,
            }
        })
        .collect()
}

/// The basin map of Fig. 3 at [`MAP_AT`] on its default grid, written
/// into the report folder as `hypoid figure --basins` draws it; its file.
pub fn map_image(
    name: &str,
    title: &str,
    (s, k): (&SweepSettings, &Census),
    dir: &std::path::Path,
) -> Result<String, crate::error::CliError> {
    let settings = BasinSettings {
        sweep: s.clone(),
        threads: std::thread::available_parallelism().map_or(1, std::num::NonZero::get),
        ..BasinSettings::default()
    };
    let boxes = k.box_at(MAP_AT);
    let mut unheard = |_: &Basins| ControlFlow::Continue(());
    let mut progress = Progress {
        cancel: &|| false,
        on_batch: &mut unheard,
    };
    let b = k.basins_at(&settings, (MAP_AT, boxes), None, &mut progress);
    let fig = BasinMap {
        title: format!("{title}: basins at ω = {MAP_AT}"),
        basins: &b,
    };
    let image = format!("{name}-basins-{MAP_AT}.svg");
    let bytes = render(Kind::Svg, (800 + crate::figure::basins::KEY, 560), &fig)?;
    crate::files::atomic_write(&dir.join(&image), &bytes)?;
    Ok(image)
}

/// The report's subsection on a figure's coexistence bands, if it has
/// readings: their table and the basin map.
pub fn section(fig: &super::solve::Solved) -> String {
    let rows: Vec<(&str, &[Reading])> = fig
        .cases
        .iter()
        .zip(&fig.coexistence)
        .filter(|(_, r)| !r.is_empty())
        .map(|(c, r)| (c.name, r.as_slice()))
        .collect();
    if rows.is_empty() && fig.basin_map.is_none() {
        return String::new();
    }
    let mut s = String::from("\n### Which response the gear takes where two coexist\n\n");
    s += &format!(
        "At the middle of each band where the sweeps differ, {SAMPLES} initial states (p0, p0′) drawn \
         at random (seed {SEED}) from a box around the motions known there, each followed to the \
         attractor it settles on (`hypoid attractors --preset NAME --omega Ω --samples {SAMPLES} --seed {SEED}`); \
         ± is the standard error √(f(1−f)/N).\n\n"
    );
    s += &table(&rows);
    if let Some(img) = &fig.basin_map {
        s += &format!(
            "\n![basins at ω = {MAP_AT}]({img})\n\nThe basins at ω = {MAP_AT} on the default grid: `hypoid figure --preset {} --basins {MAP_AT} -o {img}`.\n",
            fig.id
        );
    }
    s
}

/// The readings of a figure's panels as a table.
pub fn table(rows: &[(&str, &[Reading])]) -> String {
    let mut s = String::from(
        "| panel | up ≠ down | middle ω | double-sided share | attractors there (share of the initial states) |\n|---|---|---|---|---|\n",
    );
    for (name, readings) in rows {
        for r in *readings {
            let list: Vec<String> = r
                .basins
                .attractors
                .iter()
                .filter(|a| a.kind.attracts())
                .map(|a| format!("{} {}", describe(a), percent(a.fraction, a.fraction_se)))
                .collect();
            s += &format!(
                "| {} | {} | {} | {} | {} |\n",
                text::letter(name),
                text::band(&r.band),
                w(r.omega),
                percent(r.double.0, r.double.1),
                list.join("; ")
            );
        }
    }
    s
}
