//! The flags every basin command shares (`attractors`, `basins`,
//! `stability`, `figure --basins/--stability`): the box or grid of
//! initial states, random samples, threads, and how long a trajectory is
//! followed before it is identified.

use clap::Args;
use hypoid_core::Grid;
use hypoid_core::basin::{BasinSettings, FOLLOW_PERIODS, SAMPLES, THREADS, parse_span};
use hypoid_core::map::BadValue;

#[derive(Args, Debug, Clone)]
pub struct BoxArgs {
    /// Initial displacements p0: FROM:TO:STEP, both ends included
    /// (default: a box around the motions known at ω).
    #[arg(long = "p", value_name = "FROM:TO:STEP", value_parser = p_span, allow_hyphen_values = true)]
    pub p: Option<Grid>,
    /// Initial velocities p0': FROM:TO:STEP, both ends included (default:
    /// as for --p).
    #[arg(long = "v", value_name = "FROM:TO:STEP", value_parser = v_span, allow_hyphen_values = true)]
    pub v: Option<Grid>,
    /// Periods a trajectory follows the map before it is identified on its
    /// own (Newton, Lyapunov exponents).
    #[arg(long, default_value_t = BasinSettings::default().max_periods, value_parser = clap::value_parser!(u32).range(clap_range(FOLLOW_PERIODS)), allow_hyphen_values = true)]
    pub follow_periods: u32,
    /// Worker threads (default: every core); the result does not depend on
    /// them.
    #[arg(long, value_parser = clap::value_parser!(u16).range(clap_range(THREADS)), allow_hyphen_values = true)]
    pub threads: Option<u16>,
}

#[derive(Args, Debug, Clone)]
pub struct SampleArgs {
    /// Random initial states drawn uniformly from the box, instead of the
    /// grid's nodes.
    #[arg(long, value_parser = clap::value_parser!(u64).range(SAMPLES), allow_hyphen_values = true)]
    pub samples: Option<u64>,
    /// Seed of the random initial states: the same seed, the same states,
    /// on any number of threads.
    #[arg(long, default_value_t = 1, allow_hyphen_values = true)]
    pub seed: u64,
}

fn p_span(s: &str) -> Result<Grid, BadValue> {
    parse_span("--p", s)
}

fn v_span(s: &str) -> Result<Grid, BadValue> {
    parse_span("--v", s)
}

impl BoxArgs {
    /// The threads asked for, or every core.
    pub fn threads(&self) -> usize {
        self.threads.map_or_else(
            || std::thread::available_parallelism().map_or(1, std::num::NonZero::get),
            usize::from,
        )
    }
}

/// A core count range as clap takes it.
pub fn clap_range(r: std::ops::RangeInclusive<u64>) -> std::ops::RangeInclusive<i64> {
    let to_i = |n: u64| i64::try_from(n).unwrap_or(i64::MAX);
    to_i(*r.start())..=to_i(*r.end())
}
