//! `hypoid figure`: paper-style figures as SVG or PNG. The frequency
//! response of a case, or of every panel of a paper figure in one grid,
//! optionally with its continued branches; a steady state's time history
//! and phase portrait (`--trace`); a map's heat map (`--map`).

mod canvas;
mod heat;
mod history;
mod orbits;
pub mod response;

pub use canvas::{Kind, Painter, render};
pub use heat::Heat;
pub use history::History;
pub use orbits::Orbits;
pub use response::{Panel, Response};

use crate::cli::{CaseArgs, CliError, GridArgs, SolveArgs, load_case, settings};
use clap::Args;
use hypoid_core::map::{Axis, Map};
use hypoid_core::names::Named;
use hypoid_core::{
    ContParam, ContinuationSettings, Metric, Preset, SweepSettings, branches, collect_both, export,
    preset, short,
};
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct FigureCmd {
    /// A figure of the paper, drawn with all its panels in one grid
    /// (`fig05`: fig05a–fig05d); without it, the one case of --preset.
    pub figure: Option<String>,
    #[command(flatten)]
    pub case: CaseArgs,
    #[command(flatten)]
    pub grid: GridArgs,
    #[command(flatten)]
    pub solve: SolveArgs,
    /// The file to write: `.svg` or `.png`.
    #[arg(long, short = 'o')]
    pub output: PathBuf,
    /// Draw the continued branches too: stable solid, unstable dotted,
    /// events lettered (F fold, D period doubling, G grazing).
    #[arg(long)]
    pub branches: bool,
    /// Draw the time history and phase portrait at this ω instead.
    #[arg(long, value_name = "OMEGA", allow_hyphen_values = true)]
    pub trace: Option<f64>,
    /// Draw the orbit diagram instead: the stroboscopic points p(kT) of
    /// every steady state of both sweeps (at most 64 each).
    #[arg(long)]
    pub orbits: bool,
    /// Draw the map over ω and this parameter instead (NAME=FROM:TO:STEP).
    #[arg(long, value_name = "NAME=FROM:TO:STEP", value_parser = Axis::parse, allow_hyphen_values = true)]
    pub map: Option<Axis>,
    /// Size of one panel in pixels, WIDTHxHEIGHT.
    #[arg(long, default_value = "800x560", value_parser = size)]
    pub size: (u32, u32),
}

fn size(s: &str) -> Result<(u32, u32), String> {
    let bad = || format!("`{s}`: expected WIDTHxHEIGHT, each 200 to 4000 pixels");
    let (w, h) = s.split_once('x').ok_or_else(bad)?;
    let n = |t: &str| t.parse::<u32>().ok().filter(|v| (200..=4000).contains(v));
    Ok((n(w).ok_or_else(bad)?, n(h).ok_or_else(bad)?))
}

/// The panels of a paper figure: the embedded presets `<figure><letter>`.
pub fn panels_of(figure: &str) -> Vec<&'static str> {
    preset::embedded()
        .iter()
        .map(|(n, _)| *n)
        .filter(|n| {
            n.strip_prefix(figure)
                .is_some_and(|rest| rest.len() == 1 && rest.chars().all(|c| c.is_ascii_lowercase()))
        })
        .collect()
}

/// A case's panel: both sweeps and, if asked, every branch over its grid.
pub fn panel(title: &str, preset: &Preset, s: &SweepSettings, with_branches: bool) -> Panel {
    let (up, down) = collect_both(&preset.params, s);
    let found = if with_branches {
        let cs = ContinuationSettings {
            from: s.grid.from,
            to: s.grid.to,
            tol: s.tol,
            ..ContinuationSettings::default()
        };
        branches(&preset.params, ContParam::Omega, 1.0, &cs, s, &[], &|| {
            false
        })
        .0
    } else {
        Vec::new()
    };
    // linear: one sweep is the whole response
    let ltv = if preset.compare_ltv {
        hypoid_core::collect(
            &preset.params.ltv_counterpart(),
            s,
            hypoid_core::Direction::Up,
        )
    } else {
        Vec::new()
    };
    Panel {
        title: title.into(),
        up,
        down,
        branches: found,
        metric: Metric::FRms,
        ltv,
        units: preset.gear.as_ref().map(|g| g.scales()),
    }
}

