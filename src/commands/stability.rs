//! `hypoid stability`: basin stability along ω, each attractor's share of
//! the same random initial states at every frequency of a grid, attractors
//! followed by the continuation branch they lie on.

use super::basin_case::{self, bar};
use super::{BoxArgs, CaseArgs, Format, GridArgs, Run, emit};
use crate::error::CliError;
use clap::Args;
use hypoid_core::basin::{self, Basins, span_text, stability_extra};
use hypoid_core::map::{SHARD_LINE, Shard};
use hypoid_core::{Direction, Grid, export};
use std::ops::ControlFlow;
use std::path::PathBuf;

/// Random initial states at each ω by default.
const SAMPLES: u64 = 1000;

pub const LONG: &str =
    "At every ω of a grid, the share of random initial states (the same states at \
every ω, drawn from one box with --seed) that settles on each attractor, with its standard error \
√(f(1−f)/N). Attractors are followed along ω by the continuation branch they lie on (column \
branch, as `hypoid continue` numbers them), not by distance: the curve of the probability of \
double-sided impact against speed.

Without --p/--v the box holds every motion the sweeps know over the range.

Example: hypoid stability --preset fig03 --from 0.6 --to 1.0 --step 0.01 -f table";

fn columns_help() -> String {
    "Output (csv): `#` lines saying what made it (program, preset, the ω grid, box, samples, seed, \
     parameters, settings), then one line per attractor per ω: omega, attractor (its id at that ω), \
     kind, period, impact, the metrics of `hypoid sweep`, x0_p, x0_v, max_multiplier, lyapunov, \
     fraction, fraction_se, branch. JSON: {meta, points}.\n\n\
     On a cluster: `--shard K/N -o stability.K.csv` computes the frequencies K, K+N, …; `hypoid \
     merge stability.*.csv -o stability.csv` joins them into the file of one run, byte for byte."
        .into()
}

#[derive(Args, Debug)]
#[command(after_long_help = columns_help())]
pub struct StabilityCmd {
    #[command(flatten)]
    pub case: CaseArgs,
    #[command(flatten)]
    pub grid: GridArgs,
    #[command(flatten)]
    pub region: BoxArgs,
    /// Random initial states at each ω.
    #[arg(long, default_value_t = SAMPLES, value_parser = clap::value_parser!(u64).range(hypoid_core::basin::SAMPLES), allow_hyphen_values = true)]
    pub samples: u64,
    /// Seed of the random initial states: the same seed, the same states,
    /// on any number of threads.
    #[arg(long, default_value_t = 1, allow_hyphen_values = true)]
    pub seed: u64,
    /// Compute only the frequencies K, K+N, K+2N, … of the grid (0 <= K <
    /// N): one part for `hypoid merge` (csv only).
    #[arg(long, value_name = "K/N", value_parser = Shard::parse)]
    pub shard: Option<Shard>,
    /// One row per attractor per ω (csv, json) or aligned columns (table).
    #[arg(long, short = 'f', value_enum, default_value = "csv")]
    pub format: Format,
    /// Write to this file instead of standard output (`-`: standard
    /// output); a regular file appears only whole, and not at all if the
    /// run is stopped.
    #[arg(long, short = 'o')]
    pub output: Option<PathBuf>,
}

impl Run for StabilityCmd {
    fn run(&self) -> Result<(), CliError> {
        run_stability(self)
    }
}

/// The ω grid: the preset's, or --from/--to/--step, checked.
fn omega_grid(case: &basin_case::BasinCase, g: &GridArgs) -> Result<Grid, CliError> {
    let flag = |f: &str| format!("--{f}");
    basin::omega_grid(case.sweep.grid, (g.from, g.to, g.step), flag)
        .map_err(|e| CliError::Input(e.message(flag)))
}

fn run_stability(cmd: &StabilityCmd) -> Result<(), CliError> {
    let case = basin_case::load(&cmd.case)?;
    let grid = omega_grid(&case, &cmd.grid)?;
    let shard = cmd.shard.unwrap_or(Shard::WHOLE);
    if cmd.format != Format::Csv && cmd.shard.is_some() {
        return Err(CliError::Input(
            "--shard writes csv (-f csv), which merge reads".into(),
        ));
    }
    let all = grid.omegas(Direction::Up);
    let omegas: Vec<f64> = shard.rows(all.len()).into_iter().map(|i| all[i]).collect();
    let census = case.census((grid.from, grid.to));
    // one box for the whole range: the same initial states at every ω
    let (p, v) = census.box_along(&grid, (cmd.region.p, cmd.region.v));
    let s = case.settings(&cmd.region);
    let progress = bar("stability", omegas.len() as u64, "frequencies");
    let mut on_omega = |_: &Basins| {
        progress.inc(1);
        ControlFlow::Continue(())
    };
    let draw = (cmd.samples as usize, cmd.seed);
    let rows = census.stability(&s, (&omegas, (p, v)), draw, &|| false, &mut on_omega);
    progress.finish_and_clear();
    let lines = [
        (
            "omega",
            format!(
                "{}:{}:{} ({} points)",
                grid.from,
                grid.to,
                grid.step,
                grid.len()
            ),
        ),
        ("p", span_text(&p)),
        ("v", span_text(&v)),
        ("samples", cmd.samples.to_string()),
        ("seed", cmd.seed.to_string()),
        ("follow_periods", s.max_periods.to_string()),
    ];
    let text = match cmd.format {
        Format::Csv => {
            let mut head = case.head("stability", &lines);
            if shard.n > 1 {
                head.push(format!("{SHARD_LINE}{}/{}", shard.k, shard.n));
            }
            head.iter().map(|l| format!("{l}\n")).collect::<String>()
                + &export::stability_csv(&rows)
        }
        Format::Json => {
            let mut meta = export::Meta::new(
                &case.name,
                &case.preset.title,
                &case.preset.params,
                &s.sweep,
            );
            let draw = (cmd.samples, cmd.seed);
            meta.extra = Some(stability_extra(&grid, (p, v), draw, s.max_periods));
            export::stability_json(&rows, &meta)
        }
        Format::Table => export::stability_table(&rows),
    };
    emit(&cmd.output, &text)
}
