//! The headless command line: argument types and the subcommands that drive
//! the core for batch work and scripts. No numerics of its own.

use clap::{Args, ValueEnum};
use hypoid_core::Params;
use hypoid_core::export;
use hypoid_core::names::Named;
use hypoid_core::preset::{self, Preset};
use hypoid_core::{
    self as core, Direction, Method, Metric, Settle, Status, SweepPoint, SweepSettings, Tolerances,
    Violation,
};
use std::path::PathBuf;

/// An error and the exit code it maps to.
#[derive(Debug)]
pub enum CliError {
    /// Bad input: exit code 2.
    Input(String),
    /// Anything else: exit code 1.
    Other(String),
}

impl CliError {
    pub fn code(&self) -> i32 {
        match self {
            CliError::Input(_) => 2,
            CliError::Other(_) => 1,
        }
    }
    pub fn message(&self) -> &str {
        match self {
            CliError::Input(m) | CliError::Other(m) => m,
        }
    }
}

type Result<T> = std::result::Result<T, CliError>;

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
    /// Cap on periods per point with --method shoot where no periodic orbit
    /// was found (chaotic bands).
    #[arg(long, default_value_t = SweepSettings::default().shoot_max_periods, value_parser = clap::value_parser!(u32).range(0..), allow_hyphen_values = true)]
    pub shoot_max_periods: u32,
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
    /// Relative and absolute local error tolerance of the integrator
    /// (1e-14 to 1e-3).
    #[arg(long, default_value_t = SweepSettings::default().tol.rtol, allow_hyphen_values = true)]
    pub rtol: f64,
}

/// A whole number of at least `LO`: a negative one is refused in words
/// (clap's own u64 parser says "invalid digit").
pub fn at_least<const LO: u64>(s: &str) -> std::result::Result<u64, String> {
    match s.trim().parse::<i128>() {
        Ok(v) if (LO as i128..=u64::MAX as i128).contains(&v) => Ok(v as u64),
        Ok(v) => Err(format!("{v} is not in {LO}..={}", u64::MAX)),
        Err(e) => Err(format!("`{s}` is not a whole number: {e}")),
    }
}

/// A core enum from its serde name (`shoot`, `up`), listing the names when wrong.
pub fn named<T: Named>(s: &str) -> std::result::Result<T, String> {
    T::parse(s).ok_or_else(|| format!("expected {}", T::choices()))
}

fn parse_settle(s: &str) -> std::result::Result<Settle, String> {
    if s == "auto" {
        return Ok(Settle::Auto);
    }
    s.parse::<u32>()
        .map(Settle::Fixed)
        .map_err(|_| format!("`{s}` is neither `auto` nor a number of periods"))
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

/// Which units the output is in.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Units {
    /// The dimensionless model's only.
    Model,
    /// Also SI: rpm, Hz, N, µm, s.
    Si,
}

/// The scales `--units si` asks for: from the preset's gear section.
pub fn scales(preset: &Preset, units: Units) -> Result<Option<hypoid_core::units::Scales>> {
    match (units, &preset.gear) {
        (Units::Model, _) => Ok(None),
        (Units::Si, Some(g)) => Ok(Some(g.scales())),
        (Units::Si, None) => Err(CliError::Input(
            "--units si: the preset has no gear section (the pair's inertias, radii, stiffnesses, backlash, torque; see `hypoid presets show automotive-light`)".into(),
        )),
    }
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Csv,
    Json,
    Table,
}

/// The columns of `sweep`'s CSV and JSON, from the metric registry.
fn columns_help() -> String {
    let mut out =
        String::from("Columns: omega, direction, then the metrics of each steady state\n");
    for m in Metric::ALL {
        out += &format!("  {:<8} {} [{}]\n", m.name(), m.description(), m.unit());
    }
    out += "then impact, periods, period, rhs_evals, status, solved_by, newton_iterations,\n\
            max_multiplier, stable. Units: F in k·b (mean mesh stiffness × backlash\n\
            half-width), p in b.";
    out
}

