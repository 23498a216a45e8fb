//! `hypoid.figure(…)`: the CLI's `hypoid figure` through the same typed
//! request of the figure crate (checked, solved, drawn and written
//! atomically there), with the keywords for flags: a refused request
//! raises ValueError naming the keywords, in the CLI's words.

use crate::basins::{count, span};
use crate::case::{Case, directions, invalid, setting_texts};
use crate::run::{Watch, interruptible};
use hypoid_core::basin;
use hypoid_core::map::Axis;
use hypoid_core::names::Named;
use hypoid_core::spectrum::Signal;
use hypoid_core::waterfall::{MAX_ORDER, TOP_ORDER};
use hypoid_core::{Metric, Preset, SweepSettings};
use hypoid_figure::data::DataError;
use hypoid_figure::request::{
    DPI, FONT_SIZE, Field, FigureError, Given, Names, PANEL_PIXELS, Source, write,
};
use hypoid_figure::{FigureRequest, Kind, Place};
use pyo3::exceptions::{PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::collections::HashMap;
use std::path::PathBuf;

/// The keywords as the caller gave them, for the messages.
struct Keywords(HashMap<&'static str, String>);

/// A field's keyword.
fn keyword(field: Field) -> &'static str {
    match field {
        Field::From | Field::To | Field::Step => "omega",
        f => f.name(),
    }
}

impl Names for Keywords {
    fn flag(&self, field: Field) -> String {
        format!("{}=", keyword(field))
    }

    fn given(&self, g: &Given) -> String {
        let k = keyword(g.field);
        match self.0.get(k) {
            Some(v) => format!("{k}={v}"),
            None => format!("{k}="),
        }
    }
}

/// What the work returns when it fails: the figure crate's error (worded
/// once the keywords are at hand) or Python's.
enum Fail {
    Figure(FigureError),
    Py(PyErr),
}

impl From<FigureError> for Fail {
    fn from(e: FigureError) -> Self {
        Fail::Figure(e)
    }
}

impl Fail {
    fn into_py(self, names: &Keywords) -> PyErr {
        match self {
            Fail::Py(e) => e,
            Fail::Figure(FigureError::Request(r)) => PyValueError::new_err(r.words(names)),
            Fail::Figure(e @ FigureError::Invalid(_)) => PyValueError::new_err(e.to_string()),
            // (the CLI's words name its flag: here the keyword)
            Fail::Figure(FigureError::Data(DataError::NotADirectory(p))) => {
                PyOSError::new_err(format!("data={}: not a directory", p.display()))
            }
            Fail::Figure(FigureError::Data(DataError::CannotMake { path, source })) => {
                PyOSError::new_err(format!(
                    "data={}: cannot make the directory: {source}",
                    path.display()
                ))
            }
            Fail::Figure(e @ (FigureError::Write(_) | FigureError::Data(_))) => {
                PyOSError::new_err(e.to_string())
            }
            Fail::Figure(e) => PyRuntimeError::new_err(e.to_string()),
        }
    }
}

/// The cases: the one given, or each panel's preset, on `omega`'s grid.
struct Cases<'a> {
    case: &'a Case,
    omega: Option<(f64, f64, f64)>,
    /// the solver's keyword settings, as text
    settings: &'a [(String, String)],
    watch: &'a Watch,
}

impl Source for Cases<'_> {
    type Error = Fail;

    fn case(&self, panel: Option<&str>) -> Result<(Preset, SweepSettings), Fail> {
        let case = match panel {
            Some(name) => &Case::load(name).map_err(Fail::Py)?,
            None => self.case,
        };
        let s = case
            .settings_of(self.omega, self.settings)
            .map_err(Fail::Py)?;
        Ok((case.preset.clone(), s))
    }

    fn note(&self, _text: &str) {
        self.watch.tick();
    }

    fn stopped(&self) -> bool {
        self.watch.stopped()
    }
}

