//! Solving a paper figure: every panel's two sweeps and continued branches
//! (what `hypoid figure FIG --branches` draws), the LTV counterpart where
//! the paper draws it, and the time histories of Fig. 3; the images written
//! into the report folder.

use super::basins;
use crate::error::CliError;
use crate::figure::{self, Kind, Panel, Response, render};
use hypoid_core::{Preset, SweepPoint, SweepSettings, preset};
use std::path::Path;
use std::time::Instant;

/// One panel of a figure, solved.
pub struct Case {
    /// The preset, e.g. `fig05a`.
    pub name: &'static str,
    pub preset: Preset,
    pub settings: SweepSettings,
    /// Both sweeps and the branches over the preset's grid.
    pub panel: Panel,
    /// The increasing sweep of the linear time-varying counterpart, where
    /// the paper draws it beside the case (Fig. 12; linear: one sweep is all).
    pub ltv: Option<Vec<SweepPoint>>,
    /// The decreasing sweep again, chained to the increasing one's end
    /// (`--down-start up-end`): the paper does not say which it drew.
    pub chained_down: Vec<SweepPoint>,
}

/// A steady state whose time history the paper shows (Fig. 3 b–d).
pub struct Traced {
    pub omega: f64,
    pub point: SweepPoint,
    pub p_min: f64,
    pub p_max: f64,
    /// Its image, in the report folder.
    pub image: String,
}

/// A figure, solved: its panels, traces and images.
pub struct Solved {
    /// `fig05`.
    pub id: String,
    pub cases: Vec<Case>,
    pub traces: Vec<Traced>,
    pub images: Vec<String>,
    /// The panels again at small and zero variation, where the figure is
    /// about the phase angles (`variants.rs`); empty otherwise.
    pub at_k: Vec<super::variants::AtK>,
    /// Each panel's coexistence readings, in the panels' order (empty but
    /// for the figures of [`super::basins::FIGURES`]).
    pub coexistence: Vec<Vec<super::basins::Reading>>,
    /// The basin map's image, for Fig. 3.
    pub basin_map: Option<String>,
    pub seconds: f64,
}

impl Solved {
    /// The panel of preset `name`.
    pub fn case(&self, name: &str) -> Option<&Case> {
        self.cases.iter().find(|c| c.name == name)
    }
}

/// The paper's figures: `figNN` of every embedded preset `figNN…`.
pub fn figures() -> Vec<String> {
    let mut ids: Vec<String> = preset::embedded()
        .iter()
        .filter_map(|(n, _)| n.get(..5).filter(|id| id.starts_with("fig")))
        .map(str::to_string)
        .collect();
    ids.sort();
    ids.dedup();
    ids
}

/// The presets of a figure: its lettered panels, or the one preset of that
/// name (Fig. 3 is one case).
pub fn panels(id: &str) -> Vec<&'static str> {
    let lettered = figure::panels_of(id);
    if !lettered.is_empty() {
        return lettered;
    }
    preset::embedded()
        .iter()
        .map(|(n, _)| *n)
        .filter(|n| *n == id)
        .collect()
}

/// Size of one panel in the images, as `hypoid figure`'s default.
const PANEL: (u32, u32) = (800, 560);

fn write(dir: &Path, file: &str, bytes: &[u8]) -> Result<(), CliError> {
    let path = dir.join(file);
    Ok(crate::files::atomic_write(&path, bytes)?)
}

fn solve_case(name: &'static str) -> Result<Case, CliError> {
    let (_, preset) = Preset::load(name).map_err(|e| CliError::Other(e.to_string()))?;
    let settings = SweepSettings {
        grid: preset.grid,
        ..SweepSettings::default()
    };
    let panel = figure::panel(figure::short_title(&preset.title), &preset, &settings, true);
    let ltv = preset.compare_ltv.then(|| panel.ltv.clone());
    let chained_down = hypoid_core::collect_from(
        &preset.params,
        &settings,
        hypoid_core::Direction::Down,
        hypoid_core::end_start(&panel.up),
    );
    Ok(Case {
        name,
        preset,
        settings,
        panel,
        ltv,
        chained_down,
    })
}

/// The time history at `omega`, drawn by `hypoid figure --trace` itself, so
/// that the image is the one its command makes.
fn trace(case: &Case, omega: f64, dir: &Path) -> Result<Traced, CliError> {
    let s = &case.settings;
    let (point, tr) = hypoid_core::trace(&case.preset.params, s, omega, None, 4, 400, &|| false)
        .map_err(|st| CliError::Other(format!("{} at ω = {omega}: {st:?}", case.name)))?;
    let image = format!("{}-trace-{omega}.svg", case.name);
    // as `hypoid figure --trace` draws it
    let fig = figure::History {
        title: format!("{}: steady state at ω = {omega}", case.preset.title),
        trace: tr.clone(),
    };
    let (w, h) = PANEL;
    let bytes = render(Kind::Svg, (w * 3 / 2, h), &fig)?;
    write(dir, &image, &bytes)?;
    let fold = |f: fn(f64, f64) -> f64, from| tr.p.iter().copied().fold(from, f);
    Ok(Traced {
        omega,
        point,
        p_min: fold(f64::min, f64::INFINITY),
        p_max: fold(f64::max, f64::NEG_INFINITY),
        image,
    })
}

/// The coexistence readings of a figure of [`basins::FIGURES`] and, for
/// Fig. 3, its basin map (written into `dir`).
fn coexist(
    id: &str,
    cases: &[Case],
    dir: &Path,
) -> Result<(Vec<Vec<basins::Reading>>, Option<String>), CliError> {
    if !basins::FIGURES.contains(&id) {
        return Ok((cases.iter().map(|_| Vec::new()).collect(), None));
    }
    let mut readings = Vec::new();
    let mut map = None;
    for c in cases {
        let k = basins::known_of(&c.preset.params, &c.panel, &c.settings);
        readings.push(basins::readings(&c.settings, &k));
        if c.name == "fig03" {
            let title = figure::short_title(&c.preset.title);
            map = Some(basins::map_image(c.name, title, (&c.settings, &k), dir)?);
        }
    }
    Ok((readings, map))
}

/// Solves figure `id` and writes its images into `dir`.
pub fn solve(id: &str, dir: &Path) -> Result<Solved, CliError> {
    let start = Instant::now();
    let cases = panels(id)
        .into_iter()
        .map(solve_case)
        .collect::<Result<Vec<_>, _>>()?;
    let mut traces = Vec::new();
    for case in &cases {
        for &omega in &case.preset.trace_omegas {
            traces.push(trace(case, omega, dir)?);
        }
    }
    let image = format!("{id}.svg");
    let cols = if cases.len() > 3 { 2 } else { cases.len() };
    let rows = cases.len().div_ceil(cols) as u32;
    let panels: Vec<Panel> = cases.iter().map(|c| c.panel.clone()).collect();
    let size = (PANEL.0 * cols as u32, PANEL.1 * rows);
    let svg = render(Kind::Svg, size, &Response { panels, cols })?;
    write(dir, &image, &svg)?;
    let mut images = vec![image];
    images.extend(traces.iter().map(|t| t.image.clone()));
    let at_k = super::variants::solve(id, &cases);
    let (coexistence, basin_map) = coexist(id, &cases, dir)?;
    images.extend(basin_map.clone());
    Ok(Solved {
        id: id.to_string(),
        cases,
        traces,
        images,
        at_k,
        coexistence,
        basin_map,
        seconds: start.elapsed().as_secs_f64(),
    })
}