#[derive(Args, Debug)]
#[command(after_long_help = columns_help())]
pub struct SweepCmd {
    #[command(flatten)]
    pub case: CaseArgs,
    #[command(flatten)]
    pub grid: GridArgs,
    #[command(flatten)]
    pub solve: SolveArgs,
    /// Sweep direction.
    #[arg(long, value_enum, default_value = "both")]
    pub direction: Which,
    /// Output format: one row per point and direction (csv, json), or both
    /// sweeps side by side (table).
    #[arg(long, short = 'f', value_enum, default_value = "csv")]
    pub format: Format,
    /// CSV: begin with `# key: value` lines saying what made it (program,
    /// preset, every parameter, grid, method, tolerances); JSON always
    /// carries them as `meta`. pandas reads it with `comment="#"`.
    #[arg(long)]
    pub meta: bool,
    /// `si` adds the columns in physical units, each named with its unit
    /// (pinion_rpm, mesh_hz, f_rms_n, p_max_um, …); the preset needs a gear
    /// section (see `hypoid presets show automotive-light`).
    #[arg(long, value_enum, default_value = "model")]
    pub units: Units,
    /// Write the orbit diagram instead: the stroboscopic points p(kT),
    /// v(kT) of every steady state, one row each (its m points for a
    /// period-m orbit, N where no period was found; N ≤ 1000).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=MAX_STROBE as i64), allow_hyphen_values = true)]
    pub strobe: Option<u32>,
    /// Write to this file instead of standard output (`-`: standard output);
    /// a regular file is replaced atomically, a device written in place.
    #[arg(long, short = 'o')]
    pub output: Option<PathBuf>,
}

/// CSV text, after the `# key: value` lines of `meta` when asked.
pub fn csv_with(meta: &export::Meta, on: bool, csv: String) -> String {
    if on { meta.csv_lines() + &csv } else { csv }
}

/// The preset with `--set` overrides applied, validated.
pub fn load_case(case: &CaseArgs) -> Result<(String, Preset)> {
    let loaded =
        Preset::load_with_warnings(&case.preset).map_err(|e| CliError::Input(e.to_string()))?;
    for w in &loaded.warnings {
        crate::out::stderr(&format!("warning: {w}"));
    }
    let (name, mut preset) = (loaded.name, loaded.preset);
    let mut given = Vec::new();
    for kv in &case.set {
        let id = preset
            .params
            .assign(kv)
            .map_err(|e| CliError::Input(format!("--set {kv}: {e}")))?;
        if let Some(id) = id {
            derived_here(&preset, id).map_err(|e| CliError::Input(format!("--set {kv}: {e}")))?;
        }
        given.extend(id);
    }
    preset
        .params
        .validate()
        .map_err(|e| CliError::Input(format!("invalid parameters: {}", Violation::joined(&e))))?;
    // (after every --set: a later `model=` decides)
    let model = preset.params.model;
    for id in given.iter().filter(|id| !id.used_by(model)) {
        crate::out::stderr(&format!(
            "warning: --set {}: the {} model ignores this parameter",
            id.name(),
            model.name()
        ));
    }
    Ok((name, preset))
}

/// Refuses a parameter the preset's gear section derives (ζ, η, rk, Tp,
/// ea), naming the gear quantities that decide it, as the explorer and the
/// preset loader do: set on its own it would silently disagree with them.
pub fn derived_here(preset: &Preset, id: core::ParamId) -> std::result::Result<(), String> {
    match hypoid_core::units::derived_by(id.name()).filter(|_| preset.gear.is_some()) {
        Some(by) => Err(format!(
            "{} is derived from the preset's gear section: change {by} there instead",
            id.name()
        )),
        None => Ok(()),
    }
}

/// Violations as one bad-input error, each after the flag and value that
/// gave it (`--rtol 0: integration tolerance …`) where `flag` knows one.
pub fn refused(errs: &[Violation], flag: impl Fn(&str) -> Option<String>) -> CliError {
    let parts: Vec<String> = errs
        .iter()
        .map(|v| match v.fields.iter().find_map(|f| flag(f)) {
            Some(given) => format!("{given}: {}", v.message),
            None => v.message.clone(),
        })
        .collect();
    CliError::Input(parts.join("; "))
}

