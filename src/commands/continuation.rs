//! What `hypoid continue` and `hypoid boundaries` share (every branch of
//! periodic orbits through a parameter range, and their events continued in
//! a second parameter): the parameter flag, how a refusal spells the core's
//! fields (as flags), the warnings, the progress line. The checks and the
//! settings are the core's (`hypoid_core::request`), shared with Python.

use crate::error::BadValue;
use hypoid_core::ContParam;
use hypoid_core::names::Named;
use hypoid_core::request::{Field, Refusal};

pub fn param(s: &str) -> Result<ContParam, BadValue> {
    ContParam::parse(s).ok_or_else(|| BadValue(format!("expected {}", ContParam::choices())))
}

/// The help of both commands' `--max-evals`.
pub const BUDGET_HELP: &str = "Most right-hand-side evaluations of the whole run, every branch \
together (default 2e10, about 15 minutes: ten times what the longest runs of the paper's presets \
take, under 2e9). A run \
that reaches it stops there: what was traced is written, the branch cut there ends `budget`, \
standard error says so, and the exit code is 1.";

/// A request's field as its flag, with its value as given: `--max-step 0.1`.
pub fn flag(field: Field, value: Option<&str>) -> String {
    let flag = field.name().replace('_', "-");
    value.map_or_else(|| format!("--{flag}"), |v| format!("--{flag} {v}"))
}

/// A warning about the request, on standard error.
pub fn warn(r: Refusal) {
    crate::out::stderr(&format!("warning: {}", r.words(&flag)));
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
