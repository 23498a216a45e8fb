//! A checked request solved and drawn: the case (or each panel of a paper
//! figure) from the shell's [`Source`], what the mode needs solved, the
//! painter, the bytes; [`write`] puts them in the file atomically and the
//! data beside it.

use super::field::{Field, FigureError, Given, RequestError};
use super::{FigureRequest, Mode, SAMPLES};
use crate::basins::{self, BasinMap};
use crate::data::Sketch;
use crate::stability::{Stability, curves};
use crate::{
    History, Kind, Orbits, Painter, Response, heat, panel, panels_of, render_with, short_title,
    waterfall,
};
use hypoid_core::bands::bands;
use hypoid_core::basin::{BasinSettings, Census, Progress};
use hypoid_core::map::Map;
use hypoid_core::names::Named;
use hypoid_core::spectrum::Signal;
use hypoid_core::{Preset, SweepSettings, collect_both, short};
use std::ops::ControlFlow;

/// What the shell supplies: the cases with their settings, its notes of
/// progress, and whether to stop.
pub trait Source: Sync {
    /// The shell's error, which a [`FigureError`] becomes.
    type Error: From<FigureError>;
    /// The case and its settings: a paper figure's panel by name, or
    /// (`None`) the one case.
    fn case(&self, panel: Option<&str>) -> Result<(Preset, SweepSettings), Self::Error>;
    /// A line saying what is being solved (the CLI's stderr).
    fn note(&self, _text: &str) {}
    /// Whether to stop (the core's cancel); a stopped figure is not written.
    fn stopped(&self) -> bool {
        false
    }
    /// The name of the map's worker threads.
    fn map_threads(&self) -> String {
        "hypoid-figure-map".into()
    }
}

/// A figure drawn: the file's bytes, and what its data would be.
pub struct Drawn {
    pub bytes: Vec<u8>,
    pub sketch: Sketch,
    /// The canvas in figure pixels.
    pub size: (u32, u32),
}

fn drawn<P: Painter>(
    r: &FigureRequest,
    kind: Kind,
    size: (u32, u32),
    p: &P,
) -> Result<Drawn, FigureError> {
    Ok(Drawn {
        bytes: render_with(kind, size, &r.style(), p)?,
        sketch: p.sketch(),
        size,
    })
}

fn bad(field: Field, value: String, why: impl Into<String>) -> FigureError {
    RequestError::Bad {
        given: Given::with(field, value),
        why: why.into(),
    }
    .into()
}

fn scales(preset: &Preset, si: bool) -> Result<Option<hypoid_core::units::Scales>, FigureError> {
    preset
        .scales(si)
        .map_err(|why| bad(Field::Units, "si".into(), why))
}

fn metric(r: &FigureRequest) -> hypoid_core::Metric {
    r.metric.unwrap_or(hypoid_core::Metric::FRms)
}

/// Checks the request, solves what it needs and draws it.
pub fn render<S: Source>(r: &FigureRequest, src: &S) -> Result<Drawn, S::Error> {
    let kind = r.kind().map_err(FigureError::from)?;
    let mode = r.mode(kind).map_err(FigureError::from)?;
    if let Some(dir) = &r.data
        && dir.exists()
        && !dir.is_dir()
    {
        let e = bad(Field::Data, dir.display().to_string(), "not a directory");
        return Err(e.into());
    }
    let (w, h) = r.size;
    if let Some(fig) = &r.figure {
        let names = panels_of(fig);
        if names.is_empty() {
            return Err(FigureError::from(RequestError::NoFigure(fig.clone())).into());
        }
        let mut panels = Vec::new();
        for name in &names {
            let (preset, s) = src.case(Some(name))?;
            let units = scales(&preset, r.si)?;
            src.note(&format!("solving {name}"));
            let mut p = panel(&preset.title, &preset, &s, r.branches);
            (p.metric, p.units) = (metric(r), units);
            panels.push(p);
        }
        let cols = if panels.len() > 3 { 2 } else { panels.len() };
        let rows = panels.len().div_ceil(cols) as u32;
        let fig = Response { panels, cols };
        return Ok(drawn(r, kind, (w * cols as u32, h * rows), &fig)?);
    }
    let (preset, s) = src.case(None)?;
    Ok(one(r, src, kind, mode, &preset, &s)?)
}

