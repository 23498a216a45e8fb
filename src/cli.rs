//! The headless command line: argument types and the subcommands that drive
//! the core for batch work and scripts. No numerics of its own.

use crate::export;
use crate::model::Params;
use crate::preset::{self, Preset};
use crate::sweep::{self, Direction, Settle, SweepPoint, SweepSettings};
use clap::{Args, ValueEnum};
use std::path::PathBuf;
use std::time::Instant;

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
    #[arg(long, default_value = "auto", value_parser = parse_settle)]
    pub settle: Settle,
    /// Periods the first point of a sweep settles (at least), in both modes.
    #[arg(long, default_value_t = SweepSettings::default().settle_first)]
    pub settle_first: u32,
    /// Convergence tolerance of the stroboscopic map in auto mode.
    #[arg(long, default_value_t = SweepSettings::default().settle_tol)]
    pub settle_tol: f64,
    /// Cap on settling periods per point in auto mode.
    #[arg(long, default_value_t = SweepSettings::default().max_periods)]
    pub max_periods: u32,
    /// Cap on periods per point with --method shoot where no periodic orbit
    /// was found (chaotic bands).
    #[arg(long, default_value_t = SweepSettings::default().shoot_max_periods)]
    pub shoot_max_periods: u32,
    /// Periods measured (rounded up to a multiple of the detected period).
    #[arg(long, default_value_t = SweepSettings::default().measure)]
    pub measure: u32,
    /// How each point reaches its steady state: `shoot` (Newton on the period
    /// map, checked against marching; reports Floquet stability) or `march`
    /// (time-marching only). `--settle N` always marches.
    #[arg(long, value_enum, default_value = "shoot")]
    pub method: MethodArg,
    /// Relative and absolute local error tolerance of the integrator.
    #[arg(long, default_value_t = SweepSettings::default().tol.rtol)]
    pub rtol: f64,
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
    #[arg(long)]
    pub from: Option<f64>,
    /// Highest ω of the grid (default: the preset's).
    #[arg(long)]
    pub to: Option<f64>,
    /// Grid step in ω (default: the preset's).
    #[arg(long)]
    pub step: Option<f64>,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum MethodArg {
    March,
    Shoot,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Which {
    Up,
    Down,
    Both,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Csv,
    Json,
    Table,
}

#[derive(Args, Debug)]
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
    /// Write to this file (atomically) instead of standard output.
    #[arg(long, short = 'o')]
    pub output: Option<PathBuf>,
}

#[derive(Args, Debug)]
pub struct TraceCmd {
    #[command(flatten)]
    pub case: CaseArgs,
    #[command(flatten)]
    pub solve: SolveArgs,
    /// Excitation frequency ω (dimensionless).
    #[arg(long)]
    pub omega: f64,
    /// Periods to record after settling.
    #[arg(long, default_value_t = 3)]
    pub periods: u32,
    /// Samples per period (switching points are added).
    #[arg(long, default_value_t = 200)]
    pub samples: usize,
    /// Reach ω along a sweep (`up` from the grid's lowest ω, `down` from its
    /// highest) instead of settling from rest: picks a branch where the
    /// response is multi-valued.
    #[arg(long, value_enum)]
    pub branch: Option<Branch>,
    #[command(flatten)]
    pub grid: GridArgs,
    /// Output format.
    #[arg(long, short = 'f', value_enum, default_value = "csv")]
    pub format: TraceFormat,
    /// Write to this file (atomically) instead of standard output.
    #[arg(long, short = 'o')]
    pub output: Option<PathBuf>,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Branch {
    Up,
    Down,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum TraceFormat {
    Csv,
    Json,
}

#[derive(Args, Debug)]
pub struct BenchCmd {
    #[command(flatten)]
    pub case: CaseArgs,
    #[command(flatten)]
    pub solve: SolveArgs,
    #[command(flatten)]
    pub grid: GridArgs,
    /// Runs to time; the fastest is reported.
    #[arg(long, default_value_t = 5)]
    pub repeat: u32,
    /// Also solve at a 100× tighter tolerance and report the F RMS deviation
    /// where the up and down sweeps agree.
    #[arg(long)]
    pub check: bool,
    /// Also time the explorer's path: a parameter change submitted to the
    /// background worker until its first point arrives, and until the whole
    /// curve has (as when a key is pressed).
    #[arg(long)]
    pub latency: bool,
}

/// The preset with `--set` overrides applied, validated.
pub fn load_case(case: &CaseArgs) -> Result<(String, Preset)> {
    let (name, mut preset) =
        Preset::load(&case.preset).map_err(|e| CliError::Input(e.to_string()))?;
    for kv in &case.set {
        let (k, v) = kv
            .split_once('=')
            .ok_or_else(|| CliError::Input(format!("--set {kv}: expected KEY=VALUE")))?;
        preset
            .params
            .set_text(k.trim(), v)
            .map_err(|e| CliError::Input(format!("--set {kv}: {e}")))?;
    }
    preset
        .params
        .validate()
        .map_err(|e| CliError::Input(format!("invalid parameters: {}", e.join("; "))))?;
    Ok((name, preset))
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
        method: match solve.method {
            MethodArg::March => sweep::Method::March,
            MethodArg::Shoot => sweep::Method::Shoot,
        },
        tol: crate::integrate::Tolerances {
            rtol: solve.rtol,
            atol: solve.rtol,
        },
        ..SweepSettings::default()
    };
    s.validate()
        .map_err(|e| CliError::Input(format!("invalid settings: {}", e.join("; "))))?;
    Ok(s)
}

fn emit(output: &Option<PathBuf>, text: &str) -> Result<()> {
    match output {
        Some(path) => export::atomic_write(path, text.as_bytes())
            .map_err(|e| CliError::Other(format!("cannot write {}: {e}", path.display()))),
        None => {
            use std::io::Write;
            let mut out = std::io::stdout().lock();
            match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
                // a closed pipe (`| head`) is not an error worth a message
                Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(CliError::Other(
                    format!("cannot write to standard output: {e}"),
                )),
                _ => Ok(()),
            }
        }
    }
}

