//! `figure --waterfall`: the order waterfall of one sweep of the case (the
//! up sweep unless --direction down), of F or p up to --orders; its flags
//! refused without it.

use super::{FigureCmd, Mode, finish};
use crate::commands::{SignalArg, Which, flag_value, top_order};
use crate::error::CliError;
use crate::figure::waterfall::{KEY, Waterfall};
use crate::figure::{Kind, short_title};
use clap::Args;
use hypoid_core::names::Named;
use hypoid_core::units::Scales;
use hypoid_core::waterfall::{TOP_ORDER, waterfall};
use hypoid_core::{Direction, Preset, SweepSettings};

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

/// A waterfall flag given to another figure.
pub(super) fn refused(cmd: &FigureCmd, mode: &Mode, what: &str) -> Result<(), CliError> {
    let a = &cmd.waterfall;
    if matches!(mode, Mode::Waterfall) {
        if a.direction == Some(Which::Both) {
            return Err(CliError::Input(
                "--direction both with --waterfall: one sweep a figure (up or down)".into(),
            ));
        }
        return Ok(());
    }
    let flags = [
        a.direction
            .map(|d| format!("--direction {}", flag_value(&d))),
        a.signal.map(|s| format!("--signal {}", flag_value(&s))),
        a.orders
            .map(|o| format!("--orders {}", hypoid_core::short(o))),
    ];
    match flags.into_iter().flatten().next() {
        Some(flag) => Err(CliError::Input(format!(
            "{flag} with {what}: only --waterfall draws a spectrum"
        ))),
        None => Ok(()),
    }
}

/// The waterfall of the case's sweep in the asked direction.
pub(super) fn draw(
    cmd: &FigureCmd,
    kind: Kind,
    preset: &Preset,
    s: &SweepSettings,
    units: Option<Scales>,
) -> Result<(), CliError> {
    let a = &cmd.waterfall;
    let dir = match a.direction {
        Some(Which::Down) => Direction::Down,
        _ => Direction::Up,
    };
    let signal = a.signal.unwrap_or(SignalArg::F);
    let top = a.orders.unwrap_or(TOP_ORDER);
    crate::out::stderr(&format!("solving the {} sweep", dir.name()));
    let lines = waterfall(&preset.params, s, &[dir], (signal.signal(), top));
    let name = match signal {
        SignalArg::F => "mesh force F",
        SignalArg::P => "transmission error p",
    };
    let fig = Waterfall {
        title: format!(
            "{}: order waterfall of the {name}, {} sweep",
            short_title(&preset.title),
            dir.name()
        ),
        signal: signal.signal(),
        units,
        grid: s.grid,
        top,
        lines,
    };
    let (w, h) = cmd.size;
    finish(cmd, kind, (w + KEY, h), &fig)
}