/// A preset's title up to its first `;` (the paper's panel captions run on).
pub fn short_title(title: &str) -> &str {
    title.split(';').next().unwrap_or(title).trim()
}

fn write(cmd: &FigureCmd, bytes: Vec<u8>) -> Result<(), CliError> {
    export::atomic_write(&cmd.output, &bytes)
        .map_err(|e| CliError::Other(format!("cannot write {}: {e}", cmd.output.display())))
}

pub fn run_figure(cmd: &FigureCmd) -> Result<(), CliError> {
    let kind = Kind::of(&cmd.output).map_err(CliError::Input)?;
    let (w, h) = cmd.size;
    if let Some(fig) = &cmd.figure {
        let names = panels_of(fig);
        if names.is_empty() {
            return Err(CliError::Input(format!(
                "`{fig}`: no figure of that name (the paper's are fig02 … fig12: see `hypoid presets`)"
            )));
        }
        let mut panels = Vec::new();
        for name in &names {
            crate::out::stderr(&format!("solving {name}"));
            let case = CaseArgs {
                preset: name.to_string(),
                set: cmd.case.set.clone(),
            };
            let (_, preset) = load_case(&case)?;
            let s = settings(&preset, &cmd.grid, &cmd.solve)?;
            panels.push(panel(&preset.title, &preset, &s, cmd.branches));
        }
        let cols = if panels.len() > 3 { 2 } else { panels.len() };
        let rows = panels.len().div_ceil(cols) as u32;
        let fig = Response { panels, cols };
        let bytes = render(kind, (w * cols as u32, h * rows), &fig).map_err(CliError::Other)?;
        return write(cmd, bytes);
    }
    let (_, preset) = load_case(&cmd.case)?;
    let s = settings(&preset, &cmd.grid, &cmd.solve)?;
    if let Some(omega) = cmd.trace {
        if !(omega.is_finite() && omega > 0.0) {
            return Err(CliError::Input(format!(
                "--trace {}: ω must be > 0",
                short(omega)
            )));
        }
        let (_, tr) = hypoid_core::trace(&preset.params, &s, omega, None, 4, 400, &|| false)
            .map_err(|st| {
                CliError::Other(format!(
                    "ω = {}: the solution failed ({})",
                    short(omega),
                    st.name()
                ))
            })?;
        let fig = history::History {
            title: format!("{}: steady state at ω = {omega}", preset.title),
            trace: tr,
        };
        let bytes = render(kind, (w * 3 / 2, h), &fig).map_err(CliError::Other)?;
        return write(cmd, bytes);
    }
    if cmd.orbits {
        let (up, down) = collect_both(&preset.params, &s);
        let dots = up
            .iter()
            .chain(&down)
            .filter_map(|p| {
                let xs = hypoid_core::strobe(&preset.params, &s, p, 64).ok()?;
                Some((p.direction, p.omega, xs.iter().map(|x| x[0]).collect()))
            })
            .collect();
        let fig = orbits::Orbits {
            title: format!("{}: orbit diagram", short_title(&preset.title)),
            dots,
        };
        let bytes = render(kind, (w, h), &fig).map_err(CliError::Other)?;
        return write(cmd, bytes);
    }
    if let Some(y) = cmd.map {
        let map = Map {
            title: preset.title.clone(),
            params: preset.params.clone(),
            settings: s,
            y,
            units: None,
        };
        map.y
            .validate(&map.params)
            .map_err(|e| CliError::Input(format!("--map {e}")))?;
        map.validate().map_err(CliError::Input)?;
        let rows: Vec<usize> = (0..map.y.len()).collect();
        let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
        let mut solved = Vec::with_capacity(rows.len());
        crate::map::pool::solve_rows(&map, &rows, threads, &|| false, &mut |_, row| {
            solved.push(row);
            std::ops::ControlFlow::Continue(())
        });
        let fig = heat::Heat { map, rows: solved };
        let bytes = render(kind, (w + 190, h), &fig).map_err(CliError::Other)?;
        return write(cmd, bytes);
    }
    let fig = Response {
        panels: vec![panel(&preset.title, &preset, &s, cmd.branches)],
        cols: 1,
    };
    let bytes = render(kind, (w, h), &fig).map_err(CliError::Other)?;
    write(cmd, bytes)
}
