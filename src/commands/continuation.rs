//! What `hypoid continue` and `hypoid boundaries` share (every branch of
//! periodic orbits through a parameter range, and their events continued in
//! a second parameter): the parameter flag, the
//! checks of the continuation settings named by their flags, the warnings,
//! the progress line and the run's budget.

use super::refused;
use crate::error::{BadValue, CliError};
use hypoid_core::names::Named;
use hypoid_core::{ContParam, ContinuationSettings, ParamId, Params, Preset, Work, short};

pub fn param(s: &str) -> Result<ContParam, BadValue> {
    ContParam::parse(s).ok_or_else(|| {
        BadValue(format!(
            "expected omega or one of {}",
            hypoid_core::ParamId::names()
        ))
    })
}

/// The help of both commands' `--max-evals`.
pub const BUDGET_HELP: &str = "Most right-hand-side evaluations of the whole run, every branch \
together (default 2e10, about 15 minutes: ten times what the longest runs of the paper's presets \
take, under 2e9). A run \
that reaches it stops there: what was traced is written, the branch cut there ends `budget`, \
standard error says so, and the exit code is 1.";

/// The flags that set the continuation settings, with their values as
/// given, by the settings' field names.
pub struct Given {
    pub max_step: f64,
    pub max_points: Option<u32>,
    pub rtol: Option<f64>,
    pub max_evals: u64,
}

/// `--max-step`, or by default 0.5, a millionth of the range where that is
/// more (so that the default is never refused).
pub fn max_step(given: Option<f64>, (from, to): (f64, f64)) -> f64 {
    given.unwrap_or_else(|| {
        let d = ContinuationSettings {
            from,
            to,
            ..ContinuationSettings::default()
        };
        d.max_step.max(d.least_max_step())
    })
}

/// "a, b or c".
pub fn either(names: &[&str]) -> String {
    match names.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("{} or {last}", rest.join(", ")),
        _ => names.join(""),
    }
}

/// Refuses settings out of their bounds, each named by its flag.
pub fn check(s: &ContinuationSettings, given: &Given) -> Result<(), CliError> {
    s.validate().map_err(|e| {
        refused(&e, |field| match field {
            "max_step" => Some(format!("--max-step {}", short(given.max_step))),
            "max_points" => given.max_points.map(|n| format!("--max-points {n}")),
            "rtol" => given.rtol.map(|r| format!("--rtol {}", short(r))),
            "max_evals" => Some(format!("--max-evals {}", given.max_evals)),
            _ => None,
        })
    })
}

/// The parameter continued in must be the case's own to change, and is
/// worth a warning when the model does not read it (nothing then changes
/// along the branch).
pub fn check_param(preset: &Preset, id: ParamId) -> Result<(), CliError> {
    preset
        .settable(id)
        .map_err(|e| CliError::input_at(format!("--param {}", id.name()), e))?;
    let model = preset.params.model;
    if !id.used_by(model) {
        crate::out::stderr(&format!(
            "warning: --param {}: the {} model ignores this parameter: every orbit along it is the same",
            id.name(),
            model.name()
        ));
    }
    Ok(())
}

/// Each range end must give valid parameters.
pub fn check_range(params: &Params, id: ParamId, (from, to): (f64, f64)) -> Result<(), CliError> {
    for (flag, v) in [("--from", from), ("--to", to)] {
        let mut p = params.clone();
        p.set(id, v);
        if let Err(e) = p.validate() {
            return Err(CliError::Input(format!(
                "{flag} {}: {}",
                short(v),
                hypoid_core::Violation::joined(&e)
            )));
        }
    }
    Ok(())
}

/// Points continued so far, on standard error where it is a terminal
/// (indicatif hides itself elsewhere); ticked by the solver's cancel check,
/// which it asks at every point.
pub fn progress(what: &'static str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new_spinner();
    bar.set_style(
        indicatif::ProgressStyle::with_template("{prefix} {spinner} {pos} points, {elapsed}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner()),
    );
    bar.set_prefix(what);
    bar.enable_steady_tick(std::time::Duration::from_millis(250));
    bar
}

/// The error that ends a run stopped at its budget (after its output).
pub fn over_budget(work: &Work, s: &ContinuationSettings) -> Option<CliError> {
    (work.rhs_evals >= s.max_evals).then(|| {
        CliError::Other(format!(
            "stopped at the budget of {} right-hand-side evaluations (--max-evals): the output holds what was traced until then",
            s.max_evals
        ))
    })
}
