//! `hypoid bench`: times the sweep as a user runs it, checks its accuracy
//! against tighter tolerances, times the explorer's worker and what its
//! frames cost to draw.

use super::{CaseArgs, GridArgs, Run, SolveArgs, Which, load_case, settings, solve_sweeps};
use crate::bench as draw;
use crate::error::CliError;
use clap::Args;
use hypoid_core::{Params, Status, SweepPoint, SweepSettings};
use std::time::Instant;

type Result<T> = std::result::Result<T, CliError>;

/// A line of the report; a reader that went away ends it quietly, a full
/// disk is an error (exit 1), as for every other output.
fn say(line: String) -> Result<()> {
    crate::out::stdout(&(line + "\n"))
}

#[derive(Args, Debug)]
pub struct BenchCmd {
    #[command(flatten)]
    pub case: CaseArgs,
    #[command(flatten)]
    pub solve: SolveArgs,
    #[command(flatten)]
    pub grid: GridArgs,
    /// Runs to time, 1 to 1000; the fastest is reported.
    #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u32).range(1..=1000), allow_hyphen_values = true)]
    pub repeat: u32,
    /// Also solve at a 100× tighter tolerance and report the F RMS deviation
    /// where the up and down sweeps agree.
    #[arg(long)]
    pub check: bool,
    /// Also time the explorer's path: a parameter change submitted to the
    /// background worker until its first point arrives, and until the whole
    /// curve has (as when a key is pressed); and the basin map's key (`B`)
    /// at ω 0.91 until its first coarse map and its whole map arrive.
    #[arg(long)]
    pub latency: bool,
    /// Also time `hypoid continue` over the grid's range (every branch, its
    /// events located), one thread.
    #[arg(long = "continue")]
    pub continuation: bool,
    /// Also time the explorer's map of rk (`M`): a key that changes ζ, as
    /// the explorer sends it to its worker, until the map's coarse pass,
    /// its last row and its boundary curves arrive.
    #[arg(long)]
    pub map: bool,
    /// Also time drawing one frame of the explorer, per view (the response,
    /// pins, zoom with log y, the spectrum, ASCII, NO_COLOR, help), at
    /// 120×40 and 200×60, with the preset's own sweeps and trace.
    #[arg(long)]
    pub draw: bool,
}

impl Run for BenchCmd {
    fn run(&self) -> Result<()> {
        run_bench(self)
    }
}

fn run_bench(cmd: &BenchCmd) -> Result<()> {
    let (name, preset) = load_case(&cmd.case)?;
    let s = settings(&preset, &cmd.grid, &cmd.solve)?;
    let mut best = f64::INFINITY;
    let mut points = Vec::new();
    for _ in 0..cmd.repeat.max(1) {
        let t0 = Instant::now();
        points = solve_sweeps(&preset.params, &s, Which::Both);
        best = best.min(t0.elapsed().as_secs_f64());
    }
    let evals: u64 = points.iter().map(|p| p.work.rhs_evals).sum();
    let periods: u64 = points.iter().map(|p| u64::from(p.periods)).sum();
    let failed = points.iter().filter(|p| p.status != Status::Ok).count();
    let unsettled = points.iter().filter(|p| p.period.is_none()).count();
    say(format!("case          {name} ({})", preset.title))?;
    say(format!(
        "grid          ω {}..{} step {}, both directions: {} points",
        s.grid.from,
        s.grid.to,
        s.grid.step,
        points.len()
    ))?;
    say(format!(
        "wall (best of {}) {:.4} s on 2 threads",
        cmd.repeat.max(1),
        best
    ))?;
    say(format!(
        "rhs evals     {evals} ({:.0} per point)",
        evals as f64 / points.len() as f64
    ))?;
    say(format!(
        "periods       {periods} ({:.1} per point)",
        periods as f64 / points.len() as f64
    ))?;
    say(format!(
        "cpu per eval  {:.1} ns (wall × 2 threads / evals, upper bound)",
        best * 2.0 * 1e9 / evals as f64
    ))?;
    say(format!(
        "failed points {failed}, no period found {unsettled}"
    ))?;
    if cmd.continuation {
        continuation(&preset.params, &s, cmd.repeat.max(1))?;
    }
    if cmd.latency {
        latency(&preset.params, &s, cmd.repeat.max(1), false)?;
        if cmd.continuation {
            latency(&preset.params, &s, cmd.repeat.max(1), true)?;
        }
        basin_latency(&cmd.case.preset, &s, best, cmd.repeat.max(1))?;
    }
    if cmd.map {
        map_latency(&cmd.case.preset, cmd.repeat.max(1))?;
    }
    if cmd.draw {
        draw::run(&cmd.case.preset, cmd.repeat, say)?;
    }
    if cmd.check {
        let mut tight = s.clone();
        tight.tol.rtol /= 100.0;
        tight.tol.atol /= 100.0;
        tight.settle_tol /= 100.0;
        let reference = solve_sweeps(&preset.params, &tight, Which::Both);
        let (dev, at, compared) = agreement(&points, &reference);
        say(format!(
            "accuracy      max |ΔF rms|/F rms = {dev:.2e} at ω = {at} over {compared} points where up and down agree (reference: 100× tighter tolerances)"
        ))?;
    }
    Ok(())
}

