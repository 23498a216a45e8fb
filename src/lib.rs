//! The shells of `hypoid` around its numeric core ([`hypoid_core`]): the
//! headless command line, the background solver worker and the explorer.

pub mod bench;
pub mod cli;
pub mod continuation;
pub mod figure;
mod lane;
pub mod map;
pub mod out;
pub mod reproduce;
pub mod trace;
pub mod tui;
pub mod worker;
