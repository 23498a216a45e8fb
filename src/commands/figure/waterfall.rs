//! `figure --waterfall`'s flags: the order waterfall of one sweep of the
//! case (the up sweep unless --direction down), of F or p up to --orders
//! (the figure crate refuses them without --waterfall).

use crate::commands::{SignalArg, Which, top_order};
use clap::Args;

#[derive(Args, Debug)]
pub struct WaterfallArgs {
    /// Draw the order waterfall instead: each point's spectrum of F (or
    /// p) by order of the mesh frequency, in dB below the largest line.
    #[arg(long = "waterfall")]
    pub on: bool,
    /// The waterfall's sweep: up (default) or down; one sweep a figure.
    #[arg(long, value_enum)]
    pub direction: Option<Which>,
    /// The waterfall's signal: the mesh force F (default) or the
    /// displacement p, the dynamic transmission error.
    #[arg(long, value_enum)]
    pub signal: Option<SignalArg>,
    /// The waterfall's top order of the mesh frequency, 1 to 40 (default 6).
    #[arg(long, allow_hyphen_values = true, value_parser = top_order)]
    pub orders: Option<f64>,
}
