//! The phase-angle figures' panels (Figs. 9 and 10) solved again at small
//! and at zero mesh stiffness variation, k1a = k2a = k: the paper says the
//! angles matter little where the variation is small, and with none they
//! drop out of the equations (k·cos(ωt + φ) is 0 for every φ).

use super::solve::Case;
use hypoid_core::{SweepPoint, collect_both};

/// The variations the panels are solved at again.
pub const KS: [f64; 4] = [0.0, 0.02, 0.04, 0.05];

/// One panel's phase angles at k1a = k2a = `k`: both sweeps on its grid.
pub struct AtK {
    pub k: f64,
    /// The panel's preset, whose angles these are.
    pub name: &'static str,
    pub up: Vec<SweepPoint>,
    pub down: Vec<SweepPoint>,
}

/// The figures whose panels differ only in the phase angles.
fn phase_figure(id: &str) -> bool {
    matches!(id, "fig09" | "fig10")
}

/// Every panel of figure `id` at each of [`KS`], or none for a figure
/// that is not about the phase angles.
pub fn solve(id: &str, cases: &[Case]) -> Vec<AtK> {
    if !phase_figure(id) {
        return Vec::new();
    }
    let mut out = Vec::new();
    for k in KS {
        for c in cases {
            let mut params = c.preset.params.clone();
            (params.k1a, params.k2a) = (k, k);
            let (up, down) = collect_both(&params, &c.settings);
            out.push(AtK {
                k,
                name: c.name,
                up,
                down,
            });
        }
    }
    out
}