/// Times jobs through the explorer's worker, each with rk nudged as an arrow
/// key would, from submission to the first point and to the last.
/// With `branches`, every job also asks for the continued branches, as the
/// explorer does while `C` shows them, and their arrival is timed too.
fn latency(params: &Params, s: &SweepSettings, repeat: u32, branches: bool) -> Result<()> {
    use crate::worker::{ContinuationJob, Curve, Output, Report, SweepJob, Worker};
    let worker = Worker::spawn();
    let (mut first, mut whole, mut continued) = (Vec::new(), Vec::new(), Vec::new());
    let n = s.grid.len();
    for g in 1..=u64::from(repeat) {
        let mut p = params.clone();
        p.rk += 0.01 * g as f64;
        let t0 = Instant::now();
        worker.submit(SweepJob {
            generation: g,
            settings: s.clone(),
            curves: vec![(Curve::Main, p.clone())],
            sampled: false,
        });
        if branches {
            worker.submit(ContinuationJob {
                generation: g,
                params: p,
                settings: s.clone(),
                through: None,
            });
        }
        let (mut got_first, mut finished, mut got_branches) = (None, 0, !branches);
        while finished < 2 || !got_branches {
            match worker.reports().recv() {
                Ok(Report { ticket, output }) if ticket.generation != g => drop(output),
                Ok(Report {
                    output: Output::Continuation { .. },
                    ..
                }) => {
                    got_branches = true;
                    continued.push(t0.elapsed().as_secs_f64() * 1e3);
                }
                Ok(Report {
                    output: Output::Point { .. },
                    ..
                }) => {
                    got_first.get_or_insert(t0.elapsed());
                }
                Ok(Report {
                    output: Output::Finished { .. } | Output::Failed { .. },
                    ..
                }) => finished += 1,
                Ok(_) => {}
                Err(_) => return Ok(()),
            }
        }
        first.push(got_first.unwrap_or_default().as_secs_f64() * 1e3);
        if !branches {
            whole.push(t0.elapsed().as_secs_f64() * 1e3);
        }
    }
    let stats = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        (v[v.len() / 2], v[v.len() - 1])
    };
    let (f_med, f_max) = stats(&mut first);
    if branches {
        let (c_med, c_max) = stats(&mut continued);
        say(format!(
            "worker        with the branches: first point {f_med:.2} ms median, {f_max:.2} ms max; branches {c_med:.1} ms median, {c_max:.1} ms max, over {repeat} jobs"
        ))?;
        return Ok(());
    }
    let (w_med, w_max) = stats(&mut whole);
    say(format!(
        "worker        first point {f_med:.2} ms median, {f_max:.2} ms max; whole curve ({n} points × 2) {w_med:.1} ms median, {w_max:.1} ms max, over {repeat} jobs"
    ))
}

/// The explorer's basin map (`B`) at ω 0.91 (table1-heavy's coexistence;
/// the grid's middle where the grid does not reach it), as a ratio to the
/// sweep timed above too.
fn basin_latency(preset: &str, s: &SweepSettings, sweep_s: f64, repeat: u32) -> Result<()> {
    let omega = if (s.grid.from..=s.grid.to).contains(&0.91) {
        0.91
    } else {
        f64::midpoint(s.grid.from, s.grid.to)
    };
    let draw::BasinLatency {
        first: (f, f_max),
        whole: (w, w_max),
        size: (np, nv),
    } = draw::basin_latency(preset, omega, repeat)?;
    let sweep = sweep_s * 1e3;
    say(format!(
        "basins        B at ω {omega}, {np}×{nv} cells, {} threads: first coarse map {f:.1} ms median ({f_max:.1} max, {:.2}× the sweep); whole map {w:.0} ms median ({w_max:.0} max, {:.1}× the sweep), over {repeat} keys",
        crate::worker::BASIN_THREADS,
        f / sweep,
        w / sweep
    ))
}

