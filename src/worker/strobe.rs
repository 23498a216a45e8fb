//! The orbit diagram's job: the stroboscopic states of solved points.

use super::{Env, Job, Lane, Output, caught};
use hypoid_core::{Direction, Params, SweepPoint, SweepSettings, strobe};

/// Stroboscopic points at most per steady state in the orbit diagram.
pub const STROBE_POINTS: usize = 64;

/// One point's dots of the orbit diagram: its sweep, ω, the p(kT).
pub type Strobe = (Direction, f64, Vec<f64>);

/// The orbit diagram of solved points: their stroboscopic states.
#[derive(Clone, Debug)]
pub struct StrobeJob {
    pub generation: u64,
    pub params: Params,
    pub settings: SweepSettings,
    pub points: Vec<SweepPoint>,
}

impl Job for StrobeJob {
    const LANE: Lane = Lane::Solve;
    const THREADS: &'static [&'static str] = &["strobe"];

    fn generation(&self) -> u64 {
        self.generation
    }

    fn run(self, _: usize, env: &Env<'_>) {
        let Some(result) = caught("orbit diagram", env.stale, || {
            let mut dots = Vec::with_capacity(self.points.len());
            for p in &self.points {
                if env.stale() {
                    break;
                }
                if let Ok(xs) = strobe(&self.params, &self.settings, p, STROBE_POINTS) {
                    dots.push((p.direction, p.omega, xs.iter().map(|x| x[0]).collect()));
                }
            }
            dots
        }) else {
            return;
        };
        env.out.send(Output::Strobe { result });
    }
}
