//! Helpers shared by the integration tests' modules.

pub mod common;
pub mod run;
pub mod screen;
