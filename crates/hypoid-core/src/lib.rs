//! The numeric core of `hypoid`: the hypoid gear pair model of "Effect of
//! tooth mesh stiffness asymmetric nonlinearity for drive and coast sides on
//! hypoid gear dynamics", an integrator that steps exactly through the
//! contact switches, frequency sweeps with continuation, Newton shooting with
//! Floquet multipliers, presets for every case of the paper, and writers.
//!
//! Deterministic, no terminal, no threads but the two of [`collect_both`].
//! The shells (CLI and explorer) drive it through [`run`], which hands out
//! one [`SweepPoint`] at a time and asks a cancel check every period.
//!
//! ```
//! use hypoid_core::{Direction, Grid, Metric, Params, SweepSettings, collect};
//! let settings = SweepSettings {
//!     grid: Grid { from: 0.5, to: 0.6, step: 0.05 },
//!     ..SweepSettings::default()
//! };
//! let up = collect(&Params::default(), &settings, Direction::Up);
//! assert_eq!(up.len(), 3);
//! assert!(Metric::FRms.of(&up[0].metrics) > 0.0);
//! ```

pub mod bands;
pub mod basin;
mod branch;
pub mod harmonics;
mod integrate;
mod linalg;
mod metric;
mod model;
pub mod names;
pub mod palette;
mod param;
pub mod spectrum;
mod sweep;
pub mod units;
mod variant;
mod violation;
pub mod waterfall;

pub mod export;
pub mod input;
pub mod map;
pub mod preset;

/// Continuation of periodic orbits in ω or a parameter.
pub use branch::{
    Boundary, BoundaryPoint, BoundaryStart, Branch, BranchPoint, Codim2, Codim2Point, ContParam,
    ContinuationSettings, Continuer, End, Event, EventAt, Family, MAX_BRANCH_POINTS, MAX_EVALS,
    Seed, boundaries, boundaries_within, boundary, branch_through, branches, branches_complete,
    continue_from, request, seeds_of, stable_orbits_at,
};
/// Integrator state, tolerances, failures and work counts.
pub use integrate::{Failure, FailureKind, State, Tolerances, Work};
/// The typed registry of what is measured of a steady state.
pub use metric::Metric;
/// The model: parameters, variants, and the equation of motion at one frequency.
pub use model::{Gear, Mode, Params, Variant};
/// The typed registry of the numeric parameters.
pub use param::{Bound, ParamId, SetError, Spec};
pub use preset::Preset;
/// The m-period map with its monodromy matrix (Newton shooting's building block).
pub use sweep::period::{PeriodMap, period_map};
pub use sweep::steady::Steady;
/// Time histories of a steady state.
pub use sweep::trace::{MAX_TRACE_SAMPLES, Sample, Trace, strobe, trace, trace_each};
/// Sweeps and their points.
pub use sweep::{
    Direction, DownStart, Floquet, Grid, Impact, Kind, Lyapunov, Method, Metrics, NEAR_BIFURCATION,
    Sampled, Settle, SolvedBy, Start, Status, SweepPoint, SweepSettings, Until, collect,
    collect_both, collect_both_sampled, collect_both_until, collect_from, collect_in,
    collect_until, end_start, run, run_sampled, solve_point, solve_sampled, static_state,
};
/// What validation reports.
pub use violation::{Violation, short};
