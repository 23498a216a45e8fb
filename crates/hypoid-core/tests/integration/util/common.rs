//! Helpers shared by the core's tests.

use hypoid_core::{
    Branch, ContinuationSettings, Event, Family, Params, Preset, SweepSettings, Variant, branches,
};

/// A linear time-invariant oscillator p'' + 2ζp' + p = forcing: the LTV
/// model with constant stiffness and no radius variation, the case with
/// closed forms.
pub fn linear_oscillator() -> Params {
    Params {
        model: Variant::Ltv,
        k1a: 0.0,
        k2a: 0.0,
        lambda_pa: 0.0,
        lambda_ga: 0.0,
        ..Params::default()
    }
}

pub fn continued(params: &Params, from: f64, to: f64) -> Vec<Branch> {
    let s = ContinuationSettings {
        from,
        to,
        ..ContinuationSettings::default()
    };
    branches(
        &Family::in_omega(params, s),
        &SweepSettings::default(),
        &[],
        &|| false,
    )
    .0
}

pub fn case(name: &str) -> Params {
    Preset::load(name).unwrap().1.params
}

pub fn folds(bs: &[Branch]) -> Vec<f64> {
    bs.iter()
        .flat_map(|b| &b.events)
        .filter(|e| e.event == Event::Fold)
        .map(|e| e.mu)
        .collect()
}
