//! The one seeding of a run of branches: the steady states at the range's
//! ends and every periodic point of the up and down sweeps. A hysteresis
//! region's isolated branches are reached only from its sweep points, so
//! every caller (the CLI's `continue`, `figure --branches`, `reproduce`,
//! the explorer, `bench`) seeds the same way and finds the same branches.

use super::starts::branches;
use super::{Branch, ContParam, Family, Seed};
use crate::integrate::Work;
use crate::sweep::{Status, SweepPoint, SweepSettings, collect_both};

/// The orbit of every solved periodic sweep point, in the order given.
pub fn seeds_of<'a>(points: impl IntoIterator<Item = &'a SweepPoint>) -> Vec<Seed> {
    points
        .into_iter()
        .filter(|p| p.status == Status::Ok)
        .filter_map(|p| {
            Some(Seed {
                x: [p.end.p, p.end.v],
                mu: p.omega,
                m: p.period? as usize,
            })
        })
        .collect()
}

/// Every branch of `family` from the complete seeding: in ω, the up and
/// down sweeps over `sweep`'s grid are run here (on the two threads of
/// [`collect_both`]) and each periodic point seeds; in a model parameter the
/// range's ends alone do (a sweep runs in ω, not along the parameter).
/// A caller that has the sweeps already gives [`seeds_of`] them and calls
/// [`branches`].
pub fn branches_complete(
    family: &Family,
    sweep: &SweepSettings,
    cancel: &dyn Fn() -> bool,
) -> (Vec<Branch>, Work) {
    let seeds = if family.param == ContParam::Omega {
        let (up, down) = collect_both(family.params, sweep);
        seeds_of(up.iter().chain(&down))
    } else {
        Vec::new()
    };
    branches(family, sweep, &seeds, cancel)
}
