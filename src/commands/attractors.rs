//! `hypoid attractors`: the census at one frequency, every attractor of the
//! stroboscopic map in a box of initial states with its basin's share, and
//! the unstable orbits continuation finds there.

use super::basin_case::{self, bar, check_omega};
use super::{BoxArgs, CaseArgs, Format, Run, SampleArgs, csv_with, emit};
use crate::error::CliError;
use clap::Args;
use hypoid_core::basin::{Progress, attractors_extra};
use hypoid_core::export;
use std::ops::ControlFlow;
use std::path::PathBuf;

pub const LONG: &str =
    "Every attractor of the stroboscopic map at phase 0 within a box of initial \
states (p0, p0'): periodic orbits Newton-refined with their least period, multipliers and impact \
class; chaotic or quasi-periodic ones with their largest Lyapunov exponent and metrics averaged \
over their strobe cloud. Each with the share of initial states that settle on it (fraction, \
fraction_se = √(f(1−f)/N)), from the grid's nodes (--p, --v) or from --samples random states \
(--seed: the same states on any number of threads). The unstable orbits continuation finds at ω \
follow, kind saddle or unstable, fraction 0: a saddle's stable manifold is the basins' boundary.

Without --p/--v the box is drawn around the motions the sweeps and continuation know at ω.

Example: hypoid attractors --preset fig03 --omega 0.85 -f table";

fn columns_help() -> String {
    "Columns: id, kind (periodic, chaotic, quasi_periodic, saddle, unstable), period, impact, the \
     metrics of `hypoid sweep` (over one cycle of an orbit, averaged over a cloud), x0_p, x0_v (a \
     state on it at phase 0), max_multiplier, lyapunov, fraction, fraction_se, branch (the \
     continuation branch it lies on, as `hypoid continue` numbers them)."
        .into()
}

#[derive(Args, Debug)]
#[command(after_long_help = columns_help())]
pub struct AttractorsCmd {
    #[command(flatten)]
    pub case: CaseArgs,
    /// The frequency ω (> 0).
    #[arg(long, allow_hyphen_values = true)]
    pub omega: f64,
    #[command(flatten)]
    pub region: BoxArgs,
    #[command(flatten)]
    pub draw: SampleArgs,
    /// One row per attractor (csv, json) or aligned columns (table).
    #[arg(long, short = 'f', value_enum, default_value = "csv")]
    pub format: Format,
    /// CSV: begin with `# key: value` lines saying what made it; JSON
    /// always carries them as `meta`.
    #[arg(long)]
    pub meta: bool,
    /// Write to this file instead of standard output (`-`: standard
    /// output); a regular file is replaced atomically.
    #[arg(long, short = 'o')]
    pub output: Option<PathBuf>,
}

impl Run for AttractorsCmd {
    fn run(&self) -> Result<(), CliError> {
        run_attractors(self)
    }
}

fn run_attractors(cmd: &AttractorsCmd) -> Result<(), CliError> {
    check_omega("--omega", cmd.omega)?;
    let case = basin_case::load(&cmd.case)?;
    let omega = cmd.omega;
    let census = case.census((omega, omega));
    let orbits = census.orbits_at(omega);
    let (p, v) = census.box_for(omega, (cmd.region.p, cmd.region.v), &orbits);
    let s = case.settings(&cmd.region);
    let draw = cmd.draw.samples.map(|n| (n, cmd.draw.seed));
    let cells = draw.map_or(p.len() * v.len(), |d| d.0 as usize);
    let progress = bar("attractors", cells as u64, "initial states");
    let mut on_batch = |b: &hypoid_core::basin::Basins| {
        progress.set_position(b.done as u64);
        ControlFlow::Continue(())
    };
    let mut watch = Progress {
        cancel: &|| false,
        on_batch: &mut on_batch,
    };
    let drawn = draw.map(|(n, seed)| (n as usize, seed));
    let found = census.basins_among(&s, (omega, (p, v)), &orbits, drawn, &mut watch);
    progress.finish_and_clear();
    let mut meta = export::Meta::new(
        &case.name,
        &case.preset.title,
        &case.preset.params,
        &s.sweep,
    );
    meta.extra = Some(attractors_extra(omega, (p, v), draw, s.max_periods));
    let text = match cmd.format {
        Format::Csv => csv_with(&meta, cmd.meta, export::attractors_csv(&found.attractors)),
        Format::Json => export::attractors_json(&found.attractors, &meta),
        Format::Table => export::attractors_table(&found.attractors),
    };
    emit(&cmd.output, &text)?;
    let lost = found.cells.iter().filter(|c| c.attractor < 0).count();
    if lost > 0 {
        crate::out::stderr(&format!(
            "note: {lost} of {} initial states reached no attractor within the budget or diverged",
            found.cells.len()
        ));
    }
    Ok(())
}