fn solve_sweeps(params: &Params, s: &SweepSettings, which: Which) -> Vec<SweepPoint> {
    match which {
        Which::Up => sweep::collect(params, s, Direction::Up),
        Which::Down => sweep::collect(params, s, Direction::Down),
        Which::Both => {
            let (mut up, down) = sweep::collect_both(params, s);
            up.extend(down);
            up
        }
    }
}

pub fn run_sweep(cmd: &SweepCmd) -> Result<()> {
    let (_, preset) = load_case(&cmd.case)?;
    let s = settings(&preset, &cmd.grid, &cmd.solve)?;
    let points = solve_sweeps(&preset.params, &s, cmd.direction);
    let text = match cmd.format {
        Format::Csv => export::csv(&points),
        Format::Json => export::json(&points),
        Format::Table => export::table(&points),
    };
    emit(&cmd.output, &text)?;
    let failed = points
        .iter()
        .filter(|p| p.status != sweep::Status::Ok)
        .count();
    if failed > 0 {
        eprintln!(
            "warning: {failed} point(s) failed to solve (status column); the sweep restarted from rest after each"
        );
    }
    Ok(())
}

pub fn run_trace(cmd: &TraceCmd) -> Result<()> {
    let (_, preset) = load_case(&cmd.case)?;
    if !(cmd.omega.is_finite() && cmd.omega > 0.0) {
        return Err(CliError::Input(format!(
            "--omega {}: must be > 0",
            cmd.omega
        )));
    }
    let mut s = settings(&preset, &cmd.grid, &cmd.solve)?;
    let start = match cmd.branch {
        None => None,
        Some(b) => {
            let dir = if b == Branch::Up {
                Direction::Up
            } else {
                Direction::Down
            };
            // sweep the grid part that leads to ω, then continue from its end
            let g = &mut s.grid;
            match dir {
                Direction::Up => g.to = cmd.omega,
                Direction::Down => g.from = cmd.omega,
            }
            if g.from >= g.to {
                return Err(CliError::Input(format!(
                    "--omega {} lies outside the grid for --branch {}",
                    cmd.omega,
                    dir.name()
                )));
            }
            let pts = sweep::collect(&preset.params, &s, dir);
            let last = pts.last().filter(|p| p.status == sweep::Status::Ok);
            last.map(|p| p.end)
        }
    };
    let (point, tr) = sweep::trace::trace(
        &preset.params,
        &s,
        cmd.omega,
        start,
        cmd.periods,
        cmd.samples,
    )
    .map_err(|st| {
        CliError::Other(format!(
            "ω = {}: the solution failed ({})",
            cmd.omega,
            st.name()
        ))
    })?;
    eprintln!(
        "ω = {}: impact {}, period {}, F rms {:.6}, p min {:.6}",
        cmd.omega,
        point.impact.name(),
        point
            .period
            .map(|m| m.to_string())
            .unwrap_or_else(|| "none found".into()),
        point.metrics.f_rms,
        point.metrics.p_min
    );
    let text = match cmd.format {
        TraceFormat::Csv => export::trace_csv(&tr),
        TraceFormat::Json => export::trace_json(&tr),
    };
    emit(&cmd.output, &text)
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
            for (name, text) in preset::embedded() {
                let title = Preset::parse(text, name)
                    .map(|p| p.title)
                    .unwrap_or_default();
                out += &format!("{name:<14} {title}\n");
            }
            emit(&None, &out)
        }
    }
}

