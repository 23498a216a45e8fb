//! `hypoid basins`: every node of a grid of initial states labelled by the
//! attractor it settles on, whole or in shards of v rows for `hypoid merge`.

use super::basin_case::{self, bar, check_omega};
use super::{BoxArgs, CaseArgs, Run, emit};
use crate::error::CliError;
use clap::{Args, ValueEnum};
use hypoid_core::basin::{Basins, MAX_CELLS, Progress, basins_extra, span_text, too_many_cells};
use hypoid_core::map::{SHARD_LINE, Shard};
use hypoid_core::{Grid, export};
use std::ops::ControlFlow;
use std::path::PathBuf;

pub const LONG: &str =
    "Each node (p0, p0') of a grid of initial states at phase 0, labelled by the \
attractor its trajectory settles on: cell mapping with early termination (a trajectory stops as \
soon as it enters a cell already labelled or the Floquet neighbourhood of a known stable orbit, \
and every cell it passed through takes its label). Label -1: no attractor within the budget; -2: \
diverged. Computed coarse to fine (progress on standard error); the result does not depend on \
--threads.

Example: hypoid basins --preset fig03 --omega 0.85 --p -2:8:0.05 --v -6:6:0.05 -o basins.csv";

fn columns_help() -> String {
    "Output (csv): `#` lines saying what made it (program, preset, ω, the grid, parameters, \
     settings), one `# attractor: {json}` line per attractor (its row as `hypoid attractors` writes \
     it, with its strobe points), then one line per node, v outer and p inner: p0, v0, attractor \
     (the id), period, impact, f_rms (of the attractor reached), periods (how many periods the \
     trajectory took; 0: it started in a labelled cell). Read it with pandas.read_csv(f, \
     comment='#'). JSON: {meta, attractors, cells}.\n\n\
     On a cluster: `--shard K/N -o basins.K.csv` computes the v rows K, K+N, …; `hypoid merge \
     basins.*.csv -o basins.csv` joins them, matching the attractors across shards (the same \
     period and cycle, or overlapping clouds) and numbering them once."
        .into()
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum BasinFormat {
    Csv,
    Json,
}

#[derive(Args, Debug)]
#[command(after_long_help = columns_help())]
pub struct BasinsCmd {
    #[command(flatten)]
    pub case: CaseArgs,
    /// The frequency ω (> 0).
    #[arg(long, allow_hyphen_values = true)]
    pub omega: f64,
    #[command(flatten)]
    pub region: BoxArgs,
    /// Compute only the v rows K, K+N, K+2N, … (0 <= K < N): one part of
    /// the basins for `hypoid merge` (csv only).
    #[arg(long, value_name = "K/N", value_parser = Shard::parse)]
    pub shard: Option<Shard>,
    /// csv (one line per node, after `#` lines) or json ({meta,
    /// attractors, cells}).
    #[arg(long, short = 'f', value_enum, default_value = "csv")]
    pub format: BasinFormat,
    /// Write to this file instead of standard output (`-`: standard
    /// output); a regular file appears only whole, and not at all if the
    /// run is stopped.
    #[arg(long, short = 'o')]
    pub output: Option<PathBuf>,
}

impl Run for BasinsCmd {
    fn run(&self) -> Result<(), CliError> {
        run_basins(self)
    }
}

/// The shard's v rows as a grid of their own (`None`: the shard has none).
fn shard_rows(v: &Grid, rows: &[usize], n: usize) -> Option<Grid> {
    let (&first, &last) = (rows.first()?, rows.last()?);
    Some(Grid {
        from: v.omega(first),
        to: v.omega(last),
        step: v.step * n as f64,
    })
}

/// Refuses a run of more than [`MAX_CELLS`] nodes (before any work).
fn check_size(p: &Grid, v: &Grid, shard: Shard) -> Result<(), CliError> {
    if let Some(cells) = too_many_cells(p, shard.rows(v.len()).len()) {
        let part = if shard.n > 1 {
            format!(" in shard {}/{}", shard.k, shard.n)
        } else {
            String::new()
        };
        return Err(CliError::Input(format!(
            "--p {} × --v {}: {cells} cells{part}, more than the limit of {MAX_CELLS}; take coarser steps, or more shards (--shard K/N)",
            span_text(p),
            span_text(v)
        )));
    }
    Ok(())
}

fn run_basins(cmd: &BasinsCmd) -> Result<(), CliError> {
    check_omega("--omega", cmd.omega)?;
    let shard = cmd.shard.unwrap_or(Shard::WHOLE);
    if cmd.format == BasinFormat::Json && cmd.shard.is_some() {
        return Err(CliError::Input(
            "--shard writes csv (-f csv), which merge reads".into(),
        ));
    }
    if let (Some(p), Some(v)) = (cmd.region.p, cmd.region.v) {
        check_size(&p, &v, shard)?;
    }
    let case = basin_case::load(&cmd.case)?;
    let omega = cmd.omega;
    let census = case.census((omega, omega));
    let orbits = census.orbits_at(omega);
    let (p, v) = census.box_for(omega, (cmd.region.p, cmd.region.v), &orbits);
    check_size(&p, &v, shard)?;
    let rows = shard.rows(v.len());
    let s = case.settings(&cmd.region);
    let mut found = Basins {
        omega,
        p,
        v,
        attractors: Vec::new(),
        cells: Vec::new(),
        done: 0,
        work: hypoid_core::Work::default(),
    };
    if let Some(part) = shard_rows(&v, &rows, shard.n) {
        let progress = bar("basins", (p.len() * rows.len()) as u64, "cells");
        let mut on_batch = |b: &Basins| {
            progress.set_position(b.done as u64);
            ControlFlow::Continue(())
        };
        let mut watch = Progress {
            cancel: &|| false,
            on_batch: &mut on_batch,
        };
        found = census.basins_among(&s, (omega, (p, part)), &orbits, None, &mut watch);
        progress.finish_and_clear();
        // the whole grid's v, to the last digit, whatever the shard's step
        for (k, c) in found.cells.iter_mut().enumerate() {
            c.v0 = v.omega(rows[k / p.len()]);
        }
        found.v = v;
    }
    let lines = [
        ("omega", omega.to_string()),
        ("p", span_text(&p)),
        ("v", span_text(&v)),
        ("follow_periods", s.max_periods.to_string()),
    ];
    let text = match cmd.format {
        BasinFormat::Csv => {
            let mut head = case.head("basins", &lines);
            head.extend(found.attractors.iter().map(export::attractor_line));
            if shard.n > 1 {
                head.push(format!("{SHARD_LINE}{}/{}", shard.k, shard.n));
            }
            head.iter().map(|l| format!("{l}\n")).collect::<String>() + &export::basins_csv(&found)
        }
        BasinFormat::Json => {
            let mut meta = export::Meta::new(
                &case.name,
                &case.preset.title,
                &case.preset.params,
                &s.sweep,
            );
            meta.extra = Some(basins_extra(omega, (p, v), s.max_periods));
            export::basins_json(&found, &meta)
        }
    };
    emit(&cmd.output, &text)
}
