//! `hypoid waterfall`: the order spectrum of the mesh force or the
//! displacement at every point of the up and down sweeps, the NVH view.

use super::{
    CaseArgs, GridArgs, Run, SignalArg, SolveArgs, Units, Which, csv_with, emit, flag_value,
    load_case, scales, settings, top_order,
};
use crate::error::CliError;
use clap::{Args, ValueEnum};
use hypoid_core::export;
use hypoid_core::waterfall::{TOP_ORDER, waterfall};
use std::path::PathBuf;

/// Output format.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum LineFormat {
    Csv,
    Json,
}

#[derive(Args, Debug)]
#[command(
    after_long_help = "Columns: omega, direction, order (multiples of the mesh frequency: 1/m, 2/m, … for a period-m orbit), amplitude (one-sided, of F in k·b or p in b), period, kind; with --units si also frequency_hz, pinion_rpm, and amplitude_n (F) or amplitude_um (p).\n\nEach point's spectrum spans its steady state's whole period (m mesh periods for period m), or the measured window where no period was found; failed points have no rows."
)]
pub struct WaterfallCmd {
    #[command(flatten)]
    pub case: CaseArgs,
    #[command(flatten)]
    pub grid: GridArgs,
    #[command(flatten)]
    pub solve: SolveArgs,
    /// Sweep direction.
    #[arg(long, value_enum, default_value = "both")]
    pub direction: Which,
    /// The signal: the mesh force F or the displacement p.
    #[arg(long, value_enum, default_value = "f")]
    pub signal: SignalArg,
    /// Highest order of the mesh frequency, 1 to 40.
    #[arg(long, default_value_t = TOP_ORDER, allow_hyphen_values = true, value_parser = top_order)]
    pub orders: f64,
    #[arg(long, short = 'f', value_enum, default_value = "csv")]
    pub format: LineFormat,
    /// `si` adds `frequency_hz` (the order's frequency), `pinion_rpm` and
    /// `amplitude_n` (F) or `amplitude_um` (p); the preset needs a gear
    /// section.
    #[arg(long, value_enum, default_value = "model")]
    pub units: Units,
    /// CSV: begin with `# key: value` lines saying what made it.
    #[arg(long)]
    pub meta: bool,
    /// Write to this file instead of standard output (`-`: standard
    /// output); a regular file is replaced atomically.
    #[arg(long, short = 'o')]
    pub output: Option<PathBuf>,
}

impl Run for WaterfallCmd {
    fn run(&self) -> Result<(), CliError> {
        let (_, preset) = load_case(&self.case)?;
        let s = settings(&preset, &self.grid, &self.solve)?;
        let units = scales(&preset, self.units)?;
        let signal = self.signal.signal();
        let dirs = self.direction.directions();
        let lines = waterfall(&preset.params, &s, dirs, (signal, self.orders));
        let mut meta = export::Meta::new(&self.case.preset, &preset.title, &preset.params, &s);
        meta.extra = Some(serde_json::json!({
            "signal": flag_value(&self.signal),
            "orders": self.orders,
        }));
        let text = match self.format {
            LineFormat::Csv => csv_with(
                &meta,
                self.meta,
                export::waterfall_csv(&lines, signal, units.as_ref()),
            ),
            LineFormat::Json => export::waterfall_json(&lines, signal, units.as_ref(), &meta),
        };
        emit(&self.output, &text)
    }
}
