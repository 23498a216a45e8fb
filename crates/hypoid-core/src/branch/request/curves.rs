//! `hypoid boundaries` and `case.boundaries()`: the events of the
//! ω-branches continued in a second parameter.

use super::{
    Field, Given, Refusal, RequestError, check, check_param, check_range, either, max_step,
};
use crate::branch::{Boundary, ContParam, ContinuationSettings, Event, MAX_EVALS};
use crate::integrate::Work;
use crate::model::Params;
use crate::names::Named;
use crate::param::ParamId;
use crate::preset::Preset;
use crate::violation::short;

/// The events continued unless others are asked for.
pub const BOUNDARY_KINDS: [Event; 3] = [Event::Fold, Event::PeriodDoubling, Event::Grazing];

/// Boundary curves as asked for.
#[derive(Clone, Debug, PartialEq)]
pub struct BoundariesRequest {
    /// The second parameter: a model parameter.
    pub param: ContParam,
    pub from: f64,
    pub to: f64,
    pub kinds: Vec<Event>,
    pub max_step: Option<f64>,
    pub max_evals: u64,
}

impl BoundariesRequest {
    /// The defaults for a range of `param`.
    pub fn new(param: ContParam, from: f64, to: f64) -> BoundariesRequest {
        BoundariesRequest {
            param,
            from,
            to,
            kinds: BOUNDARY_KINDS.to_vec(),
            max_step: None,
            max_evals: MAX_EVALS,
        }
    }
}

/// Checked boundary curves: what to run, and what their outputs record.
#[derive(Clone, Debug, PartialEq)]
pub struct BoundariesRun {
    pub param: ParamId,
    pub kinds: Vec<Event>,
    /// The second parameter's range and the steps.
    pub settings: ContinuationSettings,
    /// The ω range the events are found in: the preset's grid.
    pub omega: (f64, f64),
}

impl BoundariesRequest {
    /// The run, or why it is refused; `warn` hears what is worth a warning
    /// but runs, when it is found.
    pub fn resolve(
        &self,
        preset: &Preset,
        warn: &mut dyn FnMut(Refusal),
    ) -> Result<BoundariesRun, RequestError> {
        let Some(id) = self.param.param_id() else {
            return Err(Refusal::at(
                Field::Param,
                None,
                "a model parameter (rk, tp, …); ω is the curves' other axis",
            )
            .into());
        };
        let (from, to) = (self.from, self.to);
        if !(from.is_finite() && to.is_finite() && from != to) {
            let at = vec![
                (Field::From, Some(short(from))),
                (Field::To, Some(short(to))),
            ];
            return Err(Refusal::new(at, "need two values").into());
        }
        if self.kinds.iter().any(|k| !BOUNDARY_KINDS.contains(k)) {
            let names: Vec<&str> = BOUNDARY_KINDS.iter().map(|k| k.name()).collect();
            return Err(Refusal::at(Field::Kinds, None, either(&names)).into());
        }
        check_param(preset, id, warn)?;
        check_range(&preset.params, id, (from, to))?;
        let step = max_step(self.max_step, (from, to));
        let settings = ContinuationSettings {
            from,
            to,
            max_step: step,
            max_evals: self.max_evals,
            ..ContinuationSettings::default()
        };
        let given = Given {
            max_step: step,
            max_points: None,
            rtol: None,
            max_evals: self.max_evals,
        };
        check(&settings, &given)?;
        Ok(BoundariesRun {
            param: id,
            kinds: self.kinds.clone(),
            settings,
            omega: (preset.grid.from, preset.grid.to),
        })
    }
}

impl BoundariesRun {
    /// Every curve, and the work it took; `tick` is asked at every point
    /// (true: stop).
    pub fn run(&self, params: &Params, tick: &dyn Fn() -> bool) -> (Vec<Boundary>, Work) {
        let s = &self.settings;
        crate::branch::boundaries_within(
            params,
            self.param,
            &self.kinds,
            (s.from, s.to),
            self.omega,
            s,
            tick,
        )
    }

    fn kind_names(&self) -> Vec<&'static str> {
        self.kinds.iter().map(|k| k.name()).collect()
    }

    /// What the meta records besides the case.
    pub fn extra(&self) -> serde_json::Value {
        let s = &self.settings;
        serde_json::json!({
            "param": self.param.name(), "from": s.from, "to": s.to, "kinds": self.kind_names(),
            "max_step": s.max_step, "omega": [self.omega.0, self.omega.1], "max_evals": s.max_evals,
        })
    }

    /// Why no curve was continued, if none was.
    pub fn nothing(&self, curves: &[Boundary]) -> Option<String> {
        if !curves.iter().all(|c| c.points.is_empty()) {
            return None;
        }
        let what = if curves.is_empty() {
            format!("the ω-branches have no {}", either(&self.kind_names()))
        } else {
            format!(
                "none of the {} event(s) found could be corrected",
                curves.len()
            )
        };
        Some(format!(
            "no event to continue: {what} at {} = {} (ω from {} to {}); nothing to continue",
            self.param.name(),
            short(self.settings.from),
            short(self.omega.0),
            short(self.omega.1)
        ))
    }

    /// What a run stopped at its budget says (`name`: the budget's field as
    /// the front end spells it).
    pub fn over_budget(&self, work: &Work, name: &str) -> Option<String> {
        super::over_budget(work, &self.settings, name)
    }
}
