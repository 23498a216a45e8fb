//! `hypoid map`: a map over ω and a second parameter, on the cores of one
//! machine or in shards across a cluster (joined by `hypoid merge`).

mod sink;

pub use sink::interrupted_note;

use super::{CaseArgs, GridArgs, Run, SolveArgs, Units, load_case, scales, settings};
use crate::error::{BadValue, CliError};
use clap::{Args, ValueEnum};
use hypoid_core::map::pool;
use hypoid_core::map::{self, Axis, Map, MapError, Shard};
use hypoid_core::{Status, Violation};
use sink::{Flow, Sink, Start, Target};
use std::ops::ControlFlow;
use std::path::PathBuf;

fn omega_axis(s: &str) -> Result<GridArgs, BadValue> {
    let (name, from, to, step) = map::parse_range(s)?;
    if name != "omega" {
        return Err(BadValue(format!(
            "`{s}`: the x axis is omega (omega=FROM:TO:STEP)"
        )));
    }
    // (checked here, so that the message names --x, not --from)
    hypoid_core::Grid { from, to, step }
        .validate()
        .map_err(|e| BadValue(Violation::joined(&e)))?;
    Ok(GridArgs {
        from: Some(from),
        to: Some(to),
        step: Some(step),
    })
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapFormat {
    Csv,
    Json,
}

fn columns_help() -> String {
    "Output: `#` lines saying what the map is of (program, axes, parameters,\n\
     settings, shard), then one CSV line per cell and direction: the y\n\
     parameter, then the columns of `hypoid sweep` (see `hypoid sweep --help`),\n\
     then hysteresis: whether the up and down sweeps differ at that ω (another\n\
     impact class, another period, or F RMS apart by more than 1e-3 relative;\n\
     empty where a point failed or neither found a period). Read it with\n\
     pandas.read_csv(f, comment='#'), numpy.loadtxt or gnuplot.\n\n\
     On a cluster: one shard per task (`--shard $SLURM_ARRAY_TASK_ID/16 -o\n\
     map.$SLURM_ARRAY_TASK_ID.csv`), then `hypoid merge map.*.csv -o map.csv`:\n\
     the merged map is byte for byte the map of one run."
        .into()
}

#[derive(Args, Debug)]
#[command(after_long_help = columns_help())]
pub struct MapCmd {
    #[command(flatten)]
    pub case: CaseArgs,
    /// The second parameter and its range, NAME=FROM:TO:STEP: one row per
    /// value, e.g. `rk=0.25:2:0.05` (angles in units of π).
    #[arg(long, value_name = "NAME=FROM:TO:STEP", value_parser = Axis::parse, allow_hyphen_values = true)]
    pub y: Axis,
    /// The frequency axis, omega=FROM:TO:STEP (default: the preset's grid).
    #[arg(long, value_name = "omega=FROM:TO:STEP", value_parser = omega_axis, allow_hyphen_values = true)]
    pub x: Option<GridArgs>,
    #[command(flatten)]
    pub solve: SolveArgs,
    /// Threads solving rows (default: every core). The output does not
    /// depend on it.
    #[arg(long, value_parser = clap::value_parser!(u16).range(1..=1024), allow_hyphen_values = true)]
    pub threads: Option<u16>,
    /// Compute only rows K, K+N, K+2N, … (0 <= K < N): one part of a map
    /// for `hypoid merge`.
    #[arg(long, value_name = "K/N", value_parser = Shard::parse)]
    pub shard: Option<Shard>,
    /// Continue an interrupted run to the same -o FILE: the whole rows in
    /// FILE.partial are kept (they must be of this very map).
    #[arg(long)]
    pub resume: bool,
    /// `si` adds the columns in physical units, each named with its unit
    /// (pinion_rpm, mesh_hz, f_rms_n, p_max_um, …); the preset needs a gear
    /// section (see `hypoid presets show automotive-light`).
    #[arg(long, value_enum, default_value = "model")]
    pub units: Units,
    /// csv (long format, streamed; shards and --resume) or json (axes,
    /// parameters and cells in one document).
    #[arg(long, short = 'f', value_enum, default_value = "csv")]
    pub format: MapFormat,
    /// Write to this file (`-`: standard output). A regular file appears only
    /// whole: rows go to FILE.partial, renamed to FILE at the end.
    #[arg(long, short = 'o')]
    pub output: Option<PathBuf>,
}

impl Run for MapCmd {
    fn run(&self) -> Result<(), CliError> {
        run_map(self)
    }
}

fn build(cmd: &MapCmd) -> Result<Map, CliError> {
    let (name, preset) = load_case(&cmd.case)?;
    let grid = cmd.x.clone().unwrap_or(GridArgs {
        from: None,
        to: None,
        step: None,
    });
    let y = cmd.y;
    Map::resolve(&name, preset, y, |preset| {
        Ok((
            settings(preset, &grid, &cmd.solve)?,
            scales(preset, cmd.units)?,
        ))
    })
    .map_err(|e| match e {
        MapError::Unsettable(e) => CliError::input_at(format!("--y {}=…", y.param.name()), e),
        MapError::Settings(e) => e,
        MapError::Axis(e) => CliError::Input(format!("--y {}", Violation::joined(&e))),
        MapError::Map(e) => e.into(),
    })
}

fn run_map(cmd: &MapCmd) -> Result<(), CliError> {
    let map = build(cmd)?;
    let shard = cmd.shard.unwrap_or(Shard::WHOLE);
    let json = cmd.format == MapFormat::Json;
    if json && (cmd.shard.is_some() || cmd.resume) {
        return Err(CliError::Input(
            "--shard and --resume write csv (-f csv), which merge reads".into(),
        ));
    }
    let rows = shard.rows(map.y.len());
    let meta = map.meta(shard);
    let header = map::header(&map);
    let head = if json {
        map::json_head(&map)
    } else {
        meta.iter().map(|l| format!("{l}\n")).collect::<String>() + &header
    };
    let target = sink::target(cmd.output.as_deref())?;
    if cmd.resume && !matches!(target, Target::Regular(_)) {
        return Err(CliError::Input(
            "--resume continues a file: give -o FILE".into(),
        ));
    }
    let (mut out, done, head_written) = match target {
        Target::Stdout => (Sink::Stdout, 0, false),
        Target::Device(p) => {
            let f = std::fs::OpenOptions::new()
                .write(true)
                .open(p)
                .map_err(|e| CliError::Other(format!("cannot open {}: {e}", p.display())))?;
            (Sink::Device(f), 0, false)
        }
        Target::Regular(p) => match sink::open_file(p, cmd.resume, &head, &meta, &header, &rows)? {
            Start::Whole => {
                crate::out::stderr(&format!("{} is already whole: nothing to do", p.display()));
                return Ok(());
            }
            Start::From(s, done, written) => (s, done, written),
        },
    };
    if !head_written && out.put(&head)? == Flow::Gone {
        return Ok(());
    }
    let threads = cmd.threads.map_or_else(
        || std::thread::available_parallelism().map_or(1, std::num::NonZero::get),
        usize::from,
    );
    let bar = progress(rows.len() as u64, done as u64);
    let mut failed = 0;
    let mut error = None;
    let mut first = done == 0;
    let name = format!("{}-map", crate::worker::THREAD_PREFIX);
    pool::solve_rows(&map, &rows[done..], threads, &name, &|| false, &mut |r,
                                                                           (
        up,
        down,
    )| {
        failed += up
            .iter()
            .chain(&down)
            .filter(|p| p.status != Status::Ok)
            .count();
        let mut text = if json {
            map::row_json(&map, r, &up, &down)
        } else {
            map::row_csv(&map, r, &up, &down)
        };
        if json && !std::mem::take(&mut first) {
            text.insert_str(0, ",\n");
        }
        bar.inc(1);
        match out.put(&text) {
            Ok(Flow::Go) => ControlFlow::Continue(()),
            Ok(Flow::Gone) => ControlFlow::Break(()),
            Err(e) => {
                error = Some(e);
                ControlFlow::Break(())
            }
        }
    });
    bar.finish_and_clear();
    if let Some(e) = error {
        return Err(e);
    }
    if json && out.put("\n]}\n")? == Flow::Gone {
        return Ok(());
    }
    out.finish()?;
    if failed > 0 {
        crate::out::stderr(&format!(
            "warning: {failed} point(s) failed to solve (status column); each sweep restarted from rest after them"
        ));
    }
    Ok(())
}

/// Rows done on standard error, where it is a terminal (indicatif hides
/// itself elsewhere).
fn progress(rows: u64, done: u64) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(rows);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{prefix} [{bar:30}] {pos}/{len} rows, {elapsed} elapsed, {eta} left",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    bar.set_prefix("map");
    bar.set_position(done);
    bar
}
