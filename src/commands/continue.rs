//! `hypoid continue`: every branch of periodic orbits through a parameter
//! range, stable or not, with its events.

use super::continuation::{BUDGET_HELP, flag, param, progress, warn};
use super::{CaseArgs, Format, Run, Units, at_least, csv_with, emit, load_case, scales};
use crate::error::CliError;
use clap::Args;
use hypoid_core::names::Named;
use hypoid_core::request::ContinueRequest;
use hypoid_core::{
    Branch, ContParam, ContinuationSettings, MAX_BRANCH_POINTS, MAX_EVALS, Tolerances, export,
};
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct ContinueCmd {
    #[command(flatten)]
    pub case: CaseArgs,
    /// The parameter to continue in: omega (ω) or a model parameter (rk, tp, k1a, …).
    #[arg(long, default_value = "omega", value_parser = param)]
    pub param: ContParam,
    /// Start of the range (default for omega: the preset's grid).
    #[arg(long, allow_hyphen_values = true)]
    pub from: Option<f64>,
    /// End of the range (default for omega: the preset's grid).
    #[arg(long, allow_hyphen_values = true)]
    pub to: Option<f64>,
    /// The fixed frequency when continuing in a model parameter (default 1;
    /// refused with --param omega, where ω is the parameter).
    #[arg(long, allow_hyphen_values = true)]
    pub omega: Option<f64>,
    /// Largest arclength step in (p, v, parameter), at least a millionth of
    /// the range [default: 0.5, or a millionth of the range where more].
    #[arg(long, allow_hyphen_values = true)]
    pub max_step: Option<f64>,
    /// Start only from the steady states at the range's ends, not also from
    /// every periodic point of the up and down sweeps (which find the
    /// isolated branches; omega only).
    #[arg(long)]
    pub ends_only: bool,
    /// Most points per branch, 2 to 100000 (a branch traced both ways from a
    /// sweep's point counts both halves).
    #[arg(long, default_value_t = ContinuationSettings::default().max_points as u32, value_parser = clap::value_parser!(u32).range(2..=MAX_BRANCH_POINTS as i64), allow_hyphen_values = true)]
    pub max_points: u32,
    /// Relative and absolute local error tolerance of the integrator
    /// (1e-14 to 1e-3).
    #[arg(long, default_value_t = Tolerances::default().rtol, allow_hyphen_values = true)]
    pub rtol: f64,
    #[arg(long, default_value_t = MAX_EVALS, value_parser = at_least::<1>, allow_hyphen_values = true, help = BUDGET_HELP)]
    pub max_evals: u64,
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
    /// One row per branch point and one per event, at the event's own
    /// orbit between the two points it lies between (csv, json), or
    /// aligned columns (table).
    /// Nothing to continue (no periodic orbit to start from) writes the
    /// header (csv) or no points (json), says why, and exits 1.
    #[arg(long, short = 'f', value_enum, default_value = "csv")]
    pub format: Format,
    /// Write to this file instead of standard output (`-`: standard output);
    /// a regular file is replaced atomically, a device written in place.
    #[arg(long, short = 'o')]
    pub output: Option<PathBuf>,
    /// Also write the events to this CSV file (`-`: standard output), one
    /// row each: branch,kind,omega,multiplier_re,multiplier_im,p_min,
    /// stable_before,stable_after, with the parameter's column after omega
    /// when it is not ω (omega is then the fixed frequency). The multiplier
    /// is the one that crossed; stable_before/after: the branch's points on
    /// either side.
    #[arg(long, value_name = "FILE")]
    pub events: Option<PathBuf>,
}

impl Run for ContinueCmd {
    fn run(&self) -> Result<(), CliError> {
        run_continue(self)
    }
}

fn run_continue(cmd: &ContinueCmd) -> Result<(), CliError> {
    let (_, preset) = load_case(&cmd.case)?;
    let request = ContinueRequest {
        param: cmd.param,
        from: cmd.from,
        to: cmd.to,
        omega: cmd.omega,
        max_step: cmd.max_step,
        ends_only: cmd.ends_only,
        max_points: cmd.max_points as usize,
        rtol: cmd.rtol,
        max_evals: cmd.max_evals,
    };
    let run = request
        .resolve(&preset, &mut warn)
        .map_err(|e| CliError::Input(e.words(&flag)))?;
    let units = scales(&preset, cmd.units)?;
    let mut meta = export::Meta::new(&cmd.case.preset, &preset.title, &preset.params, &run.sweep);
    meta.extra = Some(run.extra());
    let bar = progress("continue: the sweeps");
    let tick = || {
        bar.set_prefix("continue");
        bar.inc(1);
        false
    };
    let (found, work) = run.run(&preset.params, &tick);
    bar.finish_and_clear();
    for (i, b) in found.iter().enumerate() {
        crate::out::stderr(&summary(i, b, cmd.param));
    }
    let text = match cmd.format {
        Format::Csv => csv_with(
            &meta,
            cmd.meta,
            export::branches_csv(cmd.param, &found, units.as_ref()),
        ),
        Format::Json => export::branches_json(&found, &meta, units.as_ref()),
        Format::Table => export::branches_table(&found),
    };
    emit(&cmd.output, &text)?;
    if cmd.events.is_some() {
        emit(
            &cmd.events,
            &export::events_csv(cmd.param, run.omega, &found),
        )?;
    }
    if let Some(e) = run.over_budget(&work, "--max-evals") {
        return Err(CliError::Other(e));
    }
    if let Some(e) = run.nothing(&found) {
        return Err(CliError::Other(e));
    }
    Ok(())
}

/// A branch on standard error: its points, why it ended, its events.
fn summary(i: usize, b: &Branch, param: ContParam) -> String {
    let events: Vec<String> = b
        .events
        .iter()
        .map(|e| format!("{} at {} = {:.6}", e.event.name(), param.name(), e.mu))
        .collect();
    format!(
        "branch {i}: {} points, ended: {}; {}",
        b.points.len(),
        b.end.name(),
        if events.is_empty() {
            "no events".into()
        } else {
            events.join(", ")
        }
    )
}