fn refuse<T>(what: String, why: &str) -> PyResult<T> {
    Err(invalid(format!("{what}: {why}")))
}

/// A choice among words (`signal="p"`), or ValueError naming it.
fn parsed<T, E: std::fmt::Display>(
    key: &str,
    v: Option<&str>,
    parse: impl Fn(&str) -> Result<T, E>,
) -> PyResult<Option<T>> {
    v.map(|s| parse(s).map_err(|e| invalid(format!("{key}='{s}': {e}"))))
        .transpose()
}

fn ranged<T: PartialOrd + Copy + std::fmt::Debug>(
    key: &str,
    v: Option<T>,
    lo: T,
    hi: T,
) -> PyResult<Option<T>> {
    match v {
        Some(x) if !(lo..=hi).contains(&x) => refuse(
            format!("{key}={x:?}"),
            &format!("expected {lo:?} to {hi:?}"),
        ),
        _ => Ok(v),
    }
}

/// Draws a figure as `hypoid figure` does and writes it to `output`
/// (`.svg`, `.png`, `.pdf`, or as `format` says) atomically. `figure` is
/// a paper figure (`"fig05"`, every panel); else `case` (a `Case` or a
/// preset's name) is drawn: its response, or the one mode given (`trace`,
/// `orbits`, `map`, `basins`, `stability`, `waterfall`). An option the
/// mode would ignore raises ValueError naming both keywords; nothing is
/// written then. The GIL is released while it solves.
#[pyfunction]
#[pyo3(signature = (output, figure=None, *, case=None, branches=false, trace=None,
    orbits=false, map=None, basins=None, stability=false, waterfall=false,
    direction="up", signal="f", orders=TOP_ORDER, omega=None, size=(800, 560),
    metric=None, units=None, dpi=None, font_size=None, legend=None, data=None,
    format=None, p=None, v=None, samples=None, seed=1, follow_periods=120,
    threads=None, progress=false, **settings))]
