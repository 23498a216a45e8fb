//! Hypoid gear pair dynamics: the model of the seed paper, a frequency-sweep
//! solver with continuation, presets for every case of the paper, and the
//! shells (CLI, TUI) that drive them.

pub mod cli;
pub mod export;
pub mod integrate;
pub mod model;
pub mod preset;
pub mod sweep;
pub mod tui;
pub mod worker;
