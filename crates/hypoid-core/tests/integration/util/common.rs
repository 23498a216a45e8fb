//! Helpers shared by the continuation tests.

use hypoid_core::{
    Branch, ContinuationSettings, Event, Family, Params, Preset, SweepSettings, branches,
};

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
