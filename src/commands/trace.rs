//! `hypoid trace`: the time history of the steady state at one frequency.

use super::{
    CaseArgs, GridArgs, Run, SolveArgs, Units, emit, emit_with, load_case, named, scales, settings,
};
use crate::error::CliError;
use clap::{Args, ValueEnum};
use hypoid_core::MAX_TRACE_SAMPLES;
use hypoid_core::names::Named;
use hypoid_core::{self as core, Direction, Status, export, short};
use std::cell::Cell;
use std::path::PathBuf;

type Result<T> = std::result::Result<T, CliError>;

#[derive(Args, Debug)]
pub struct TraceCmd {
    #[command(flatten)]
    pub case: CaseArgs,
    #[command(flatten)]
    pub solve: SolveArgs,
    /// Excitation frequency ω (dimensionless).
    #[arg(long, allow_hyphen_values = true)]
    pub omega: f64,
    /// Periods to record after settling (1 to 100000).
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u32).range(1..=100_000), allow_hyphen_values = true)]
    pub periods: u32,
    /// Samples per period, 1 to 100000 (switching points are added); at most
    /// 10 million samples in all.
    #[arg(long, default_value_t = 200, value_parser = clap::value_parser!(u32).range(1..=100_000), allow_hyphen_values = true)]
    pub samples: u32,
    /// Reach ω along a sweep (`up` from the grid's lowest ω, `down` from its
    /// highest) instead of settling from rest: picks a branch where the
    /// response is multi-valued.
    #[arg(long, value_parser = named::<Direction>)]
    pub branch: Option<Direction>,
    #[command(flatten)]
    pub grid: GridArgs,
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
    /// Output format.
    #[arg(long, short = 'f', value_enum, default_value = "csv")]
    pub format: TraceFormat,
    /// Write to this file instead of standard output (`-`: standard output);
    /// a regular file is replaced atomically, a device written in place.
    #[arg(long, short = 'o')]
    pub output: Option<PathBuf>,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum TraceFormat {
    Csv,
    Json,
}

impl Run for TraceCmd {
    fn run(&self) -> Result<()> {
        run_trace(self)
    }
}

fn run_trace(cmd: &TraceCmd) -> Result<()> {
    let (_, preset) = load_case(&cmd.case)?;
    if !(cmd.omega.is_finite() && cmd.omega > 0.0) {
        return Err(CliError::Input(format!(
            "--omega {}: must be > 0",
            short(cmd.omega)
        )));
    }
    let mut s = settings(&preset, &cmd.grid, &cmd.solve)?;
    let units = scales(&preset, cmd.units)?;
    let mut meta = export::Meta::new(&cmd.case.preset, &preset.title, &preset.params, &s);
    meta.extra = Some(serde_json::json!({
        "omega": cmd.omega, "periods": cmd.periods, "samples": cmd.samples,
        "branch": cmd.branch.map(hypoid_core::names::Named::name),
    }));
    // (CSV streams, but JSON holds the samples; the limit bounds both, and
    // a CSV file to about 750 MB)
    let total = u64::from(cmd.periods) * u64::from(cmd.samples);
    if total > MAX_TRACE_SAMPLES {
        return Err(CliError::Input(format!(
            "--periods {} × --samples {} = {total} samples, more than the limit of {MAX_TRACE_SAMPLES}",
            cmd.periods, cmd.samples
        )));
    }
    let start = match cmd.branch {
        None => None,
        Some(dir) => {
            // sweep the grid part that leads to ω, then continue from its end
            let g = &mut s.grid;
            match dir {
                Direction::Up => g.to = cmd.omega,
                Direction::Down => g.from = cmd.omega,
            }
            if g.from >= g.to {
                return Err(CliError::Input(format!(
                    "--omega {} lies outside the grid for --branch {}",
                    short(cmd.omega),
                    dir.name()
                )));
            }
            let pts = core::collect(&preset.params, &s, dir);
            let last = pts.last().filter(|p| p.status == Status::Ok);
            last.map(|p| p.end)
        }
    };
    let shape = (cmd.periods, cmd.samples as usize);
    let failed = |st: Status| {
        CliError::Other(format!(
            "ω = {}: the solution failed ({})",
            short(cmd.omega),
            st.name()
        ))
    };
    let point = match cmd.format {
        TraceFormat::Csv => {
            // streamed: each row written as its sample is made, none held
            let mut solved = None;
            emit_with(&cmd.output, |w| {
                if cmd.meta {
                    w.write_all(meta.csv_lines().as_bytes())?;
                }
                let mut csv = export::TraceCsv::new(w, units);
                let (mut error, stop) = (None, Cell::new(false));
                let r = core::trace_each(
                    &preset.params,
                    &s,
                    cmd.omega,
                    start,
                    shape,
                    &|| stop.get(),
                    &mut |x| {
                        if let Err(e) = csv.row(x) {
                            error.get_or_insert(e);
                            stop.set(true);
                        }
                    },
                );
                if let Some(e) = error {
                    return Err(e);
                }
                solved = Some(r);
                match solved {
                    Some(Ok(_)) => csv.finish(),
                    // (an error: the partial file is not kept)
                    _ => Err(std::io::Error::other("the solution failed")),
                }
            })
            .or_else(|e| match solved {
                Some(Err(_)) => Ok(()),
                _ => Err(e),
            })?;
            match solved {
                Some(r) => r.map_err(failed)?,
                // (standard output closed early: nothing more to say)
                None => return Ok(()),
            }
        }
        TraceFormat::Json => {
            let (point, tr) = core::trace(
                &preset.params,
                &s,
                cmd.omega,
                start,
                cmd.periods,
                cmd.samples as usize,
                &|| false,
            )
            .map_err(failed)?;
            emit(&cmd.output, &export::trace_json(&tr, &meta, units.as_ref()))?;
            point
        }
    };
    crate::out::stderr(&format!(
        "ω = {}: impact {}, period {}, F rms {:.6}, p min {:.6}",
        short(cmd.omega),
        point.impact.name(),
        point
            .period
            .map_or_else(|| "none found".into(), |m| m.to_string()),
        point.metrics.f_rms,
        point.metrics.p_min
    ));
    Ok(())
}
