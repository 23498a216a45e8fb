//! What `hypoid bench --draw` measures: what a frame of the explorer costs to draw, per
//! view, with the preset's real sweeps (and its LTV counterpart's) and trace: the cost a key pays after
//! its data are in (the solve is timed by `--latency`).

use crate::error::CliError;
use crate::tui::app::{App, TraceState};
use crate::tui::keys::Action;
use crate::tui::term::Caps;
use crate::tui::theme::Theme;
use crate::tui::ui;
use crate::worker::{Curve, Lane, Output, Report, Spectra};
use hypoid_core::waterfall::SAMPLES_PER_PERIOD;
use hypoid_core::{Direction, Status};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use std::time::Instant;

/// Both sweeps of `curve` (of `p`) solved as the worker solves them, each
/// point reported to `app` with its spectra.
fn deliver(app: &mut App, curve: Curve, p: &hypoid_core::Params) {
    let s = app.setup.settings.clone();
    let (up, down) =
        hypoid_core::collect_both_sampled(p, &s, SAMPLES_PER_PERIOD, hypoid_core::Until::NEVER);
    for (point, steady) in up.into_iter().chain(down) {
        let ticket = app.ticket(Lane::Solve);
        let spectra = Spectra::of(p, &s, &point, steady.as_ref());
        app.on_report(Report {
            ticket,
            output: Output::Point {
                curve,
                point,
                spectra,
            },
        });
    }
}

/// The preset's explorer with both sweeps and the cursor's trace solved.
fn solved(preset: &str) -> Result<App, CliError> {
    // the explorer's loader speaks in text (src/tui is not this layer's)
    let mut app = App::load(preset)?;
    app.restart();
    let (s, p) = (app.setup.settings.clone(), app.setup.params.clone());
    deliver(&mut app, Curve::Main, &p);
    let at = app.cursor_omega();
    if let Ok((_, trace)) = hypoid_core::trace(&p, &s, at, None, 4, 96, &|| false) {
        app.results.trace = TraceState::Ready {
            direction: Direction::Up,
            trace,
        };
    }
    Ok(app)
}

/// Median and slowest of `repeat` draws of `app` at `w`×`h`, in ms.
fn time(app: &App, theme: &Theme, (w, h): (u16, u16), repeat: u32) -> (f64, f64) {
    let mut t = Terminal::new(TestBackend::new(w, h)).expect("a test backend");
    let mut ms: Vec<f64> = (0..repeat.max(3))
        .map(|_| {
            let t0 = Instant::now();
            let _ = t.draw(|f| ui::draw(f, app, theme));
            t0.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    ms.sort_by(f64::total_cmp);
    (ms[ms.len() / 2], ms[ms.len() - 1])
}

/// `say` writes a line of the report; its error (a full disk) ends the run.
pub fn run(
    preset: &str,
    repeat: u32,
    say: impl Fn(String) -> Result<(), CliError>,
) -> Result<(), CliError> {
    let mut app = solved(preset)?;
    let failed = app
        .results
        .main
        .points()
        .iter()
        .filter(|p| p.status != Status::Ok)
        .count();
    let caps = Caps {
        unicode: true,
        colors256: true,
    };
    let colour = Theme::for_terminal(caps, false, false);
    let mut views: Vec<(&str, App, Theme)> = Vec::new();
    let mut with = |name, f: &dyn Fn(&mut App), theme: &Theme| {
        let mut a = solved(preset).expect("loaded once already");
        f(&mut a);
        views.push((name, a, theme.clone()));
    };
    with("response", &|_| {}, &colour);
    with(
        "4 pins",
        &|a| {
            for k in 0..4 {
                a.setup.params.rk += 0.01 * f64::from(k);
                a.update(Action::Pin);
            }
        },
        &colour,
    );
    with(
        "zoomed, log y",
        &|a| {
            a.update(Action::ZoomIn);
            a.update(Action::LogY);
        },
        &colour,
    );
    with(
        "LTV beside",
        &|a| {
            a.chart.show_ltv = true;
            let p = a.setup.params.ltv_counterpart();
            deliver(a, Curve::Ltv, &p);
        },
        &colour,
    );
    with(
        "spectrum",
        &|a| {
            a.update(Action::Spectrum);
        },
        &colour,
    );
    with("ASCII", &|_| {}, &Theme::for_terminal(caps, true, false));
    with("NO_COLOR", &|_| {}, &Theme::for_terminal(caps, false, true));
    app.update(Action::Help);
    views.push(("help", app, colour));
    say(format!(
        "draw          {preset}: {failed} failed points; median / slowest of {} frames, ms",
        repeat.max(3)
    ))?;
    for (name, a, theme) in &views {
        let small = time(a, theme, (120, 40), repeat);
        let big = time(a, theme, (200, 60), repeat);
        say(format!(
            "  {name:<14} 120×40 {:.2} / {:.2}   200×60 {:.2} / {:.2}",
            small.0, small.1, big.0, big.1
        ))?;
    }
    Ok(())
}

/// The basin key's timings: (median, slowest) in ms to the first coarse
/// map and to the whole map, and the grid's nodes (p, v).
pub struct BasinLatency {
    pub first: (f64, f64),
    pub whole: (f64, f64),
    pub size: (usize, usize),
}

/// What `hypoid bench --latency` measures of the basin map (`B`): the
/// explorer at 120×40 with the preset's real sweeps and the cursor at
/// `omega`, the key's job on the real worker, from its submission to the
/// first snapshot that names an attractor (the coarse map), and to the
/// whole map; medians and slowest of `repeat` keys, in ms, and the grid.
pub fn basin_latency(preset: &str, omega: f64, repeat: u32) -> Result<BasinLatency, CliError> {
    use crate::worker::Worker;
    let mut app = solved(preset)?;
    app.update(Action::Focus);
    while app.cursor_omega() < omega - 1e-9 && app.chart.cursor + 1 < app.grid_len() {
        app.update(Action::Right);
    }
    // one frame, so that the map is sized to the chart as on screen
    let mut t = Terminal::new(TestBackend::new(120, 40)).expect("a test backend");
    let theme = Theme::color();
    let _ = t.draw(|f| ui::draw(f, &app, &theme));
    let worker = Worker::spawn();
    let (mut first, mut whole, mut size) = (Vec::new(), Vec::new(), (0, 0));
    for _ in 0..repeat.max(1) {
        app.results.basins = None;
        let effects = app.update(Action::Basins);
        let t0 = Instant::now();
        crate::tui::dispatch(&worker, effects);
        let ticket = app.ticket(Lane::Basin);
        let mut got_first = None;
        loop {
            let Ok(report) = worker.reports().recv() else {
                return Ok(BasinLatency {
                    first: (0.0, 0.0),
                    whole: (0.0, 0.0),
                    size,
                });
            };
            if report.ticket != ticket {
                continue;
            }
            if let Output::Basins { basins, done, .. } = &report.output {
                if got_first.is_none() && basins.attractors.iter().any(|a| a.kind.attracts()) {
                    got_first = Some(t0.elapsed());
                }
                size = (basins.p.len(), basins.v.len());
                if *done {
                    whole.push(t0.elapsed().as_secs_f64() * 1e3);
                    break;
                }
            } else if let Output::BasinsFailed(_) = report.output {
                break;
            }
        }
        first.push(got_first.unwrap_or_default().as_secs_f64() * 1e3);
    }
    let stats = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        (v[v.len() / 2], v[v.len() - 1])
    };
    Ok(BasinLatency {
        first: stats(&mut first),
        whole: stats(&mut whole),
        size,
    })
}
