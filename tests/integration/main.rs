//! The shells' integration tests, one binary: each file of this folder is a
//! module, as bottom's `tests/integration/` is, so the crate is linked once
//! instead of once a file. The CLI through the real binary, the explorer's
//! state and rendering, a pseudo-terminal run, the figures, the README.
//! Helpers shared by several modules are under `util/`. The scheduler tests
//! are a binary of their own (`tests/schedulers/`, which says why).
//!
//! Tests of one binary run on threads of one process: nothing here may set
//! an environment variable or change the working directory of the process
//! (a child's `Command::env`/`current_dir` is fine).

mod util;

mod basins_cli;
mod cli;
mod cli_continue;
mod continue_events;
mod continue_inputs;
mod down_start;
mod figure;
mod figure_basins;
mod figure_legend;
mod figure_options;
mod figure_text;
mod figure_waterfall;
mod files;
mod json_shape;
mod man;
mod map;
mod messages;
mod preset_names;
mod readme;
mod readme_top;
mod reproduce;
mod reproduce_basins;
mod reproduce_readings;
mod seeding;
mod shells;
mod trace;
mod tui_app;
mod tui_basins;
mod tui_e2e;
mod tui_fallback;
mod tui_map;
mod tui_nav;
mod tui_polish;
mod tui_polish_keys;
mod tui_render;
mod tui_sizes;
mod tui_snapshots;
mod tui_status;
mod tui_ticks;
mod tui_units;
mod tui_waterfall;
mod tui_worker;
mod units;
mod unsettled;
mod waterfall_cli;
