//! `hypoid sweep`: up and down frequency sweeps, every point's metrics as
//! CSV, JSON or a table, or the orbit diagram (`--strobe`).

use super::{
    CaseArgs, Format, GridArgs, Run, SolveArgs, Units, Which, csv_with, emit, load_case, scales,
    settings, solve_sweeps,
};
use crate::error::CliError;
use clap::Args;
use hypoid_core::{self as core, Metric, Status, export};
use std::path::PathBuf;

/// The columns of `sweep`'s CSV and JSON, from the metric registry.
fn columns_help() -> String {
    let mut out =
        String::from("Columns: omega, direction, then the metrics of each steady state\n");
    for m in Metric::ALL {
        out += &format!("  {:<8} {} [{}]\n", m.name(), m.description(), m.unit());
    }
    out += "then impact, periods, period, rhs_evals, status, solved_by, newton_iterations,\n\
            max_multiplier, stable, kind (periodic, chaotic, quasi_periodic or\n\
            unsettled: a transient over its budget, left out of jumps and bands),\n\
            lyapunov (largest exponent, per unit of time), chaos01 (0–1 test). Units: F in k·b (mean mesh stiffness × backlash\n\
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

/// Most strobe points per steady state.
const MAX_STROBE: u32 = 1000;

impl Run for SweepCmd {
    fn run(&self) -> Result<(), CliError> {
        run_sweep(self)
    }
}

fn run_sweep(cmd: &SweepCmd) -> Result<(), CliError> {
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
