//! The shells of `hypoid` around its numeric core ([`hypoid_core`]): the
//! headless subcommands ([`commands`]) over the libraries they share (the
//! map's row pool, the figure painters, the reproduce report, file writing,
//! the impact-class palette), the background solver worker and the explorer.
//! Only `commands` parses arguments; no library imports it.

pub mod bench;
pub mod commands;
pub mod error;
/// The painters and the figure request, a crate of their own for Python.
pub use hypoid_figure as figure;
/// Atomic writes, `.partial` files and locks, shared with the figures.
pub use hypoid_files as files;
mod lane;
pub mod map;
pub mod out;
pub mod palette;
pub mod reproduce;
pub mod shards;
pub mod tui;
pub mod worker;
