//! The core's integration tests, one binary: each file of this folder is a
//! module, so the crate is linked once instead of once a file. Paper
//! behaviour, shooting against marching, continuation, presets (malformed
//! ones under `../fixtures/bad/`), the fuzzers' recorded inputs, and the
//! random properties (their seeds in `../proptest-regressions/`, where
//! proptest looks beside a `main.rs`).
//!
//! Tests of one binary run on threads of one process: nothing here may set
//! an environment variable or change the working directory of the process.

// The fuzz targets include these checks by path too (`fuzz/fuzz_targets/`),
// so they stay beside this folder.
#[path = "../checks/mod.rs"]
mod checks;
mod util;
mod waterfall;

mod basins;
mod boundaries;
mod continuation;
mod down_start;
mod event_orbits;
mod events;
mod fuzzed;
mod harmonics;
mod map_properties;
mod paper;
mod period;
mod presets;
mod properties;
mod shooting;
mod spectrum;