/// The one case's figure.
fn one<S: Source>(
    r: &FigureRequest,
    src: &S,
    kind: Kind,
    mode: Mode,
    preset: &Preset,
    s: &SweepSettings,
) -> Result<Drawn, FigureError> {
    let (w, h) = r.size;
    let cancel = || src.stopped();
    match mode {
        Mode::Trace(omega) => {
            if !(omega.is_finite() && omega > 0.0) {
                return Err(bad(Field::Trace, short(omega), "ω must be > 0"));
            }
            let (_, tr) = hypoid_core::trace(&preset.params, s, omega, None, 4, 400, &cancel)
                .map_err(|st| {
                    FigureError::Failed(format!(
                        "ω = {}: the solution failed ({})",
                        short(omega),
                        st.name()
                    ))
                })?;
            let fig = History {
                title: format!("{}: steady state at ω = {omega}", preset.title),
                trace: tr,
            };
            drawn(r, kind, (w * 3 / 2, h), &fig)
        }
        Mode::Orbits => {
            let (up, down) = collect_both(&preset.params, s);
            let dots = up
                .iter()
                .chain(&down)
                .filter_map(|p| {
                    let xs = hypoid_core::strobe(&preset.params, s, p, 64).ok()?;
                    Some((p.direction, p.omega, xs.iter().map(|x| x[0]).collect()))
                })
                .collect();
            let fig = Orbits {
                title: format!("{}: orbit diagram", short_title(&preset.title)),
                dots,
            };
            drawn(r, kind, (w, h), &fig)
        }
        Mode::Map(y) => {
            let map = Map {
                title: preset.title.clone(),
                params: preset.params.clone(),
                settings: s.clone(),
                y,
                units: None,
            };
            map.y
                .validate(&map.params)
                .map_err(|e| RequestError::Axis(hypoid_core::Violation::joined(&e)))?;
            map.validate().map_err(FigureError::Invalid)?;
            let rows: Vec<usize> = (0..map.y.len()).collect();
            let threads = std::thread::available_parallelism().map_or(1, std::num::NonZero::get);
            let mut solved = Vec::with_capacity(rows.len());
            hypoid_core::map::pool::solve_rows(
                &map,
                &rows,
                threads,
                &src.map_threads(),
                &cancel,
                &mut |_, row| {
                    solved.push(row);
                    ControlFlow::Continue(())
                },
            );
            let fig = heat::Heat { map, rows: solved };
            drawn(r, kind, (w + heat::KEY, h), &fig)
        }
        Mode::Basins(omega) => basin_map(r, src, kind, preset, s, omega),
        Mode::Stability => stability(r, src, kind, preset, s),
        Mode::Waterfall {
            direction,
            signal,
            top,
        } => {
            let units = scales(preset, r.si)?;
            src.note(&format!("solving the {} sweep", direction.name()));
            let lines =
                hypoid_core::waterfall::waterfall(&preset.params, s, &[direction], (signal, top));
            let name = match signal {
                Signal::Force => "mesh force F",
                Signal::Displacement => "transmission error p",
            };
            let fig = waterfall::Waterfall {
                title: format!(
                    "{}: order waterfall of the {name}, {} sweep",
                    short_title(&preset.title),
                    direction.name()
                ),
                signal,
                units,
                grid: s.grid,
                top,
                lines,
            };
            drawn(r, kind, (w + waterfall::KEY, h), &fig)
        }
        Mode::Response => {
            let units = scales(preset, r.si)?;
            let mut p = panel(&preset.title, preset, s, r.branches);
            (p.metric, p.units) = (metric(r), units);
            let fig = Response {
                panels: vec![p],
                cols: 1,
            };
            drawn(r, kind, (w, h), &fig)
        }
    }
}