pub fn run_bench(cmd: &BenchCmd) -> Result<()> {
    let (name, preset) = load_case(&cmd.case)?;
    let s = settings(&preset, &cmd.grid, &cmd.solve)?;
    let mut best = f64::INFINITY;
    let mut points = Vec::new();
    for _ in 0..cmd.repeat.max(1) {
        let t0 = Instant::now();
        points = solve_sweeps(&preset.params, &s, Which::Both);
        best = best.min(t0.elapsed().as_secs_f64());
    }
    let evals: u64 = points.iter().map(|p| p.work.rhs_evals).sum();
    let periods: u64 = points.iter().map(|p| p.periods as u64).sum();
    let failed = points
        .iter()
        .filter(|p| p.status != sweep::Status::Ok)
        .count();
    let unsettled = points.iter().filter(|p| p.period.is_none()).count();
    println!("case          {name} ({})", preset.title);
    println!(
        "grid          ω {}..{} step {}, both directions: {} points",
        s.grid.from,
        s.grid.to,
        s.grid.step,
        points.len()
    );
    println!(
        "wall (best of {}) {:.3} s on 2 threads",
        cmd.repeat.max(1),
        best
    );
    println!(
        "rhs evals     {evals} ({:.0} per point)",
        evals as f64 / points.len() as f64
    );
    println!(
        "periods       {periods} ({:.1} per point)",
        periods as f64 / points.len() as f64
    );
    println!(
        "cpu per eval  {:.1} ns (wall × 2 threads / evals, upper bound)",
        best * 2.0 * 1e9 / evals as f64
    );
    println!("failed points {failed}, no period found {unsettled}");
    if cmd.latency {
        latency(&preset.params, &s, cmd.repeat.max(1));
    }
    if cmd.check {
        let mut tight = s.clone();
        tight.tol.rtol /= 100.0;
        tight.tol.atol /= 100.0;
        tight.settle_tol /= 100.0;
        let reference = solve_sweeps(&preset.params, &tight, Which::Both);
        let (dev, at, compared) = agreement(&points, &reference);
        println!(
            "accuracy      max |ΔF rms|/F rms = {dev:.2e} at ω = {at} over {compared} points where up and down agree (reference: 100× tighter tolerances)"
        );
    }
    Ok(())
}

/// Times jobs through the explorer's worker, each with rk nudged as an arrow
/// key would, from submission to the first point and to the last.
fn latency(params: &Params, s: &SweepSettings, repeat: u32) {
    use crate::worker::{Curve, Report, SweepJob, Worker};
    let worker = Worker::spawn();
    let (mut first, mut whole) = (Vec::new(), Vec::new());
    let n = s.grid.len();
    for g in 1..=u64::from(repeat) {
        let mut p = params.clone();
        p.rk += 0.01 * g as f64;
        let t0 = Instant::now();
        worker.submit(SweepJob {
            generation: g,
            settings: s.clone(),
            curves: vec![(Curve::Main, p)],
        });
        let (mut got_first, mut finished) = (None, 0);
        while finished < 2 {
            match worker.reports().recv() {
                Ok(Report::Point { generation, .. }) if generation == g => {
                    got_first.get_or_insert(t0.elapsed());
                }
                Ok(Report::Finished { generation, .. }) if generation == g => finished += 1,
                Ok(Report::Failed { generation, .. }) if generation == g => finished += 1,
                Ok(_) => {}
                Err(_) => return,
            }
        }
        first.push(got_first.unwrap_or_default().as_secs_f64() * 1e3);
        whole.push(t0.elapsed().as_secs_f64() * 1e3);
    }
    let stats = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        (v[v.len() / 2], v[v.len() - 1])
    };
    let (f_med, f_max) = stats(&mut first);
    let (w_med, w_max) = stats(&mut whole);
    println!(
        "worker        first point {f_med:.2} ms median, {f_max:.2} ms max; whole curve ({n} points × 2) {w_med:.1} ms median, {w_max:.1} ms max, over {repeat} jobs"
    );
}

/// Largest relative F RMS deviation from a reference sweep, over the points
/// where both sweeps of both runs agree (away from the multi-valued regions,
/// where a tolerance change may move a jump by a grid step).
fn agreement(points: &[SweepPoint], reference: &[SweepPoint]) -> (f64, f64, usize) {
    let n = points.len() / 2;
    let (up, down) = points.split_at(n);
    let (rup, rdown) = reference.split_at(n);
    let mut worst = (0.0, f64::NAN, 0);
    for i in 0..n {
        let j = n - 1 - i;
        let (u, d, ru, rd) = (&up[i], &down[j], &rup[i], &rdown[j]);
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(1e-12);
        let agree = rel(u.metrics.f_rms, d.metrics.f_rms) < 1e-4
            && rel(ru.metrics.f_rms, rd.metrics.f_rms) < 1e-4;
        if !agree || u.period != Some(1) {
            continue;
        }
        worst.2 += 1;
        let dev = rel(u.metrics.f_rms, ru.metrics.f_rms);
        if dev > worst.0 {
            worst.0 = dev;
            worst.1 = u.omega;
        }
    }
    worst
}
