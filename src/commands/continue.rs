//! `hypoid continue`: every branch of periodic orbits through a parameter
//! range, stable or not, with its events.

use super::continuation::{
    BUDGET_HELP, Given, check, check_param, check_range, max_step, over_budget, param, progress,
};
use super::{CaseArgs, Format, Run, Units, at_least, csv_with, emit, load_case, scales};
use crate::error::CliError;
use clap::Args;
use hypoid_core::names::Named;
use hypoid_core::{
    Branch, ContParam, ContinuationSettings, Family, Grid, MAX_BRANCH_POINTS, MAX_EVALS,
    SweepSettings, Tolerances, branches, branches_complete, export, short,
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
    let bad = |m: String| Err(CliError::Input(m));
    // options this mode would drop
    if cmd.param == ContParam::Omega && cmd.omega.is_some() {
        return bad(
            "--omega: with --param omega, ω is the parameter (its range is --from/--to); --omega fixes ω for --param NAME".into(),
        );
    }
    if cmd.param != ContParam::Omega && cmd.ends_only {
        return bad(format!(
            "--ends-only: with --param {} the branches start only from the range's ends already; it applies to --param omega",
            cmd.param.name()
        ));
    }
    let (from, to) = match (cmd.param, cmd.from, cmd.to) {
        (ContParam::Omega, f, t) => (f.unwrap_or(preset.grid.from), t.unwrap_or(preset.grid.to)),
        (_, Some(f), Some(t)) => (f, t),
        (p, _, _) => return bad(format!("--param {}: give --from and --to", p.name())),
    };
    if !(from.is_finite() && to.is_finite() && from < to) {
        return bad(format!(
            "--from {} --to {}: need from < to",
            short(from),
            short(to)
        ));
    }
    if cmd.param == ContParam::Omega && from <= 0.0 {
        return bad(format!("--from {}: ω must be > 0", short(from)));
    }
    // the whole range must be valid for the parameter
    if let ContParam::Param(id) = cmd.param {
        check_param(&preset, id)?;
        check_range(&preset.params, id, (from, to))?;
    }
    let omega = cmd.omega.unwrap_or(1.0);
    if !(omega.is_finite() && omega > 0.0) {
        return bad(format!("--omega {}: must be > 0", short(omega)));
    }
    let tol = Tolerances {
        rtol: cmd.rtol,
        atol: cmd.rtol,
    };
    let step = max_step(cmd.max_step, (from, to));
    let s = ContinuationSettings {
        from,
        to,
        max_step: step,
        initial_step: step.min(ContinuationSettings::default().initial_step),
        max_points: cmd.max_points as usize,
        tol,
        max_evals: cmd.max_evals,
        ..ContinuationSettings::default()
    };
    let given = Given {
        max_step: step,
        max_points: Some(cmd.max_points),
        rtol: Some(cmd.rtol),
        max_evals: cmd.max_evals,
    };
    check(&s, &given)?;
    let sweep = SweepSettings {
        tol,
        grid: Grid {
            from,
            to,
            step: preset.grid.step,
        },
        ..SweepSettings::default()
    };
    let units = scales(&preset, cmd.units)?;
    let mut meta = export::Meta::new(&cmd.case.preset, &preset.title, &preset.params, &sweep);
    meta.extra = Some(serde_json::json!({
        "param": cmd.param.name(), "from": from, "to": to, "omega": omega,
        "max_step": step, "max_points": cmd.max_points, "ends_only": cmd.ends_only,
        "max_evals": cmd.max_evals,
    }));
    let bar = progress("continue: the sweeps");
    let from_sweeps = cmd.param == ContParam::Omega && !cmd.ends_only;
    let tick = || {
        bar.set_prefix("continue");
        bar.inc(1);
        false
    };
    let family = Family {
        params: &preset.params,
        param: cmd.param,
        omega,
        settings: s,
    };
    let (found, work) = if from_sweeps {
        branches_complete(&family, &sweep, &tick)
    } else {
        branches(&family, &sweep, &[], &tick)
    };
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
        emit(&cmd.events, &export::events_csv(cmd.param, omega, &found))?;
    }
    if let Some(e) = over_budget(&work, &s) {
        return Err(e);
    }
    if found.iter().all(|b| b.points.is_empty()) {
        let ends = format!("{} = {} and {}", cmd.param.name(), short(from), short(to));
        return Err(CliError::Other(if found.is_empty() {
            format!(
                "no periodic start found: the steady states at {ends} (each from rest) are not periodic orbits{}; nothing to continue",
                if from_sweeps {
                    ", nor is any point of the up and down sweeps"
                } else {
                    ""
                }
            )
        } else {
            format!(
                "no periodic start found: none of the {} orbit(s) found at {ends} could be corrected onto a branch; nothing to continue",
                found.len()
            )
        }));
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
