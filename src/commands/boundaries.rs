//! `hypoid boundaries`: the folds, period doublings and grazings of the
//! ω-branches continued in a second parameter.

use super::continuation::{BUDGET_HELP, flag, param, progress, warn};
use super::{CaseArgs, Run, at_least, csv_with, emit, load_case, named};
use crate::error::CliError;
use clap::{Args, ValueEnum};
use hypoid_core::names::Named;
use hypoid_core::request::BoundariesRequest;
use hypoid_core::{
    Boundary, Codim2Point, ContParam, End, Event, MAX_EVALS, ParamId, SweepSettings, export, short,
};
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct BoundariesCmd {
    #[command(flatten)]
    pub case: CaseArgs,
    /// The second parameter (rk, tp, k1a, …): the events of the ω-branches
    /// at --from, --to, the preset's value and a scan between are each
    /// continued both ways in it, from --from to --to.
    #[arg(long, value_parser = param)]
    pub param: ContParam,
    #[arg(long, allow_hyphen_values = true)]
    pub from: f64,
    #[arg(long, allow_hyphen_values = true)]
    pub to: f64,
    /// Which events: fold, period_doubling, grazing (comma-separated).
    #[arg(long, default_value = "fold,period_doubling,grazing", value_delimiter = ',', value_parser = named::<Event>)]
    pub kinds: Vec<Event>,
    /// Largest arclength step in (p, v, ω, parameter), at least a millionth
    /// of the parameter's range [default: 0.5, or a millionth of the range
    /// where more].
    #[arg(long, allow_hyphen_values = true)]
    pub max_step: Option<f64>,
    #[arg(long, default_value_t = MAX_EVALS, value_parser = at_least::<1>, allow_hyphen_values = true, help = BUDGET_HELP)]
    pub max_evals: u64,
    /// CSV: begin with `# key: value` lines saying what made it (program,
    /// preset, every parameter, grid, method, tolerances); JSON always
    /// carries them as `meta`. pandas reads it with `comment="#"`.
    #[arg(long)]
    pub meta: bool,
    /// One row per curve point (csv, json), or the curves' events (events:
    /// the CSV of --events). No event to continue writes the header (csv)
    /// or no points (json), says why, and exits 1.
    #[arg(long, short = 'f', value_enum, default_value = "csv")]
    pub format: BoundariesFormat,
    /// Also write the curves' events here: one row per codimension-2 point
    /// (cusp, turn, fold_grazing, pd_grazing) and per curve end (why it
    /// ends: range, max_points, …), columns branch, kind, omega, the
    /// parameter, multiplier_re, multiplier_im, p_min, stable_before,
    /// stable_after.
    #[arg(long)]
    pub events: Option<PathBuf>,
    /// Write to this file instead of standard output (`-`: standard output);
    /// a regular file is replaced atomically, a device written in place.
    #[arg(long, short = 'o')]
    pub output: Option<PathBuf>,
}

/// What `-f` writes.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum BoundariesFormat {
    Csv,
    Json,
    /// The codimension-2 points and curve ends, as `--events` writes them.
    Events,
}

impl Run for BoundariesCmd {
    fn run(&self) -> Result<(), CliError> {
        run_boundaries(self)
    }
}

fn run_boundaries(cmd: &BoundariesCmd) -> Result<(), CliError> {
    let (_, preset) = load_case(&cmd.case)?;
    let request = BoundariesRequest {
        param: cmd.param,
        from: cmd.from,
        to: cmd.to,
        kinds: cmd.kinds.clone(),
        max_step: cmd.max_step,
        max_evals: cmd.max_evals,
    };
    let run = request
        .resolve(&preset, &mut warn)
        .map_err(|e| CliError::Input(e.words(&flag)))?;
    let id = run.param;
    let mut meta = export::Meta::new(
        &cmd.case.preset,
        &preset.title,
        &preset.params,
        &SweepSettings::default(),
    );
    meta.extra = Some(run.extra());
    let bar = progress("boundaries");
    let tick = || {
        bar.inc(1);
        false
    };
    let (curves, work) = run.run(&preset.params, &tick);
    bar.finish_and_clear();
    for (i, c) in curves.iter().enumerate() {
        crate::out::stderr(&summary(i, c, id));
    }
    let events = || csv_with(&meta, cmd.meta, export::boundary_events_csv(id, &curves));
    if let Some(path) = &cmd.events {
        emit(&Some(path.clone()), &events())?;
    }
    let text = match cmd.format {
        BoundariesFormat::Json => export::boundaries_json(&curves, &meta),
        BoundariesFormat::Csv => csv_with(&meta, cmd.meta, export::boundaries_csv(id, &curves)),
        BoundariesFormat::Events => events(),
    };
    emit(&cmd.output, &text)?;
    if let Some(e) = run.over_budget(&work, "--max-evals") {
        return Err(CliError::Other(e));
    }
    if let Some(e) = run.nothing(&curves) {
        return Err(CliError::Other(e));
    }
    Ok(())
}

/// Why a curve ends at one end: at a codimension-2 point, its kind.
fn why(end: End, at: Option<&Codim2Point>) -> &'static str {
    match (end, at) {
        (End::Codim2, Some(p)) => p.kind.name(),
        _ => end.name(),
    }
}

/// A curve on standard error: its two ends, its points, why it ends at
/// each, then its codimension-2 points.
fn summary(i: usize, c: &Boundary, id: ParamId) -> String {
    let kind = c.kind.name();
    let name = id.name();
    let (Some(a), Some(b)) = (c.points.first(), c.points.last()) else {
        return format!(
            "curve {i}: {kind} located at ω = {:.6} at {name} = {}, not continued: ended: {}",
            c.located,
            short(c.seed),
            c.end.name()
        );
    };
    let mut out = format!(
        "curve {i}: {kind} from ω = {:.6} at {name} = {} to ω = {:.6} at {name} = {}: {} points, ended: {}, {}",
        a.omega,
        short(a.mu),
        b.omega,
        short(b.mu),
        c.points.len(),
        why(c.begin, c.codim2.first()),
        why(c.end, c.codim2.last())
    );
    for p in &c.codim2 {
        out += &format!(
            "\n  {} at ω = {:.6}, {name} = {:.6}",
            p.kind.name(),
            p.omega,
            p.mu
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A curve that could not be corrected at its start says where its
    /// event was located, never "from ω = NaN".
    #[test]
    fn a_curve_of_no_points_says_where_its_event_was() {
        let c = Boundary {
            kind: Event::Fold,
            param: ParamId::Rk,
            period: 1,
            located: 0.8123456,
            seed: 0.3,
            points: Vec::new(),
            codim2: Vec::new(),
            begin: End::NewtonFailed,
            end: End::NewtonFailed,
        };
        let line = summary(2, &c, ParamId::Rk);
        assert_eq!(
            line,
            "curve 2: fold located at ω = 0.812346 at rk = 0.3, not continued: ended: newton_failed"
        );
    }
}