#[allow(clippy::too_many_lines)]
pub fn figure(
    py: Python<'_>,
    output: PathBuf,
    figure: Option<String>,
    case: Option<&Bound<'_, PyAny>>,
    branches: bool,
    trace: Option<f64>,
    orbits: bool,
    map: Option<String>,
    basins: Option<f64>,
    stability: bool,
    waterfall: bool,
    direction: &str,
    signal: &str,
    orders: f64,
    omega: Option<(f64, f64, f64)>,
    size: (u32, u32),
    metric: Option<String>,
    units: Option<String>,
    dpi: Option<u32>,
    font_size: Option<f64>,
    legend: Option<String>,
    data: Option<PathBuf>,
    format: Option<String>,
    p: Option<(f64, f64, f64)>,
    v: Option<(f64, f64, f64)>,
    samples: Option<u64>,
    seed: u64,
    follow_periods: u32,
    threads: Option<u16>,
    progress: bool,
    settings: Option<&Bound<'_, PyDict>>,
) -> PyResult<()> {
    let settings = setting_texts(settings)?;
    let mut given: HashMap<&'static str, String> = HashMap::new();
    let mut note = |k: &'static str, v: String| {
        given.insert(k, v);
    };
    let quote = |s: &str| format!("'{s}'");
    let triple = |(a, b, c): (f64, f64, f64)| format!("({a:?}, {b:?}, {c:?})");
    if let (Some(f), Some(_)) = (&figure, case) {
        return refuse(
            format!("case= with figure='{f}'"),
            "a paper figure's panels are its own presets",
        );
    }
    let case: Case = match case {
        None => Case::load(hypoid_core::preset::DEFAULT)?,
        Some(c) => match c.cast::<Case>() {
            Ok(c) => c.get().clone(),
            Err(_) => Case::load(
                &c.extract::<String>()
                    .map_err(|_| invalid("case: expected a hypoid.Case or a preset's name"))?,
            )?,
        },
    };
    for (k, on) in [
        ("branches", branches),
        ("orbits", orbits),
        ("stability", stability),
        ("waterfall", waterfall),
    ] {
        if on {
            note(k, "True".into());
        }
    }
    figure.iter().for_each(|f| note("figure", quote(f)));
    trace.iter().for_each(|w| note("trace", format!("{w:?}")));
    map.iter().for_each(|m| note("map", quote(m)));
    basins.iter().for_each(|w| note("basins", format!("{w:?}")));
    note("direction", quote(direction));
    note("signal", quote(signal));
    note("orders", format!("{orders:?}"));
    omega.iter().for_each(|&o| note("omega", triple(o)));
    metric.iter().for_each(|m| note("metric", quote(m)));
    units.iter().for_each(|u| note("units", quote(u)));
    dpi.iter().for_each(|d| note("dpi", d.to_string()));
    legend.iter().for_each(|l| note("legend", quote(l)));
    data.iter()
        .for_each(|d| note("data", quote(&d.display().to_string())));
    format.iter().for_each(|f| note("format", quote(f)));
    p.iter().for_each(|&s| note("p", triple(s)));
    v.iter().for_each(|&s| note("v", triple(s)));
    threads.iter().for_each(|t| note("threads", t.to_string()));
    note("follow_periods", follow_periods.to_string());
    samples.iter().for_each(|n| note("samples", n.to_string()));
    note("seed", seed.to_string());
    let names = Keywords(given);

    let (w, h) = size;
    if !(PANEL_PIXELS.contains(&w) && PANEL_PIXELS.contains(&h)) {
        return refuse(
            format!("size=({w}, {h})"),
            "expected (width, height), each 200 to 4000 pixels",
        );
    }
    let direction = match direction {
        "up" => None,
        d => Some(directions(d)?),
    };
    let signal = match signal {
        "f" => None,
        "p" => Some(Signal::Displacement),
        s => return refuse(format!("signal='{s}'"), "expected f or p"),
    };
    let orders = if orders == TOP_ORDER {
        None
    } else {
        ranged("orders", Some(orders), 1.0, MAX_ORDER)?
    };
    let si = match units.as_deref() {
        None | Some("model") => false,
        Some("si") => true,
        Some(u) => return refuse(format!("units='{u}'"), "expected model or si"),
    };
    let request = FigureRequest {
        figure,
        branches,
        trace,
        orbits,
        map: parsed("map", map.as_deref(), Axis::parse)?,
        basins,
        stability,
        waterfall,
        direction,
        signal,
        orders,
        from: omega.map(|o| o.0),
        to: omega.map(|o| o.1),
        step: omega.map(|o| o.2),
        size,
        metric: parsed("metric", metric.as_deref(), |m| {
            Metric::parse(m).ok_or_else(|| format!("expected {}", Metric::names()))
        })?,
        si,
        dpi: ranged("dpi", dpi, *DPI.start(), *DPI.end())?,
        font_size: ranged("font_size", font_size, *FONT_SIZE.start(), *FONT_SIZE.end())?,
        legend: parsed("legend", legend.as_deref(), Place::parse)?,
        data,
        output,
        format: parsed("format", format.as_deref(), Kind::parse)?,
        p: span("p", p)?,
        v: span("v", v)?,
        threads: threads
            .map(|n| count("threads", n, basin::THREADS))
            .transpose()?,
        follow_periods: count("follow_periods", follow_periods, basin::FOLLOW_PERIODS)?,
        samples: samples
            .map(|n| count("samples", n, basin::SAMPLES))
            .transpose()?,
        seed,
    };
    let done = interruptible(py, progress.then_some("figure"), |watch| {
        let cases = Cases {
            case: &case,
            omega,
            settings: &settings,
            watch,
        };
        write(&request, &cases)
    })?;
    done.map_err(|e| e.into_py(&names))
}
