//! A figure as asked for, typed and free of any argument parser: what
//! `hypoid figure` and Python's `hypoid.figure` both build, checked whole
//! before anything is solved ([`check`]: one mode at a time, no option the
//! mode would ignore, the format known), then solved, drawn and written
//! atomically with its data beside it if asked ([`draw`]). Errors name the
//! request's fields ([`Field`]); each shell words them as its own flags or
//! keywords ([`Names`]).

mod check;
mod draw;
mod field;

pub use draw::{Drawn, Source, render, write};
pub use field::{Field, FigureError, Given, Keys, Names, RequestError};

use crate::{Kind, Place};
use hypoid_core::map::Axis;
use hypoid_core::spectrum::Signal;
use hypoid_core::{Direction, Grid, Metric};
use std::ops::RangeInclusive;
use std::path::PathBuf;

/// Random initial states at each ω of basin stability, unless `samples`.
pub const SAMPLES: usize = 300;

/// A panel's width and height in pixels, each.
pub const PANEL_PIXELS: RangeInclusive<u32> = 200..=4000;
/// A PNG's resolution.
pub const DPI: RangeInclusive<u32> = 50..=1200;
/// The tick labels' size in pixels at 100 dpi.
pub const FONT_SIZE: RangeInclusive<f64> = 6.0..=40.0;

/// Every option of a figure, as given (`None`: not given).
#[derive(Clone, Debug)]
pub struct FigureRequest {
    /// A paper figure drawn with all its panels (`fig05`: fig05a–fig05d);
    /// without it, the one case of the [`Source`].
    pub figure: Option<String>,
    /// The continued branches too, on a frequency response.
    pub branches: bool,
    pub trace: Option<f64>,
    pub orbits: bool,
    pub map: Option<Axis>,
    pub basins: Option<f64>,
    pub stability: bool,
    pub waterfall: bool,
    /// The waterfall's sweep(s), as given.
    pub direction: Option<&'static [Direction]>,
    pub signal: Option<Signal>,
    pub orders: Option<f64>,
    /// The grid's ends and step where given (the settings come from the
    /// [`Source`]; these are for the checks).
    pub from: Option<f64>,
    pub to: Option<f64>,
    pub step: Option<f64>,
    /// One panel's size in pixels.
    pub size: (u32, u32),
    pub metric: Option<Metric>,
    /// The response (or the waterfall) in SI units.
    pub si: bool,
    pub dpi: Option<u32>,
    pub font_size: Option<f64>,
    pub legend: Option<Place>,
    /// Where the plotted series go as CSV, beside a matplotlib script.
    pub data: Option<PathBuf>,
    pub output: PathBuf,
    pub format: Option<Kind>,
    /// The basin box and its followers.
    pub p: Option<Grid>,
    pub v: Option<Grid>,
    pub threads: Option<u16>,
    pub follow_periods: u32,
    pub samples: Option<u64>,
    pub seed: u64,
}

/// What the figure is, once the request is checked.
#[derive(Clone, Debug)]
pub enum Mode {
    /// The frequency response of the case, or of a paper figure's panels.
    Response,
    Trace(f64),
    Orbits,
    Map(Axis),
    Basins(f64),
    Stability,
    Waterfall {
        direction: Direction,
        signal: Signal,
        top: f64,
    },
}
