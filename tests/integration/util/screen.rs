//! Drawing the explorer into ratatui's TestBackend, with both sweeps
//! solved synthetically, for the render tests.
#![allow(dead_code)]

use super::common::template;
use hypoid::tui::app::{App, TraceState};
use hypoid::tui::theme::Theme;
use hypoid::tui::ui;
use hypoid::worker::{Curve, Lane, Output, Report, Spectra};
use hypoid_core::Trace;
use hypoid_core::spectrum::{Signal, uniform_spectrum};
use hypoid_core::waterfall::SAMPLES_PER_PERIOD;
use hypoid_core::{Direction, Impact, Metrics, Status, SweepPoint};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;
use std::sync::Arc;

pub fn text(buf: &Buffer) -> String {
    let w = buf.area.width as usize;
    let cells = &buf.content;
    cells
        .chunks(w)
        .map(|row| {
            row.iter()
                .map(ratatui::buffer::Cell::symbol)
                .collect::<String>()
        })
        .collect::<Vec<_>>()
        .join("\n")
}

pub fn render(app: &App, theme: &Theme, w: u16, h: u16) -> Buffer {
    let mut t = Terminal::new(TestBackend::new(w, h)).unwrap();
    t.draw(|f| ui::draw(f, app, theme)).unwrap();
    t.backend().buffer().clone()
}

pub fn point(dir: Direction, index: usize, omega: f64, f_rms: f64, impact: Impact) -> SweepPoint {
    SweepPoint {
        index,
        omega,
        direction: dir,
        metrics: Metrics {
            f_rms,
            p_min: 0.0,
            ..Metrics::NAN
        },
        impact,
        status: Status::Ok,
        ..template()
    }
}

/// The preset with both sweeps solved synthetically: a resonance peak, the
/// impact class changing along it, every point with [`synthetic_spectra`].
pub fn solved_app() -> App {
    let mut app = App::load("table1-heavy").unwrap();
    app.restart();
    let grid = app.setup.settings.grid;
    let n = grid.len();
    let spectra = synthetic_spectra();
    for dir in [Direction::Up, Direction::Down] {
        for k in 0..n {
            let i = if dir == Direction::Up { k } else { n - 1 - k };
            let w = grid.omega(i);
            let peak = 1.0 / ((1.0 - w * w).powi(2) + 0.04).sqrt();
            let impact = match peak {
                p if p > 3.0 => Impact::Double,
                p if p > 1.5 => Impact::Single,
                _ => Impact::None,
            };
            let bump = if dir == Direction::Down { 0.3 } else { 0.0 };
            let p = point(dir, k, w, peak + bump, impact);
            deliver_with(&mut app, [p], Some(&spectra));
        }
        finish(&mut app, dir, n, 123);
    }
    let t: Vec<f64> = (0..200).map(|i| f64::from(i) * 0.1).collect();
    app.results.trace = TraceState::Ready {
        direction: Direction::Up,
        trace: Trace {
            omega: 1.0,
            d: 1.0,
            p: t.iter().map(|t| 1.5 + 2.0 * t.sin()).collect(),
            v: t.iter().map(|t| 2.0 * t.cos()).collect(),
            f: t.iter().map(|_| 0.0).collect(),
            t,
        },
    };
    app
}

/// The points reported to the explorer as its worker's main sweeps would
/// (without spectra).
pub fn deliver(app: &mut App, points: impl IntoIterator<Item = SweepPoint>) {
    deliver_with(app, points, None);
}

/// The points reported, each solved one with `spectra`.
pub fn deliver_with(
    app: &mut App,
    points: impl IntoIterator<Item = SweepPoint>,
    spectra: Option<&Arc<Spectra>>,
) {
    for point in points {
        app.on_report(Report {
            ticket: app.ticket(Lane::Solve),
            output: Output::Point {
                curve: Curve::Main,
                point,
                spectra: spectra.filter(|_| point.status == Status::Ok).cloned(),
            },
        });
    }
}

/// The spectra of `p = 1.5 + 2 sin(ωt)`, `F = 0` over a period (the trace
/// [`solved_app`] puts in place: mean 1.5, order 1 of amplitude 2).
pub fn synthetic_spectra() -> Arc<Spectra> {
    let tau = 2.0 * std::f64::consts::PI;
    let p: Vec<f64> = (0..96)
        .map(|i| 1.5 + 2.0 * (tau * f64::from(i) / 96.0).sin())
        .collect();
    let of = |ys: &[f64], signal| uniform_spectrum(ys, 96, 6.0, signal).unwrap();
    Arc::new(Spectra {
        force: of(&[0.0; 96], Signal::Force),
        displacement: of(&p, Signal::Displacement),
    })
}

/// Both sweeps of the app's setup solved by the core as the worker solves
/// them, each point reported with its spectra from its own samples.
pub fn deliver_sampled(app: &mut App) {
    let (p, s) = (app.setup.params.clone(), app.setup.settings.clone());
    let (up, down) =
        hypoid_core::collect_both_sampled(&p, &s, SAMPLES_PER_PERIOD, hypoid_core::Until::NEVER);
    for (point, steady) in up.into_iter().chain(down) {
        app.on_report(Report {
            ticket: app.ticket(Lane::Solve),
            output: Output::Point {
                curve: Curve::Main,
                point,
                spectra: Spectra::of(&p, &s, &point, steady.as_ref()),
            },
        });
    }
}

/// The explorer told that the `dir` sweep finished with `points` points.
pub fn finish(app: &mut App, dir: Direction, points: usize, elapsed_ms: u64) {
    app.on_report(Report {
        ticket: app.ticket(Lane::Solve),
        output: Output::Finished {
            curve: Curve::Main,
            direction: dir,
            points,
            elapsed_ms,
        },
    });
}

/// The text of the explorer's last status message (there must be one).
pub fn last_message(app: &App) -> &str {
    &app.messages.last.as_ref().expect("a status message").text
}

/// fig03 in the explorer with its branches asked for (`C`), and those
/// branches continued over ω in `from..to` by the core, not yet reported.
pub fn fig03_continuing(from: f64, to: f64) -> (App, Vec<hypoid_core::Branch>) {
    let mut app = App::load("fig03").unwrap();
    app.restart();
    app.update(hypoid::tui::keys::Action::Continuation);
    let s = hypoid_core::ContinuationSettings {
        from,
        to,
        ..Default::default()
    };
    let (branches, _) = hypoid_core::branches(
        &hypoid_core::Family::in_omega(&app.setup.params, s),
        &app.setup.settings,
        &[],
        &|| false,
    );
    assert!(!branches.is_empty());
    (app, branches)
}
