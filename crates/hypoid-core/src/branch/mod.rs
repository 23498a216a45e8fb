//! Continuation of periodic orbits: every branch through a parameter range,
//! stable or not, with its folds, period doublings, Neimark–Sacker points
//! and grazings (AUTO, COCO and BifurcationKit separate the same three
//! parts: the corrector, the predictor and the event tests).
//!
//! - `corrector.rs`: Newton on G(x, μ) = P^m(x; μ) − x with the
//!   pseudo-arclength condition, from the variational equations (saltation
//!   at every contact switch) and a difference quotient in μ;
//! - `arclength.rs`: the tangent predictor and the step control, as a
//!   [`Continuer`] that takes one step at a time;
//! - `settings.rs`: the range, steps, caps and budget, and their bounds;
//! - `events.rs`: the test functions between neighbouring points;
//! - `seeds.rs`: where every run's branches start (ends and sweeps).

mod arclength;
mod boundaries;
mod bracket;
mod codim2;
mod corrector;
mod events;
mod locate;
pub mod request;
mod seeds;
mod settings;
mod starts;
mod trace;
mod two;

pub use arclength::{Continuer, continue_from, orbits_at, stable_orbits_at};
pub use boundaries::{boundaries, boundaries_within};
pub use codim2::{Codim2, Codim2Point};
pub use events::{Event, EventAt};
pub use seeds::{branches_complete, seeds_of};
pub use settings::{ContinuationSettings, MAX_BRANCH_POINTS, MAX_EVALS};
pub use starts::{branch_through, branches};
pub use trace::boundary;
pub use two::{Boundary, BoundaryPoint, BoundaryStart};

use crate::metric::Metrics;
use crate::model::{Gear, Params};
use crate::param::ParamId;
use crate::sweep::{Floquet, Impact};
use serde::{Deserialize, Serialize};

/// The parameter a branch is continued in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ContParam {
    /// The excitation frequency ω.
    Omega,
    /// A model parameter, at the fixed frequency of the case.
    Param(ParamId),
}

impl ContParam {
    /// `omega`, or the parameter's file name.
    pub fn name(self) -> &'static str {
        match self {
            ContParam::Omega => "omega",
            ContParam::Param(p) => p.name(),
        }
    }

    pub fn parse(s: &str) -> Option<ContParam> {
        match s {
            "omega" => Some(ContParam::Omega),
            _ => ParamId::parse(s).map(ContParam::Param),
        }
    }

    /// The names [`ContParam::parse`] takes, for a refusal: "omega or one
    /// of …".
    pub fn choices() -> String {
        format!("omega or one of {}", ParamId::names())
    }

    /// The model parameter, if this is one.
    pub fn param_id(self) -> Option<ParamId> {
        match self {
            ContParam::Param(id) => Some(id),
            ContParam::Omega => None,
        }
    }

    /// The equation of motion at parameter value `mu` (`omega` fixed when
    /// the parameter is not ω).
    pub(crate) fn gear(self, params: &Params, omega: f64, mu: f64) -> Gear {
        match self {
            ContParam::Omega => Gear::new(params, mu),
            ContParam::Param(id) => {
                let mut p = params.clone();
                p.set(id, mu);
                Gear::new(&p, omega)
            }
        }
    }
}

/// A one-parameter family of periodic orbits to continue: the case, the
/// parameter it is continued in, the fixed frequency when that is not ω,
/// and the range and steps.
#[derive(Clone, Copy, Debug)]
pub struct Family<'a> {
    pub params: &'a Params,
    pub param: ContParam,
    pub omega: f64,
    pub settings: ContinuationSettings,
}

impl<'a> Family<'a> {
    /// The orbits of `params` continued in ω.
    pub fn in_omega(params: &'a Params, settings: ContinuationSettings) -> Self {
        Family {
            params,
            param: ContParam::Omega,
            omega: 1.0,
            settings,
        }
    }
}

/// A known periodic orbit to continue from: state, parameter, period.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Seed {
    pub x: [f64; 2],
    pub mu: f64,
    pub m: usize,
}

/// One periodic orbit on a branch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BranchPoint {
    /// The parameter's value.
    pub mu: f64,
    /// The orbit's state at phase 0 of the excitation.
    pub x: [f64; 2],
    /// Its period, in excitation periods.
    pub period: usize,
    pub metrics: Metrics,
    pub impact: Impact,
    /// Of the period map.
    pub floquet: Floquet,
    /// The event located between this point and the one before.
    pub event: Option<Event>,
}

impl BranchPoint {
    pub fn stable(&self) -> bool {
        self.floquet.stable()
    }
}

/// Why a branch ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, strum::VariantArray)]
#[serde(rename_all = "snake_case")]
pub enum End {
    /// It left the parameter range.
    Range,
    /// The corrector failed at the smallest step.
    NewtonFailed,
    /// The integration diverged or its step collapsed.
    Diverged,
    /// It reached the cap on points.
    MaxPoints,
    /// The steps stayed tiny (at a grazing, where the period map is not
    /// smooth, the corrector may creep).
    Stalled,
    /// It came back to where it started: a closed curve.
    Closed,
    /// A doubled branch met the branch of the half period.
    Rejoined,
    /// Cancelled by the caller.
    Cancelled,
    /// The run's budget of evaluations (`max_evals`) was spent.
    Budget,
    /// A boundary curve ended at a codimension-2 point: its last located
    /// point on that side names the kind.
    Codim2,
}

/// A continued branch: its points in arclength order, its events, and why
/// it ended.
#[derive(Clone, Debug, PartialEq)]
pub struct Branch {
    pub param: ContParam,
    pub points: Vec<BranchPoint>,
    pub events: Vec<EventAt>,
    pub end: End,
}
