//! `hypoid figure`: paper-style figures as SVG, PNG or PDF. The frequency
//! response of a case, or of every panel of a paper figure in one grid,
//! optionally with its continued branches; a steady state's time history
//! and phase portrait (`--trace`); the orbit diagram (`--orbits`); a map's
//! heat map (`--map`). This module holds the command's arguments; `run`
//! checks them and draws.

mod axes;
mod canvas;
pub mod data;
mod glyphs;
mod heat;
mod history;
pub mod legend;
pub mod letters;
mod orbits;
mod pdf;
mod pdf_font;
pub mod response;
mod response_data;
mod run;
pub mod style;

pub use canvas::{FONT, Kind, Painter, render, render_with};
pub use heat::Heat;
pub use history::History;
pub use orbits::Orbits;
pub use response::{Panel, Response};
pub use run::run_figure;
pub use style::{Place, Style};

use crate::cli::{CaseArgs, GridArgs, SolveArgs, Units};
use clap::Args;
use hypoid_core::map::Axis;
use hypoid_core::{
    ContinuationSettings, Family, Metric, Preset, SweepSettings, branches, collect_both, preset,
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
    /// The file to write: `.svg`, `.png` or `.pdf` (or as --format says).
    #[arg(long, short = 'o')]
    pub output: PathBuf,
    /// The file's format, where its extension does not say it: svg, png, pdf.
    #[arg(long, value_parser = Kind::parse)]
    pub format: Option<Kind>,
    /// Draw the continued branches too: stable solid, unstable dotted,
    /// events lettered (F fold, D period doubling, N Neimark–Sacker,
    /// G grazing, B branch point); the legend names those drawn.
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
    /// Size of one panel in pixels, WIDTHxHEIGHT (at 100 dpi: 8 × 5.6 in).
    #[arg(long, default_value = "800x560", value_parser = size)]
    pub size: (u32, u32),
    /// The response's metric (default f_rms): any metric column of `sweep`
    /// (f_rms, f_mean, f_max, f_min, p_rms, p_mean, p_max, p_min).
    #[arg(long, value_parser = metric)]
    pub metric: Option<Metric>,
    /// `si`: the response in pinion rpm and N (or µm), for a preset with a
    /// gear section, as `sweep --units si`.
    #[arg(long, value_enum)]
    pub units: Option<Units>,
    /// A PNG's resolution: the figure drawn DPI/100 times finer (default 100).
    #[arg(long, allow_hyphen_values = true, value_parser = clap::value_parser!(u32).range(50..=1200))]
    pub dpi: Option<u32>,
    /// The tick labels' size in pixels at 100 dpi (default 13); titles,
    /// axis names and the legend are set relative to it.
    #[arg(long, value_name = "PX", allow_hyphen_values = true, value_parser = font_size)]
    pub font_size: Option<f64>,
    /// Where the legend goes: auto (a corner where it covers nothing, else
    /// outside), top-right, top-left, bottom-right, bottom-left, outside, none.
    #[arg(long, value_name = "PLACE", value_parser = Place::parse)]
    pub legend: Option<Place>,
    /// Also write the plotted series as CSV files into DIR, beside
    /// `figure.py`, a matplotlib script that draws the figure from them.
    #[arg(long, value_name = "DIR")]
    pub data: Option<PathBuf>,
}

fn metric(s: &str) -> Result<Metric, String> {
    Metric::parse(s).ok_or_else(|| format!("`{s}`: expected {}", Metric::names()))
}

fn font_size(s: &str) -> Result<f64, String> {
    s.parse::<f64>()
        .ok()
        .filter(|v| (6.0..=40.0).contains(v))
        .ok_or_else(|| format!("`{s}`: expected a size from 6 to 40 pixels"))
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
        branches(&Family::in_omega(&preset.params, cs), s, &[], &|| false).0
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
