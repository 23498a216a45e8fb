//! `hypoid figure` run: the request checked whole before anything is
//! solved (one mode at a time, no option the mode would ignore, the format
//! known), then the figure drawn, written atomically, and its data beside
//! it if asked.

use super::canvas::{Kind, Painter, render_with};
use super::style::{BASE_DPI, FONT, Place, Style};
use super::{FigureCmd, History, Orbits, Response, heat, panel, panels_of, short_title};
use crate::cli::{CliError, Units, load_case, scales, settings};
use hypoid_core::map::Map;
use hypoid_core::names::Named;
use hypoid_core::{Metric, collect_both, export, short};

/// What the figure is.
enum Mode {
    /// The frequency response of the case, or of a paper figure's panels.
    Response,
    Trace(f64),
    Orbits,
    Map(hypoid_core::map::Axis),
}

/// The mode asked for; two modes, or an option the mode ignores, refused.
fn mode(cmd: &FigureCmd, kind: Kind) -> Result<Mode, CliError> {
    let given: Vec<&str> = [
        cmd.figure.as_ref().map(|_| "a paper figure"),
        cmd.trace.map(|_| "--trace"),
        cmd.orbits.then_some("--orbits"),
        cmd.map.map(|_| "--map"),
    ]
    .into_iter()
    .flatten()
    .collect();
    if given.len() > 1 {
        return Err(CliError::Input(format!(
            "{}: one figure at a time (a response, a paper figure, --trace, --orbits or --map)",
            given.join(" with ")
        )));
    }
    let mode = match (cmd.trace, cmd.orbits, cmd.map) {
        (Some(w), _, _) => Mode::Trace(w),
        (_, true, _) => Mode::Orbits,
        (_, _, Some(y)) => Mode::Map(y),
        _ => Mode::Response,
    };
    let what = given.first().copied().unwrap_or("");
    let refuse = |flag: &str, why: &str| Err(CliError::Input(format!("{flag} with {what}: {why}")));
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
        if cmd.units == Some(Units::Si) {
            return refuse(
                "--units si",
                "only a frequency response is drawn in SI units",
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
    if matches!(mode, Mode::Map(_)) && cmd.legend.is_some() {
        return refuse("--legend", "the map's key is always beside it");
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
        (None, None) => Kind::of(&cmd.output).map_err(CliError::Input),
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
    let bytes = render_with(kind, size, &style(cmd), p).map_err(CliError::Other)?;
    export::atomic_write(&cmd.output, &bytes)
        .map_err(|e| CliError::Other(format!("cannot write {}: {e}", cmd.output.display())))?;
    if let Some(dir) = &cmd.data {
        p.sketch().write(dir, size).map_err(CliError::Other)?;
    }
    Ok(())
}

pub fn run_figure(cmd: &FigureCmd) -> Result<(), CliError> {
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
            let case = crate::cli::CaseArgs {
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
            finish(cmd, kind, (w + heat::KEY, h), &fig)
        }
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
