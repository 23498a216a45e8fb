//! `hypoid figure`: paper-style figures as SVG, PNG or PDF (the painters
//! are [`crate::figure`]'s). The request is checked whole before anything
//! is solved (one mode at a time, no option the mode would ignore, the
//! format known), then the figure drawn, written atomically, and its data
//! beside it if asked. The basin map and basin stability are `attractors`',
//! the order waterfall `waterfall`'s.

mod attractors;
mod waterfall;

use super::{
    BoxArgs, CaseArgs, GridArgs, Run, SampleArgs, SolveArgs, Units, load_case, scales, settings,
};
use crate::error::{BadValue, CliError};
use crate::figure::style::{BASE_DPI, FONT};
use crate::figure::{
    History, Kind, Orbits, Painter, Place, Response, Style, heat, panel, panels_of, render_with,
    short_title,
};
use clap::Args;
use hypoid_core::map::{Axis, Map};
use hypoid_core::names::Named;
use hypoid_core::{Metric, Violation, collect_both, short};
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

fn metric(s: &str) -> Result<Metric, BadValue> {
    Metric::parse(s).ok_or_else(|| BadValue(format!("`{s}`: expected {}", Metric::names())))
}

fn font_size(s: &str) -> Result<f64, BadValue> {
    s.parse::<f64>()
        .ok()
        .filter(|v| (6.0..=40.0).contains(v))
        .ok_or_else(|| BadValue(format!("`{s}`: expected a size from 6 to 40 pixels")))
}

fn size(s: &str) -> Result<(u32, u32), BadValue> {
    let bad = || {
        BadValue(format!(
            "`{s}`: expected WIDTHxHEIGHT, each 200 to 4000 pixels"
        ))
    };
    let (w, h) = s.split_once('x').ok_or_else(bad)?;
    let n = |t: &str| t.parse::<u32>().ok().filter(|v| (200..=4000).contains(v));
    Ok((n(w).ok_or_else(bad)?, n(h).ok_or_else(bad)?))
}

/// What the figure is.
enum Mode {
    /// The frequency response of the case, or of a paper figure's panels.
    Response,
    Trace(f64),
    Orbits,
    Map(hypoid_core::map::Axis),
    Basins(f64),
    Stability,
    Waterfall,
}

/// The mode asked for; two modes, or an option the mode ignores, refused.
fn mode(cmd: &FigureCmd, kind: Kind) -> Result<Mode, CliError> {
    let given: Vec<&str> = [
        cmd.figure.as_ref().map(|_| "a paper figure"),
        cmd.trace.map(|_| "--trace"),
        cmd.orbits.then_some("--orbits"),
        cmd.map.map(|_| "--map"),
        cmd.basins.map(|_| "--basins"),
        cmd.stability.then_some("--stability"),
        cmd.waterfall.on.then_some("--waterfall"),
    ]
    .into_iter()
    .flatten()
    .collect();
    if given.len() > 1 {
        return Err(CliError::Input(format!(
            "{}: one figure at a time (a response, a paper figure, --trace, --orbits, --map, --basins, --stability or --waterfall)",
            given.join(" with ")
        )));
    }
    let mode = match (cmd.trace, cmd.orbits, cmd.map, cmd.basins) {
        (Some(w), _, _, _) => Mode::Trace(w),
        (_, true, _, _) => Mode::Orbits,
        (_, _, Some(y), _) => Mode::Map(y),
        (_, _, _, Some(w)) => Mode::Basins(w),
        _ if cmd.stability => Mode::Stability,
        _ if cmd.waterfall.on => Mode::Waterfall,
        _ => Mode::Response,
    };
    let what = given.first().copied().unwrap_or("a response");
    let refuse = |flag: &str, why: &str| Err(CliError::Input(format!("{flag} with {what}: {why}")));
    attractors::refused(cmd, &mode, what)?;
    waterfall::refused(cmd, &mode, what)?;
    if !matches!(mode, Mode::Response) {
        if cmd.branches {
            return refuse(
                "--branches",
                "the branches are drawn on a frequency response only",
            );
        }
        if let Some(m) = cmd.metric {
            return refuse(
                &format!("--metric {}", m.name()),
                "only a frequency response draws a metric",
            );
        }
        if cmd.units == Some(Units::Si) && !matches!(mode, Mode::Waterfall) {
            return refuse(
                "--units si",
                "only a frequency response and the waterfall are drawn in SI units",
            );
        }
    }
    if let Mode::Trace(_) = mode {
        let grid = [
            ("--from", cmd.grid.from),
            ("--to", cmd.grid.to),
            ("--step", cmd.grid.step),
        ];
        if let Some((flag, Some(v))) = grid.into_iter().find(|g| g.1.is_some()) {
            return refuse(
                &format!("{flag} {}", short(v)),
                "the time history is of one ω, not a grid",
            );
        }
    }
    if matches!(mode, Mode::Map(_) | Mode::Waterfall) && cmd.legend.is_some() {
        return refuse("--legend", "the key is always beside the axes");
    }
    if let Some(d) = cmd.dpi
        && kind != Kind::Png
    {
        return Err(CliError::Input(format!(
            "--dpi {d}: only a PNG has a resolution (a {} is drawn to scale)",
            kind.name().to_uppercase()
        )));
    }
    Ok(mode)
}