fn basin_settings(r: &FigureRequest, s: &SweepSettings) -> BasinSettings {
    BasinSettings {
        sweep: s.clone(),
        max_periods: r.follow_periods,
        threads: r.threads.map_or_else(
            || std::thread::available_parallelism().map_or(1, std::num::NonZero::get),
            usize::from,
        ),
        early: true,
    }
}

/// The basin map at `omega`: the sweeps and branches solved, then every
/// node of the box (default: around the motions known at ω).
fn basin_map<S: Source>(
    r: &FigureRequest,
    src: &S,
    kind: Kind,
    preset: &Preset,
    s: &SweepSettings,
    omega: f64,
) -> Result<Drawn, FigureError> {
    if !(omega.is_finite() && omega > 0.0) {
        return Err(bad(Field::Basins, short(omega), "ω must be > 0"));
    }
    src.note("solving the sweeps and branches");
    let k = Census::new(&preset.params, s, &|| src.stopped());
    let (p, v) = k.box_at(omega);
    let boxes = (r.p.unwrap_or(p), r.v.unwrap_or(v));
    src.note(&format!(
        "basins at ω = {}: {} × {} initial states",
        short(omega),
        boxes.0.len(),
        boxes.1.len()
    ));
    let mut quiet = Progress {
        cancel: &|| src.stopped(),
        on_batch: &mut |_| ControlFlow::Continue(()),
    };
    let b = k.basins_at(&basin_settings(r, s), (omega, boxes), None, &mut quiet);
    let fig = BasinMap {
        title: format!(
            "{}: basins at ω = {}",
            short_title(&preset.title),
            short(omega)
        ),
        basins: &b,
    };
    let (w, h) = r.size;
    drawn(r, kind, (w + basins::KEY, h), &fig)
}

/// Basin stability over the grid of `s`: each attractor's share of the
/// random initial states at every ω.
fn stability<S: Source>(
    r: &FigureRequest,
    src: &S,
    kind: Kind,
    preset: &Preset,
    s: &SweepSettings,
) -> Result<Drawn, FigureError> {
    src.note("solving the sweeps and branches");
    let k = Census::new(&preset.params, s, &|| src.stopped());
    let g = s.grid;
    let omegas: Vec<f64> = (0..g.len()).map(|i| g.omega(i)).collect();
    let (p, v) = k.box_over(g.to);
    let boxes = (r.p.unwrap_or(p), r.v.unwrap_or(v));
    let n = r.samples.map_or(SAMPLES, |n| n as usize);
    let seed = r.seed;
    src.note(&format!(
        "basin stability at {} frequencies, {n} initial states each",
        omegas.len()
    ));
    let rows = k.stability(
        &basin_settings(r, s),
        (&omegas, boxes),
        (n, seed),
        &|| src.stopped(),
        &mut |b| {
            let found = b.attractors.iter().filter(|a| a.kind.attracts()).count();
            src.note(&format!("ω = {}: {found} attractor(s)", short(b.omega)));
            ControlFlow::Continue(())
        },
    );
    let fig = Stability {
        title: format!(
            "{}: basin stability ({n} initial states, seed {seed})",
            short_title(&preset.title)
        ),
        curves: curves(&rows, &k.branches, n),
        bands: bands(&k.up, &k.down)
            .iter()
            .map(|b| (b.from, b.to))
            .collect(),
        from: g.from,
        to: g.to,
        step: g.step,
    };
    drawn(r, kind, r.size, &fig)
}

/// Renders the request and writes the file atomically and, if asked, its
/// data; nothing is written once the source says stop.
pub fn write<S: Source>(r: &FigureRequest, src: &S) -> Result<(), S::Error> {
    let d = render(r, src)?;
    if src.stopped() {
        return Err(FigureError::Stopped.into());
    }
    hypoid_files::atomic_write(&r.output, &d.bytes).map_err(FigureError::from)?;
    if let Some(dir) = &r.data {
        d.sketch.write(dir, d.size).map_err(FigureError::from)?;
    }
    Ok(())
}
