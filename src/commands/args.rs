//! The arguments the subcommands share (which case, how each point is
//! solved, the ω grid, units and formats) and their value parsers.

use crate::error::BadValue;
use clap::{Args, ValueEnum};
use hypoid_core::names::Named;
use hypoid_core::preset;
use hypoid_core::spectrum::Signal;
use hypoid_core::waterfall::MAX_ORDER;
use hypoid_core::{DownStart, Method, Settle, SweepSettings};

/// Which case to solve.
#[derive(Args, Debug, Clone)]
pub struct CaseArgs {
    /// Embedded preset name (see `hypoid presets`) or path to a RON file.
    #[arg(long, short = 'p', default_value = preset::DEFAULT)]
    pub preset: String,
    /// Override a parameter, e.g. `--set rk=0.5 --set model=ltv` (angles in units of π).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
}

/// How each point is solved.
#[derive(Args, Debug, Clone)]
pub struct SolveArgs {
    /// Settling: `auto` (until the stroboscopic map converges) or a number of periods.
    #[arg(long, default_value = "auto", value_parser = parse_settle, allow_hyphen_values = true)]
    pub settle: Settle,
    /// Periods the first point of a sweep settles (at least), in both modes.
    #[arg(long, default_value_t = SweepSettings::default().settle_first, value_parser = clap::value_parser!(u32).range(0..), allow_hyphen_values = true)]
    pub settle_first: u32,
    /// Convergence tolerance of the stroboscopic map in auto mode.
    #[arg(long, default_value_t = SweepSettings::default().settle_tol, allow_hyphen_values = true)]
    pub settle_tol: f64,
    /// Cap on settling periods per point in auto mode.
    #[arg(long, default_value_t = SweepSettings::default().max_periods, value_parser = clap::value_parser!(u32).range(0..), allow_hyphen_values = true)]
    pub max_periods: u32,
    /// Periods a point shoots (--method shoot) before one that found no
    /// periodic orbit is examined for chaos (Lyapunov exponent, 0–1 test).
    #[arg(long, default_value_t = SweepSettings::default().shoot_max_periods, value_parser = clap::value_parser!(u32).range(0..), allow_hyphen_values = true)]
    pub shoot_max_periods: u32,
    /// Periods more that a point without a period, not clearly chaotic,
    /// marches on (trying Newton) before it is `unsettled` or `quasi_periodic`.
    #[arg(long, default_value_t = SweepSettings::default().transient_max_periods, value_parser = clap::value_parser!(u32).range(0..), allow_hyphen_values = true)]
    pub transient_max_periods: u32,
    /// Periods measured, 1 to 10000 (rounded up to a multiple of the detected period).
    #[arg(long, default_value_t = SweepSettings::default().measure, value_parser = clap::value_parser!(u32).range(1..=10_000), allow_hyphen_values = true)]
    pub measure: u32,
    /// How each point reaches its steady state: `shoot` (Newton on the period
    /// map, checked against marching; reports Floquet stability) or `march`
    /// (time-marching only). `--settle N` always marches.
    #[arg(long, default_value = "shoot", value_parser = named::<Method>)]
    pub method: Method,
    /// Most right-hand-side evaluations per point (about a second of work);
    /// a point that needs more is flagged `over_budget` in `status`.
    #[arg(long, default_value_t = SweepSettings::default().max_evals, value_parser = at_least::<1>, allow_hyphen_values = true)]
    pub max_evals: u64,
    /// Where the down sweep starts: `rest` (at the static deflection at the
    /// top ω, as the up sweep starts at the bottom; both run at once) or
    /// `up-end` (from the up sweep's end state, as a run-down test continues
    /// a run-up; the down sweep waits for the up one).
    #[arg(long, default_value = "rest", value_parser = down_start)]
    pub down_start: DownStart,
    /// Relative and absolute local error tolerance of the integrator
    /// (1e-14 to 1e-3).
    #[arg(long, default_value_t = SweepSettings::default().tol.rtol, allow_hyphen_values = true)]
    pub rtol: f64,
}

/// A whole number of at least `LO`: a negative one is refused in words
/// (clap's own u64 parser says "invalid digit").
pub fn at_least<const LO: u64>(s: &str) -> Result<u64, BadValue> {
    match s.trim().parse::<i128>() {
        Ok(v) if (i128::from(LO)..=i128::from(u64::MAX)).contains(&v) => Ok(v as u64),
        Ok(v) => Err(BadValue(format!("{v} is not in {LO}..={}", u64::MAX))),
        Err(e) => Err(BadValue(format!("`{s}` is not a whole number: {e}"))),
    }
}

/// A core enum from its serde name (`shoot`, `up`), listing the names when wrong.
pub fn named<T: Named>(s: &str) -> Result<T, BadValue> {
    T::parse(s).ok_or_else(|| BadValue(format!("expected {}", T::choices())))
}

/// `--down-start`'s value: `rest` or `up-end` (the serde name with `-`).
pub fn down_start(s: &str) -> Result<DownStart, BadValue> {
    DownStart::from_flag(s)
        .ok_or_else(|| BadValue(format!("expected {}", DownStart::flag_choices())))
}

fn parse_settle(s: &str) -> Result<Settle, BadValue> {
    Settle::parse(s)
        .ok_or_else(|| BadValue(format!("`{s}` is neither `auto` nor a number of periods")))
}

#[derive(Args, Debug, Clone)]
pub struct GridArgs {
    /// Lowest ω of the grid (default: the preset's).
    #[arg(long, allow_hyphen_values = true)]
    pub from: Option<f64>,
    /// Highest ω of the grid (default: the preset's).
    #[arg(long, allow_hyphen_values = true)]
    pub to: Option<f64>,
    /// Grid step in ω (default: the preset's).
    #[arg(long, allow_hyphen_values = true)]
    pub step: Option<f64>,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Which {
    Up,
    Down,
    Both,
}

impl Which {
    /// The directions, up first.
    pub fn directions(self) -> &'static [hypoid_core::Direction] {
        use hypoid_core::Direction::{Down, Up};
        match self {
            Which::Up => &[Up],
            Which::Down => &[Down],
            Which::Both => &[Up, Down],
        }
    }
}

/// Which units the output is in.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Units {
    /// The dimensionless model's only.
    Model,
    /// Also SI: rpm, Hz, N, µm, s.
    Si,
}

/// Which signal's spectrum (`waterfall`, `figure --waterfall`).
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum SignalArg {
    /// The dynamic mesh force F.
    F,
    /// The relative displacement p (the dynamic transmission error).
    P,
}

impl SignalArg {
    pub fn signal(self) -> Signal {
        match self {
            SignalArg::F => Signal::Force,
            SignalArg::P => Signal::Displacement,
        }
    }
}

/// A flag's value as it is written (`up`, `f`).
pub fn flag_value<T: ValueEnum>(v: &T) -> String {
    v.to_possible_value()
        .map_or_else(String::new, |p| p.get_name().to_string())
}

/// `--orders`'s value: the top order of the mesh frequency, 1 to [`MAX_ORDER`].
pub fn top_order(s: &str) -> Result<f64, BadValue> {
    s.trim()
        .parse::<f64>()
        .ok()
        .filter(|v| (1.0..=MAX_ORDER).contains(v))
        .ok_or_else(|| {
            BadValue(format!(
                "`{s}`: the top order must be from 1 to {MAX_ORDER}"
            ))
        })
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Csv,
    Json,
    Table,
}