/// The format: the extension's, or --format's where it says none; the two
/// must agree.
fn kind(cmd: &FigureCmd) -> Result<Kind, CliError> {
    match (Kind::by_extension(&cmd.output), cmd.format) {
        (Some(e), Some(f)) if e != f => Err(CliError::Input(format!(
            "--format {}: the file {} says {}",
            f.name(),
            cmd.output.display(),
            e.name()
        ))),
        (Some(k), _) | (None, Some(k)) => Ok(k),
        (None, None) => Ok(Kind::of(&cmd.output)?),
    }
}

fn style(cmd: &FigureCmd) -> Style {
    Style {
        scale: f64::from(cmd.dpi.unwrap_or(BASE_DPI)) / f64::from(BASE_DPI),
        font: cmd.font_size.unwrap_or(FONT),
        legend: cmd.legend.unwrap_or(Place::Auto),
    }
}

/// Draws `p`, writes the file and, if asked, its data.
fn finish<P: Painter>(
    cmd: &FigureCmd,
    kind: Kind,
    size: (u32, u32),
    p: &P,
) -> Result<(), CliError> {
    let bytes = render_with(kind, size, &style(cmd), p)?;
    crate::files::atomic_write(&cmd.output, &bytes)?;
    if let Some(dir) = &cmd.data {
        p.sketch().write(dir, size)?;
    }
    Ok(())
}

impl Run for FigureCmd {
    fn run(&self) -> Result<(), CliError> {
        run_figure(self)
    }
}

fn run_figure(cmd: &FigureCmd) -> Result<(), CliError> {
    let kind = kind(cmd)?;
    let mode = mode(cmd, kind)?;
    if let Some(dir) = &cmd.data
        && dir.exists()
        && !dir.is_dir()
    {
        return Err(CliError::Input(format!(
            "--data {}: not a directory",
            dir.display()
        )));
    }
    let (w, h) = cmd.size;
    let metric = cmd.metric.unwrap_or(Metric::FRms);
    let units = cmd.units.unwrap_or(Units::Model);
    if let Some(fig) = &cmd.figure {
        let names = panels_of(fig);
        if names.is_empty() {
            return Err(CliError::Input(format!(
                "`{fig}`: no figure of that name (the paper's are fig02 … fig12: see `hypoid presets`)"
            )));
        }
        let mut panels = Vec::new();
        for name in &names {
            let case = CaseArgs {
                preset: name.to_string(),
                set: cmd.case.set.clone(),
            };
            let (_, preset) = load_case(&case)?;
            let s = settings(&preset, &cmd.grid, &cmd.solve)?;
            let units = scales(&preset, units)?;
            crate::out::stderr(&format!("solving {name}"));
            let mut p = panel(&preset.title, &preset, &s, cmd.branches);
            (p.metric, p.units) = (metric, units);
            panels.push(p);
        }
        let cols = if panels.len() > 3 { 2 } else { panels.len() };
        let rows = panels.len().div_ceil(cols) as u32;
        let fig = Response { panels, cols };
        return finish(cmd, kind, (w * cols as u32, h * rows), &fig);
    }
    let (_, preset) = load_case(&cmd.case)?;
    let s = settings(&preset, &cmd.grid, &cmd.solve)?;
    match mode {
        Mode::Trace(omega) => {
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
            let fig = History {
                title: format!("{}: steady state at ω = {omega}", preset.title),
                trace: tr,
            };
            finish(cmd, kind, (w * 3 / 2, h), &fig)
        }
        Mode::Orbits => {
            let (up, down) = collect_both(&preset.params, &s);
            let dots = up
                .iter()
                .chain(&down)
                .filter_map(|p| {
                    let xs = hypoid_core::strobe(&preset.params, &s, p, 64).ok()?;
                    Some((p.direction, p.omega, xs.iter().map(|x| x[0]).collect()))
                })
                .collect();
            let fig = Orbits {
                title: format!("{}: orbit diagram", short_title(&preset.title)),
                dots,
            };
            finish(cmd, kind, (w, h), &fig)
        }
        Mode::Map(y) => {
            let map = Map {
                title: preset.title.clone(),
                params: preset.params.clone(),
                settings: s,
                y,
                units: None,
            };
            map.y
                .validate(&map.params)
                .map_err(|e| CliError::Input(format!("--map {}", Violation::joined(&e))))?;
            map.validate()?;
            let rows: Vec<usize> = (0..map.y.len()).collect();
            let threads = std::thread::available_parallelism().map_or(1, std::num::NonZero::get);
            let mut solved = Vec::with_capacity(rows.len());
            let name = format!("{}-map", crate::worker::THREAD_PREFIX);
            hypoid_core::map::pool::solve_rows(
                &map,
                &rows,
                threads,
                &name,
                &|| false,
                &mut |_, row| {
                    solved.push(row);
                    std::ops::ControlFlow::Continue(())
                },
            );
            let fig = heat::Heat { map, rows: solved };
            finish(cmd, kind, (w + heat::KEY, h), &fig)
        }
        Mode::Basins(omega) => attractors::basin_map(cmd, kind, &preset, &s, omega),
        Mode::Stability => attractors::stability(cmd, kind, &preset, &s),
        Mode::Waterfall => waterfall::draw(cmd, kind, &preset, &s, scales(&preset, units)?),
        Mode::Response => {
            let units = scales(&preset, units)?;
            let mut p = panel(&preset.title, &preset, &s, cmd.branches);
            (p.metric, p.units) = (metric, units);
            let fig = Response {
                panels: vec![p],
                cols: 1,
            };
            finish(cmd, kind, (w, h), &fig)
        }
    }
}
