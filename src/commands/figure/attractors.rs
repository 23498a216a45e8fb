//! `figure --basins W` and `figure --stability`: the case's sweeps and
//! branches solved, then the basins at W on the --p × --v grid (default: a
//! box around the motions known at W), or basin stability at every ω of
//! the grid from --samples random initial states; the flags of the box
//! and the samples refused where the figure drawn takes none.

use super::{FigureCmd, Mode, finish};
use crate::error::CliError;
use crate::figure::basins::{BasinMap, KEY};
use crate::figure::stability::{Stability, curves};
use crate::figure::{Kind, short_title};
use crate::reproduce::measure::bands;
use hypoid_core::basin::{BasinSettings, Census, Progress};
use hypoid_core::{Preset, SweepSettings, short};
use std::ops::ControlFlow;

/// Random initial states at each ω of basin stability, unless --samples.
pub const SAMPLES: usize = 300;

/// A box, sample or thread flag given to a figure that takes none.
pub(super) fn refused(cmd: &FigureCmd, mode: &Mode, what: &str) -> Result<(), CliError> {
    let r = &cmd.region;
    let boxed = matches!(mode, Mode::Basins(_) | Mode::Stability);
    let follow = (r.follow_periods != BasinSettings::default().max_periods)
        .then(|| format!("--follow-periods {}", r.follow_periods));
    let box_flags = [
        r.p.map(|_| "--p".to_string()),
        r.v.map(|_| "--v".to_string()),
        r.threads.map(|t| format!("--threads {t}")),
        follow,
    ];
    if !boxed && let Some(flag) = box_flags.into_iter().flatten().next() {
        return Err(CliError::Input(format!(
            "{flag} with {what}: only --basins and --stability follow initial states"
        )));
    }
    let sampled = [
        cmd.sample.samples.map(|n| format!("--samples {n}")),
        (cmd.sample.seed != 1).then(|| format!("--seed {}", cmd.sample.seed)),
    ];
    if !matches!(mode, Mode::Stability)
        && let Some(flag) = sampled.into_iter().flatten().next()
    {
        let why = if boxed {
            "the basin map is of the --p × --v grid's nodes"
        } else {
            "only --stability draws random initial states"
        };
        return Err(CliError::Input(format!("{flag} with {what}: {why}")));
    }
    Ok(())
}

fn basin_settings(cmd: &FigureCmd, s: &SweepSettings) -> BasinSettings {
    BasinSettings {
        sweep: s.clone(),
        max_periods: cmd.region.follow_periods,
        threads: cmd.region.threads(),
        early: true,
    }
}

/// The basin map at `omega`.
pub(super) fn basin_map(
    cmd: &FigureCmd,
    kind: Kind,
    preset: &Preset,
    s: &SweepSettings,
    omega: f64,
) -> Result<(), CliError> {
    if !(omega.is_finite() && omega > 0.0) {
        return Err(CliError::Input(format!(
            "--basins {}: ω must be > 0",
            short(omega)
        )));
    }
    crate::out::stderr("solving the sweeps and branches");
    let k = Census::new(&preset.params, s, &|| false);
    let (p, v) = k.box_at(omega);
    let boxes = (cmd.region.p.unwrap_or(p), cmd.region.v.unwrap_or(v));
    crate::out::stderr(&format!(
        "basins at ω = {}: {} × {} initial states",
        short(omega),
        boxes.0.len(),
        boxes.1.len()
    ));
    let mut quiet = Progress {
        cancel: &|| false,
        on_batch: &mut |_| ControlFlow::Continue(()),
    };
    let b = k.basins_at(&basin_settings(cmd, s), (omega, boxes), None, &mut quiet);
    let fig = BasinMap {
        title: format!(
            "{}: basins at ω = {}",
            short_title(&preset.title),
            short(omega)
        ),
        basins: &b,
    };
    let (w, h) = cmd.size;
    finish(cmd, kind, (w + KEY, h), &fig)
}

/// Basin stability over the grid of `s`.
pub(super) fn stability(
    cmd: &FigureCmd,
    kind: Kind,
    preset: &Preset,
    s: &SweepSettings,
) -> Result<(), CliError> {
    crate::out::stderr("solving the sweeps and branches");
    let k = Census::new(&preset.params, s, &|| false);
    let g = s.grid;
    let omegas: Vec<f64> = (0..g.len()).map(|i| g.omega(i)).collect();
    let (p, v) = k.box_over(g.to);
    let boxes = (cmd.region.p.unwrap_or(p), cmd.region.v.unwrap_or(v));
    let n = cmd.sample.samples.map_or(SAMPLES, |n| n as usize);
    let seed = cmd.sample.seed;
    crate::out::stderr(&format!(
        "basin stability at {} frequencies, {n} initial states each",
        omegas.len()
    ));
    let rows = k.stability(
        &basin_settings(cmd, s),
        (&omegas, boxes),
        (n, seed),
        &|| false,
        &mut |b| {
            let found = b.attractors.iter().filter(|a| a.kind.attracts()).count();
            crate::out::stderr(&format!("ω = {}: {found} attractor(s)", short(b.omega)));
            ControlFlow::Continue(())
        },
    );
    let fig = Stability {
        title: format!(
            "{}: basin stability ({n} initial states, seed {seed})",
            short_title(&preset.title)
        ),
        curves: curves(&rows, &k.branches, n),
        bands: bands(&k.up, &k.down)
            .iter()
            .map(|b| (b.from, b.to))
            .collect(),
        from: g.from,
        to: g.to,
        step: g.step,
    };
    finish(cmd, kind, cmd.size, &fig)
}