pub fn settings(preset: &Preset, grid: &GridArgs, solve: &SolveArgs) -> Result<SweepSettings> {
    let mut g = preset.grid;
    g.from = grid.from.unwrap_or(g.from);
    g.to = grid.to.unwrap_or(g.to);
    g.step = grid.step.unwrap_or(g.step);
    let s = SweepSettings {
        grid: g,
        settle: solve.settle,
        settle_first: solve.settle_first,
        settle_tol: solve.settle_tol,
        max_periods: solve.max_periods,
        shoot_max_periods: solve.shoot_max_periods,
        measure: solve.measure,
        method: solve.method,
        max_evals: solve.max_evals,
        tol: Tolerances {
            rtol: solve.rtol,
            atol: solve.rtol,
        },
        ..SweepSettings::default()
    };
    let given = |flag: &str, v: Option<f64>| v.map(|v| format!("{flag} {}", core::short(v)));
    s.validate().map_err(|e| {
        let e = refused(&e, |field| match field {
            "from" => given("--from", grid.from),
            "to" => given("--to", grid.to),
            "step" => given("--step", grid.step),
            "settle_tol" => given("--settle-tol", Some(solve.settle_tol)),
            "rtol" => given("--rtol", Some(solve.rtol)),
            _ => None,
        });
        CliError::Input(format!("invalid settings: {}", e.message()))
    })?;
    Ok(s)
}

/// Writes the output to `-o FILE` (`-` is standard output) or to standard
/// output; a file only ever whole (see `export::atomic_write`).
pub fn emit(output: &Option<PathBuf>, text: &str) -> Result<()> {
    crate::out::emit_with(output, |w| w.write_all(text.as_bytes()))
}

pub use crate::out::emit_with;

pub fn solve_sweeps(params: &Params, s: &SweepSettings, which: Which) -> Vec<SweepPoint> {
    match which {
        Which::Up => core::collect(params, s, Direction::Up),
        Which::Down => core::collect(params, s, Direction::Down),
        Which::Both => {
            let (mut up, down) = core::collect_both(params, s);
            up.extend(down);
            up
        }
    }
}

/// Most strobe points per steady state.
const MAX_STROBE: u32 = 1000;

pub fn run_sweep(cmd: &SweepCmd) -> Result<()> {
    let (_, preset) = load_case(&cmd.case)?;
    let s = settings(&preset, &cmd.grid, &cmd.solve)?;
    let meta = export::Meta::new(&cmd.case.preset, &preset.title, &preset.params, &s);
    let units = scales(&preset, cmd.units)?;
    if cmd.strobe.is_some() && cmd.format == Format::Table {
        return Err(CliError::Input(
            "--strobe writes csv or json, not a table".into(),
        ));
    }
    let points = solve_sweeps(&preset.params, &s, cmd.direction);
    if let Some(n) = cmd.strobe.map(|n| n as usize) {
        let rows: Vec<export::StrobeRow> = points
            .iter()
            .flat_map(|p| {
                let xs = core::strobe(&preset.params, &s, p, n).unwrap_or_default();
                xs.into_iter().enumerate().map(|(k, x)| export::StrobeRow {
                    omega: p.omega,
                    direction: p.direction,
                    k,
                    p: x[0],
                    v: x[1],
                })
            })
            .collect();
        let text = match cmd.format {
            Format::Json => export::strobe_json(&rows, &meta),
            _ => csv_with(&meta, cmd.meta, export::strobe_csv(&rows)),
        };
        return emit(&cmd.output, &text);
    }
    let text = match cmd.format {
        Format::Csv => csv_with(&meta, cmd.meta, export::csv_units(&points, units.as_ref())),
        Format::Json => export::json(&points, &meta, units.as_ref()),
        Format::Table => export::table(&points),
    };
    emit(&cmd.output, &text)?;
    let failed = points.iter().filter(|p| p.status != Status::Ok).count();
    if failed > 0 {
        crate::out::stderr(&format!(
            "warning: {failed} point(s) failed to solve (status column); the sweep restarted from rest after each"
        ));
    }
    Ok(())
}

pub fn run_presets(show: Option<&str>) -> Result<()> {
    match show {
        Some(name) => {
            let (_, p) = Preset::load(name).map_err(|e| CliError::Input(e.to_string()))?;
            match preset::embedded().iter().find(|(n, _)| *n == name) {
                Some((_, text)) => emit(&None, text),
                None => emit(&None, &p.to_ron()),
            }
        }
        None => {
            let mut out = String::new();
            let width = preset::embedded()
                .iter()
                .map(|(n, _)| n.len())
                .max()
                .unwrap_or(0);
            for (name, text) in preset::embedded() {
                let title = Preset::parse(text, name)
                    .map(|p| p.title)
                    .unwrap_or_default();
                out += &format!("{name:<width$}  {title}\n");
            }
            emit(&None, &out)
        }
    }
}
