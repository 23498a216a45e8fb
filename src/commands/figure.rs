//! `hypoid figure`: paper-style figures as SVG, PNG or PDF. The flags
//! become a [`FigureRequest`] for the figure crate, which checks it whole
//! before anything is solved, solves, draws and writes it; here are the
//! cases it asks for (`--preset`, `--set` and the solve flags) and the
//! flags its errors are worded by. The waterfall's flags are `waterfall`'s.

mod waterfall;

use super::{BoxArgs, CaseArgs, GridArgs, Run, SampleArgs, SolveArgs, Units, load_case, settings};
use crate::error::{BadValue, CliError};
use crate::figure::request::{
    DPI, FONT_SIZE, Field, FigureError, Given, Names, PANEL_PIXELS, Source,
};
use crate::figure::{FigureRequest, Kind, Place};
use clap::Args;
use hypoid_core::map::Axis;
use hypoid_core::names::Named;
use hypoid_core::{Metric, Preset, SweepSettings};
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
    /// Draw the basin map at this ω instead: every initial state (p0, p0′)
    /// of the --p × --v grid coloured by the attractor it settles on.
    #[arg(long, value_name = "OMEGA", allow_hyphen_values = true)]
    pub basins: Option<f64>,
    /// Draw basin stability instead: each attractor's share of --samples
    /// random initial states (default 300) at every ω of the grid.
    #[arg(long)]
    pub stability: bool,
    #[command(flatten)]
    pub waterfall: Box<waterfall::WaterfallArgs>,
    #[command(flatten)]
    pub region: BoxArgs,
    #[command(flatten)]
    pub sample: SampleArgs,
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
    #[arg(long, allow_hyphen_values = true, value_parser = clap::value_parser!(u32).range(i64::from(*DPI.start())..=i64::from(*DPI.end())))]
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

fn metric(s: &str) -> Result<Metric, BadValue> {
    Metric::parse(s).ok_or_else(|| BadValue(format!("`{s}`: expected {}", Metric::names())))
}

fn font_size(s: &str) -> Result<f64, BadValue> {
    s.parse::<f64>()
        .ok()
        .filter(|v| FONT_SIZE.contains(v))
        .ok_or_else(|| BadValue(format!("`{s}`: expected a size from 6 to 40 pixels")))
}

fn size(s: &str) -> Result<(u32, u32), BadValue> {
    let bad = || {
        BadValue(format!(
            "`{s}`: expected WIDTHxHEIGHT, each 200 to 4000 pixels"
        ))
    };
    let (w, h) = s.split_once('x').ok_or_else(bad)?;
    let n = |t: &str| t.parse::<u32>().ok().filter(|v| PANEL_PIXELS.contains(v));
    Ok((n(w).ok_or_else(bad)?, n(h).ok_or_else(bad)?))
}

/// The request the flags make.
fn request(cmd: &FigureCmd) -> FigureRequest {
    let (r, s, w) = (&cmd.region, &cmd.sample, &cmd.waterfall);
    FigureRequest {
        figure: cmd.figure.clone(),
        branches: cmd.branches,
        trace: cmd.trace,
        orbits: cmd.orbits,
        map: cmd.map,
        basins: cmd.basins,
        stability: cmd.stability,
        waterfall: w.on,
        direction: w.direction.map(super::Which::directions),
        signal: w.signal.map(super::SignalArg::signal),
        orders: w.orders,
        from: cmd.grid.from,
        to: cmd.grid.to,
        step: cmd.grid.step,
        size: cmd.size,
        metric: cmd.metric,
        si: cmd.units == Some(Units::Si),
        dpi: cmd.dpi,
        font_size: cmd.font_size,
        legend: cmd.legend,
        data: cmd.data.clone(),
        output: cmd.output.clone(),
        format: cmd.format,
        p: r.p,
        v: r.v,
        threads: r.threads,
        follow_periods: r.follow_periods,
        samples: s.samples,
        seed: s.seed,
    }
}

/// The request's fields by flag: `--trace`, `--metric f_max`.
struct Flags;

impl Names for Flags {
    fn flag(&self, field: Field) -> String {
        match field {
            Field::Figure => "a paper figure".into(),
            f => format!("--{}", f.name().replace('_', "-")),
        }
    }

    fn given(&self, g: &Given) -> String {
        match (&g.field, &g.value) {
            (Field::Figure, _) | (_, None) => self.flag(g.field),
            (f, Some(v)) => format!("{} {v}", self.flag(*f)),
        }
    }
}

impl From<FigureError> for CliError {
    fn from(e: FigureError) -> Self {
        match e {
            FigureError::Request(r) => CliError::Input(r.words(&Flags)),
            FigureError::Invalid(v) => v.into(),
            FigureError::Failed(why) => CliError::Other(why),
            FigureError::Draw(e) => e.into(),
            FigureError::Write(e) => e.into(),
            FigureError::Data(e) => e.into(),
            FigureError::Stopped => CliError::Other("stopped".into()),
        }
    }
}

/// The cases: `--preset` with `--set`, or a paper figure's panel with the
/// same `--set`, on the grid and solve flags.
impl Source for FigureCmd {
    type Error = CliError;

    fn case(&self, panel: Option<&str>) -> Result<(Preset, SweepSettings), CliError> {
        let (_, preset) = match panel {
            Some(name) => load_case(&CaseArgs {
                preset: name.to_string(),
                set: self.case.set.clone(),
            })?,
            None => load_case(&self.case)?,
        };
        let s = settings(&preset, &self.grid, &self.solve)?;
        Ok((preset, s))
    }

    fn note(&self, text: &str) {
        crate::out::stderr(text);
    }

    fn map_threads(&self) -> String {
        format!("{}-map", crate::worker::THREAD_PREFIX)
    }
}

impl Run for FigureCmd {
    fn run(&self) -> Result<(), CliError> {
        crate::figure::request::write(&request(self), self)
    }
}