/// The explorer's map: each job a ζ nudge with the rk map shown, its
/// effects dispatched as the event loop does.
fn map_latency(preset: &str, repeat: u32) -> Result<()> {
    use crate::tui::app::App;
    use crate::tui::keys::Action;
    use crate::tui::rows::Row;
    use crate::worker::{Lane, Output, Report, Worker};
    let Ok(mut app) = App::load(preset) else {
        return Ok(());
    };
    let worker = Worker::spawn();
    crate::tui::dispatch(&worker, app.restart());
    let select = |app: &mut App, row: Row| {
        while app.row() != row {
            app.update(Action::Down);
        }
    };
    select(&mut app, Row::Param(hypoid_core::ParamId::Rk));
    crate::tui::dispatch(&worker, app.update(Action::Map));
    select(&mut app, Row::Param(hypoid_core::ParamId::Zeta));
    let (mut coarse, mut whole, mut curves) = (Vec::new(), Vec::new(), Vec::new());
    let ms = |t: Instant| t.elapsed().as_secs_f64() * 1e3;
    for k in 0..repeat {
        let key = if k % 2 == 0 {
            Action::Right
        } else {
            Action::Left
        };
        let effects = app.update(key);
        let t0 = Instant::now();
        crate::tui::dispatch(&worker, effects);
        let g = app.ticket(Lane::Map);
        let want = crate::tui::app::fill_order(crate::tui::rows::MAP_ROWS).1;
        let mut rows = 0;
        loop {
            match worker.reports().recv() {
                Ok(Report {
                    ticket,
                    output: Output::MapRow { .. },
                }) if ticket == g => {
                    rows += 1;
                    if rows == want {
                        coarse.push(ms(t0));
                    }
                }
                Ok(Report {
                    ticket,
                    output: Output::MapDone { .. },
                }) if ticket == g => whole.push(ms(t0)),
                Ok(Report {
                    ticket,
                    output: Output::MapBoundaries { .. },
                }) if ticket == g => {
                    curves.push(ms(t0));
                    break;
                }
                Ok(r) => {
                    app.on_report(r);
                }
                Err(_) => return Ok(()),
            }
        }
    }
    let med = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        (v[v.len() / 2], v[v.len() - 1])
    };
    let ((c, c_max), (w, w_max), (b, b_max)) =
        (med(&mut coarse), med(&mut whole), med(&mut curves));
    say(format!(
        "map           rk × ω, {} rows: coarse pass {c:.0} ms median, {c_max:.0} ms max; whole map {w:.0} ms median ({w_max:.0} max); with boundary curves {b:.0} ms median ({b_max:.0} max), over {repeat} keys",
        crate::tui::rows::MAP_ROWS
    ))
}

/// Largest relative F RMS deviation from a reference sweep, over the points
/// where both sweeps of both runs agree (away from the multi-valued regions,
/// where a tolerance change may move a jump by a grid step).
fn agreement(points: &[SweepPoint], reference: &[SweepPoint]) -> (f64, f64, usize) {
    let n = points.len() / 2;
    let (up, down) = points.split_at(n);
    let (rup, rdown) = reference.split_at(n);
    let mut worst = (0.0, f64::NAN, 0);
    for i in 0..n {
        let j = n - 1 - i;
        let (u, d, ru, rd) = (&up[i], &down[j], &rup[i], &rdown[j]);
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(1e-12);
        let agree = rel(u.metrics.f_rms, d.metrics.f_rms) < 1e-4
            && rel(ru.metrics.f_rms, rd.metrics.f_rms) < 1e-4;
        if !agree || u.period != Some(1) {
            continue;
        }
        worst.2 += 1;
        let dev = rel(u.metrics.f_rms, ru.metrics.f_rms);
        if dev > worst.0 {
            worst.0 = dev;
            worst.1 = u.omega;
        }
    }
    worst
}

/// Times every branch through the grid's range in ω (the sweeps that seed
/// them included, as `continue` runs them), best of `repeat`.
fn continuation(params: &Params, s: &SweepSettings, repeat: u32) -> Result<()> {
    use hypoid_core::{ContinuationSettings, Family, branches_complete};
    let cs = ContinuationSettings::over(s);
    let mut best = f64::INFINITY;
    let mut found = (Vec::new(), hypoid_core::Work::default());
    for _ in 0..repeat {
        let t0 = Instant::now();
        found = branches_complete(&Family::in_omega(params, cs), s, &|| false);
        best = best.min(t0.elapsed().as_secs_f64());
    }
    let (bs, work) = found;
    let points: usize = bs.iter().map(|b| b.points.len()).sum();
    let events: usize = bs.iter().map(|b| b.events.len()).sum();
    say(format!(
        "continue      {:.1} ms best of {repeat}: {} branches, {points} points, {events} events, {} rhs evals",
        best * 1e3,
        bs.len(),
        work.rhs_evals
    ))
}
