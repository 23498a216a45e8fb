//! Helpers shared by the explorer's integration tests.

use hypoid_core::Params;
use hypoid_core::{Direction, Grid, SweepPoint, SweepSettings};
use std::sync::OnceLock;

/// A real solved point, so that literals built from it survive new fields in
/// the core.
pub fn template() -> SweepPoint {
    static T: OnceLock<SweepPoint> = OnceLock::new();
    *T.get_or_init(|| {
        let settings = SweepSettings {
            grid: Grid {
                from: 1.0,
                to: 1.0,
                step: 0.1,
            },
            ..SweepSettings::default()
        };
        hypoid_core::collect(&Params::default(), &settings, Direction::Up)[0]
    })
}
