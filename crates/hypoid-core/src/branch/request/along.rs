//! `hypoid continue` and `case.branches()`: every branch of periodic orbits
//! through a parameter's range.

use super::{Field, Given, Refusal, RequestError, check, check_param, check_range, max_step};
use crate::branch::{Branch, ContParam, ContinuationSettings, Family, MAX_EVALS};
use crate::integrate::{Tolerances, Work};
use crate::model::Params;
use crate::preset::Preset;
use crate::sweep::{Grid, SweepSettings};
use crate::violation::short;

/// A continuation as asked for: `None` where the front end's default holds.
#[derive(Clone, Debug, PartialEq)]
pub struct ContinueRequest {
    pub param: ContParam,
    /// The range (default for ω: the preset's grid; a model parameter's
    /// must be given).
    pub from: Option<f64>,
    pub to: Option<f64>,
    /// The fixed frequency when the parameter is not ω (default 1).
    pub omega: Option<f64>,
    pub max_step: Option<f64>,
    /// Start only from the range's ends, not also from every periodic point
    /// of the up and down sweeps (ω only).
    pub ends_only: bool,
    pub max_points: usize,
    /// The integrator's relative and absolute tolerance.
    pub rtol: f64,
    pub max_evals: u64,
}

impl Default for ContinueRequest {
    fn default() -> Self {
        ContinueRequest {
            param: ContParam::Omega,
            from: None,
            to: None,
            omega: None,
            max_step: None,
            ends_only: false,
            max_points: ContinuationSettings::default().max_points,
            rtol: Tolerances::default().rtol,
            max_evals: MAX_EVALS,
        }
    }
}

/// A checked continuation: what to run, and what its outputs record.
#[derive(Clone, Debug, PartialEq)]
pub struct ContinueRun {
    pub param: ContParam,
    /// The fixed frequency (ω's own continuation: 1, unused).
    pub omega: f64,
    pub ends_only: bool,
    pub settings: ContinuationSettings,
    /// The sweeps that seed the branches, and the outputs' meta.
    pub sweep: SweepSettings,
}

impl ContinueRequest {
    /// The run, or every reason it is refused; `warn` hears what is worth a
    /// warning but runs (a parameter the model ignores), when it is found.
    pub fn resolve(
        &self,
        preset: &Preset,
        warn: &mut dyn FnMut(Refusal),
    ) -> Result<ContinueRun, RequestError> {
        let param = self.param;
        let value = |v: f64| Some(short(v));
        // options this mode would drop
        if param == ContParam::Omega && self.omega.is_some() {
            return Err(Refusal::at(
                Field::Omega,
                None,
                "with {param} omega, ω is the parameter (its range is {from}/{to}); {omega} fixes ω for {param} NAME",
            )
            .into());
        }
        if param != ContParam::Omega && self.ends_only {
            return Err(Refusal::at(
                Field::EndsOnly,
                None,
                format!(
                    "with {{param}} {} the branches start only from the range's ends already; it applies to {{param}} omega",
                    param.name()
                ),
            )
            .into());
        }
        let (from, to) = match (param, self.from, self.to) {
            (ContParam::Omega, f, t) => {
                (f.unwrap_or(preset.grid.from), t.unwrap_or(preset.grid.to))
            }
            (_, Some(f), Some(t)) => (f, t),
            (p, _, _) => {
                let at = Some(p.name().to_string());
                return Err(Refusal::at(Field::Param, at, "give {from} and {to}").into());
            }
        };
        if !(from.is_finite() && to.is_finite() && from < to) {
            let at = vec![(Field::From, value(from)), (Field::To, value(to))];
            return Err(Refusal::new(at, "need from < to").into());
        }
        if param == ContParam::Omega && from <= 0.0 {
            return Err(Refusal::at(Field::From, value(from), "ω must be > 0").into());
        }
        // the whole range must be valid for the parameter
        if let ContParam::Param(id) = param {
            check_param(preset, id, warn)?;
            check_range(&preset.params, id, (from, to))?;
        }
        let omega = self.omega.unwrap_or(1.0);
        if !(omega.is_finite() && omega > 0.0) {
            return Err(Refusal::at(Field::Omega, value(omega), "must be > 0").into());
        }
        let tol = Tolerances {
            rtol: self.rtol,
            atol: self.rtol,
        };
        let step = max_step(self.max_step, (from, to));
        let settings = ContinuationSettings {
            from,
            to,
            max_step: step,
            initial_step: step.min(ContinuationSettings::default().initial_step),
            max_points: self.max_points,
            tol,
            max_evals: self.max_evals,
            ..ContinuationSettings::default()
        };
        let given = Given {
            max_step: step,
            max_points: Some(self.max_points),
            rtol: Some(self.rtol),
            max_evals: self.max_evals,
        };
        check(&settings, &given)?;
        let sweep = SweepSettings {
            tol,
            grid: Grid {
                from,
                to,
                step: preset.grid.step,
            },
            ..SweepSettings::default()
        };
        Ok(ContinueRun {
            param,
            omega,
            ends_only: self.ends_only,
            settings,
            sweep,
        })
    }
}

impl ContinueRun {
    /// Whether the branches start also from every periodic point of the up
    /// and down sweeps.
    pub fn from_sweeps(&self) -> bool {
        self.param == ContParam::Omega && !self.ends_only
    }

    /// Every branch, and the work it took; `tick` is asked at every point
    /// (true: stop).
    pub fn run(&self, params: &Params, tick: &dyn Fn() -> bool) -> (Vec<Branch>, Work) {
        let family = Family {
            params,
            param: self.param,
            omega: self.omega,
            settings: self.settings,
        };
        if self.from_sweeps() {
            crate::branch::branches_complete(&family, &self.sweep, tick)
        } else {
            crate::branch::branches(&family, &self.sweep, &[], tick)
        }
    }

    /// What the meta records besides the case and the sweep settings.
    pub fn extra(&self) -> serde_json::Value {
        let s = &self.settings;
        serde_json::json!({
            "param": self.param.name(), "from": s.from, "to": s.to, "omega": self.omega,
            "max_step": s.max_step, "max_points": s.max_points, "ends_only": self.ends_only,
            "max_evals": s.max_evals,
        })
    }

    /// Why nothing was continued, if nothing was.
    pub fn nothing(&self, found: &[Branch]) -> Option<String> {
        if !found.iter().all(|b| b.points.is_empty()) {
            return None;
        }
        let s = &self.settings;
        let ends = format!(
            "{} = {} and {}",
            self.param.name(),
            short(s.from),
            short(s.to)
        );
        Some(if found.is_empty() {
            format!(
                "no periodic start found: the steady states at {ends} (each from rest) are not periodic orbits{}; nothing to continue",
                if self.from_sweeps() {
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
        })
    }

    /// What a run stopped at its budget says (`name`: the budget's field as
    /// the front end spells it).
    pub fn over_budget(&self, work: &Work, name: &str) -> Option<String> {
        super::over_budget(work, &self.settings, name)
    }
}
