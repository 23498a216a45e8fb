//! What a front end asks of a continuation, checked and made into the
//! settings the solver takes: `hypoid continue` and `hypoid boundaries`,
//! and Python's `case.branches()` and `case.boundaries()`, build their runs
//! here, so that both refuse the same input in the same words. A refusal
//! names the request's fields (and their values as given); each front end
//! spells a field its own way (`--max-step 0.1`, `max_step=0.1`).

mod along;
mod curves;

pub use along::{ContinueRequest, ContinueRun};
pub use curves::{BOUNDARY_KINDS, BoundariesRequest, BoundariesRun};

use super::ContinuationSettings;
use crate::integrate::Work;
use crate::model::Params;
use crate::names::{Named, either};
use crate::param::ParamId;
use crate::preset::Preset;
use crate::violation::{Violation, short};
use serde::{Deserialize, Serialize};
use strum::VariantArray;

/// A field of a request, named as the settings name it (`max_step`);
/// its name is [`Named::name`]'s.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, VariantArray)]
#[serde(rename_all = "snake_case")]
pub enum Field {
    Param,
    From,
    To,
    Omega,
    MaxStep,
    EndsOnly,
    MaxPoints,
    Rtol,
    MaxEvals,
    Kinds,
}

/// How a front end spells a field, with its value as given where there is
/// one: `--max-step 0.1` for the CLI.
pub type Spelling<'a> = &'a dyn Fn(Field, Option<&str>) -> String;

/// One thing wrong with a request (or worth a warning): the fields it is
/// at, with their values, and why. The message may name other fields as
/// `{field}`, spelled by the front end.
#[derive(Clone, Debug, PartialEq)]
pub struct Refusal {
    pub at: Vec<(Field, Option<String>)>,
    message: String,
}

impl Refusal {
    fn new(at: Vec<(Field, Option<String>)>, message: impl Into<String>) -> Refusal {
        Refusal {
            at,
            message: message.into(),
        }
    }

    fn at(field: Field, value: Option<String>, message: impl Into<String>) -> Refusal {
        Refusal::new(vec![(field, value)], message)
    }

    /// `FIELD VALUE …: message`, in the front end's spelling.
    pub fn words(&self, spell: Spelling) -> String {
        let mut message = self.message.clone();
        for &f in Field::all() {
            message = message.replace(&format!("{{{}}}", f.name()), &spell(f, None));
        }
        if self.at.is_empty() {
            return message;
        }
        let at: Vec<String> = self
            .at
            .iter()
            .map(|(f, v)| spell(*f, v.as_deref()))
            .collect();
        format!("{}: {message}", at.join(" "))
    }
}

/// Why a request was refused: every refusal, in the order checked.
#[derive(Clone, Debug, PartialEq)]
pub struct RequestError(pub Vec<Refusal>);

impl RequestError {
    /// The refusals joined with `; `.
    pub fn words(&self, spell: Spelling) -> String {
        let parts: Vec<String> = self.0.iter().map(|r| r.words(spell)).collect();
        parts.join("; ")
    }
}

impl From<Refusal> for RequestError {
    fn from(r: Refusal) -> Self {
        RequestError(vec![r])
    }
}

/// The largest step asked for, or by default the settings' default, a
/// millionth of the range where that is more (so that the default is never
/// refused).
fn max_step(given: Option<f64>, (from, to): (f64, f64)) -> f64 {
    given.unwrap_or_else(|| {
        let d = ContinuationSettings {
            from,
            to,
            ..ContinuationSettings::default()
        };
        d.max_step.max(d.least_max_step())
    })
}

/// The values of the settings' fields as given (`None`: not a field of
/// this request).
struct Given {
    max_step: f64,
    max_points: Option<usize>,
    rtol: Option<f64>,
    max_evals: u64,
}

/// Refuses settings out of their bounds, each at its field.
fn check(s: &ContinuationSettings, given: &Given) -> Result<(), RequestError> {
    s.validate().map_err(|errs| {
        RequestError(
            errs.iter()
                .map(|v| {
                    let at = v.fields.iter().find_map(|f| match *f {
                        "max_step" => Some((Field::MaxStep, short(given.max_step))),
                        "max_points" => given.max_points.map(|n| (Field::MaxPoints, n.to_string())),
                        "rtol" => given.rtol.map(|r| (Field::Rtol, short(r))),
                        "max_evals" => Some((Field::MaxEvals, given.max_evals.to_string())),
                        _ => None,
                    });
                    Refusal::new(
                        at.into_iter().map(|(f, v)| (f, Some(v))).collect(),
                        v.message.clone(),
                    )
                })
                .collect(),
        )
    })
}

/// The parameter continued in must be the case's own to change, and is
/// worth a warning when the model does not read it (nothing then changes
/// along the branch).
fn check_param(preset: &Preset, id: ParamId, warn: &mut dyn FnMut(Refusal)) -> Result<(), Refusal> {
    let at = || Some(id.name().to_string());
    preset
        .settable(id)
        .map_err(|e| Refusal::at(Field::Param, at(), e.message))?;
    let model = preset.params.model;
    if !id.used_by(model) {
        warn(Refusal::at(
            Field::Param,
            at(),
            format!(
                "the {} model ignores this parameter: every orbit along it is the same",
                model.name()
            ),
        ));
    }
    Ok(())
}

/// Each range end must give valid parameters.
fn check_range(params: &Params, id: ParamId, (from, to): (f64, f64)) -> Result<(), Refusal> {
    for (field, v) in [(Field::From, from), (Field::To, to)] {
        let mut p = params.clone();
        p.set(id, v);
        if let Err(e) = p.validate() {
            return Err(Refusal::at(field, Some(short(v)), Violation::joined(&e)));
        }
    }
    Ok(())
}

/// What a run stopped at its budget says, `name` the budget's field as the
/// front end spells it.
fn over_budget(work: &Work, s: &ContinuationSettings, name: &str) -> Option<String> {
    s.spent(work).then(|| {
        format!(
            "stopped at the budget of {} right-hand-side evaluations ({name}): the output holds what was traced until then",
            s.max_evals
        )
    })
}

#[cfg(test)]
mod tests;
