//! The explorer's order waterfall (`W`): its rows are the spectra the
//! sweep's own points carry, the same the spectrum panel draws and
//! `hypoid waterfall` computes; the keys that open, switch and leave it;
//! its export. What it draws is in `render`.

mod render;

use crate::util::screen::{last_message, text};
use hypoid::tui::app::{App, Effect};
use hypoid::tui::keys::Action;
use hypoid::worker::{Output, Worker};
use hypoid_core::spectrum::{Signal, Spectrum};
use hypoid_core::waterfall::waterfall;
use hypoid_core::{Direction, Grid, Status};
use std::time::Duration;

/// fig05d over ω 1.2 … 1.5 (its period-2 band is near 1.46), both sweeps
/// run by the real worker and every report handed to the explorer, as its
/// event loop does. Each point arrives with its spectra: the columns fill
/// as the points do.
pub(crate) fn fig05d_swept() -> App {
    let mut app = App::load("fig05d").unwrap();
    app.setup.settings.grid = Grid {
        from: 1.2,
        to: 1.5,
        step: 0.01,
    };
    app.chart.cursor = 0;
    // (the sweeps carry spectra while the waterfall or the spectrum is shown)
    app.chart.spectrum = Some(Signal::Force);
    let worker = Worker::spawn();
    for e in app.restart() {
        if matches!(e, Effect::Sweep(_)) {
            worker.dispatch(e);
        }
    }
    app.chart.spectrum = None;
    let n = app.grid_len();
    let mut finished = 0;
    while finished < 2 {
        let r = worker
            .reports()
            .recv_timeout(Duration::from_secs(120))
            .expect("the sweeps report");
        let ended = matches!(r.output, Output::Finished { .. } | Output::Failed { .. });
        assert!(!matches!(r.output, Output::Failed { .. }), "{r:?}");
        app.on_report(r);
        finished += usize::from(ended);
        for d in [Direction::Up, Direction::Down] {
            let with = (0..n).filter(|&i| app.spectrum_at(d, i, Signal::Force).is_some());
            assert_eq!(with.count(), app.results.main.get(d).len(), "{d:?}");
        }
    }
    app
}

/// The cursor moved to `omega` on the grid.
pub(crate) fn at(app: &mut App, omega: f64) {
    let g = app.setup.settings.grid;
    app.chart.cursor = ((omega - g.from) / g.step).round() as usize;
    assert!((app.cursor_omega() - omega).abs() < 1e-12);
}

/// `hypoid waterfall`'s lines (a second run of the sweep, by the core) at
/// ω on one sweep, as (order, amplitude).
fn core_row(app: &App, dir: Direction, signal: Signal, omega: f64) -> Vec<(f64, f64)> {
    waterfall(
        &app.setup.params,
        &app.setup.settings,
        &[dir],
        (signal, 6.0),
    )
    .into_iter()
    .filter(|l| (l.omega - omega).abs() < 1e-12)
    .map(|l| (l.order, l.amplitude))
    .collect()
}

fn pairs(s: &Spectrum) -> Vec<(f64, f64)> {
    s.order
        .iter()
        .copied()
        .zip(s.amplitude.iter().copied())
        .collect()
}

fn amplitude_at(row: &[(f64, f64)], order: f64) -> f64 {
    row.iter()
        .find(|(o, _)| (o - order).abs() < 1e-9)
        .map_or(0.0, |l| l.1)
}

#[test]
fn the_waterfalls_row_at_omega_equals_the_explorers_spectrum_there() {
    let mut app = fig05d_swept();
    app.update(Action::Waterfall);
    for (omega, dir, signal) in [
        (1.46, Direction::Up, Signal::Force),
        (1.46, Direction::Down, Signal::Displacement),
        (1.2, Direction::Up, Signal::Force),
        (1.33, Direction::Down, Signal::Force),
    ] {
        at(&mut app, omega);
        app.chart.branch = dir;
        app.chart.waterfall = Some(signal);
        // (a) the view's row (the lines it draws and exports) is the
        // spectrum panel's
        let (point, panel) = app.cursor_spectrum(signal).expect("solved");
        assert_eq!(point.status, Status::Ok);
        let view: Vec<(f64, f64)> = app
            .waterfall_lines(signal)
            .into_iter()
            .filter(|l| (l.omega - omega).abs() < 1e-12)
            .map(|l| (l.order, l.amplitude))
            .collect();
        assert_eq!(view, pairs(panel), "ω {omega} {dir:?}");
        // (b) and both are what the core computes on its own
        let core = core_row(&app, dir, signal, omega);
        assert_eq!(core.len(), view.len(), "ω {omega} {dir:?}");
        for ((o1, a1), (o2, a2)) in view.iter().zip(&core) {
            assert_eq!(o1, o2);
            assert!(
                (a1 - a2).abs() <= 1e-12 * a2.abs().max(1e-300),
                "ω {omega} order {o1}: {a1} vs {a2}"
            );
        }
    }
}

#[test]
fn period_doubling_at_146_shows_order_one_half_and_not_at_12() {
    let mut app = fig05d_swept();
    app.update(Action::Waterfall);
    app.chart.branch = Direction::Up;
    at(&mut app, 1.46);
    let row = pairs(app.cursor_spectrum(Signal::Force).unwrap().1);
    let (half, one) = (amplitude_at(&row, 0.5), amplitude_at(&row, 1.0));
    assert!(half > 0.01 * one, "order 0.5 {half} against order 1 {one}");
    // the readout names the period and order 0.5 among the strongest
    let said = app.waterfall_readout().unwrap();
    assert!(said.starts_with("ω 1.460 ↑ P2 F: 1 "), "{said}");
    assert!(said.contains(" · 0.5 "), "{said}");
    at(&mut app, 1.2);
    let row = pairs(app.cursor_spectrum(Signal::Force).unwrap().1);
    let (half, one) = (amplitude_at(&row, 0.5), amplitude_at(&row, 1.0));
    assert!(half <= 0.01 * one, "order 0.5 {half} against order 1 {one}");
    assert!(app.waterfall_readout().unwrap().contains(" P1 "));
}

/// Whether `effects` hold a sweep job, and if so whether it samples.
fn sweep_sampled(effects: &[Effect]) -> Option<bool> {
    effects.iter().find_map(|e| match e {
        Effect::Sweep(j) => Some(j.sampled),
        _ => None,
    })
}

/// The explorer's sweeps take no samples until `W` or `F` needs them (the
/// first point costs what it did before either existed); turning one on
/// sweeps again with them, once, and a parameter change keeps sampling
/// while a view needs it.
#[test]
fn the_sweeps_sample_only_while_the_waterfall_or_the_spectrum_is_shown() {
    let mut app = App::load("fig05d").unwrap();
    assert_eq!(sweep_sampled(&app.restart()), Some(false));
    assert_eq!(sweep_sampled(&app.update(Action::Waterfall)), Some(true));
    assert_eq!(
        sweep_sampled(&app.update(Action::Waterfall)),
        None,
        "leaving"
    );
    assert_eq!(
        sweep_sampled(&app.update(Action::Spectrum)),
        None,
        "the sweeps sample already"
    );
    assert_eq!(sweep_sampled(&app.restart()), Some(true), "F is shown");
    for _ in 0..2 {
        app.update(Action::Spectrum);
    }
    assert_eq!(app.chart.spectrum, None);
    assert_eq!(sweep_sampled(&app.restart()), Some(false));
    assert_eq!(sweep_sampled(&app.update(Action::Spectrum)), Some(true));
}

#[test]
fn w_toggles_the_view_esc_leaves_and_f_switches_the_signal_inside_it() {
    let mut app = fig05d_swept();
    assert!(!app.waterfall_shown());
    assert!(
        app.update(Action::Waterfall).is_empty(),
        "no job: the data are there"
    );
    assert_eq!(app.chart.waterfall, Some(Signal::Force));
    // F inside switches the waterfall's signal, not the trace panel's
    app.update(Action::Spectrum);
    assert_eq!(app.chart.waterfall, Some(Signal::Displacement));
    assert_eq!(app.chart.spectrum, None);
    let said = app.waterfall_readout().unwrap();
    assert!(said.contains(" p: "), "{said}");
    app.update(Action::Spectrum);
    assert_eq!(app.chart.waterfall, Some(Signal::Force));
    // b: the other sweep, read out with its arrow
    app.update(Action::Branch);
    assert!(app.waterfall_readout().unwrap().contains(" ↓ "));
    app.update(Action::Waterfall);
    assert!(!app.waterfall_shown());
    app.update(Action::Waterfall);
    app.update(Action::Close);
    assert!(!app.waterfall_shown());
    // outside it F is the trace panel's again
    app.update(Action::Spectrum);
    assert_eq!(app.chart.spectrum, Some(Signal::Force));
    // f points at the figure command, M waits for the view to be left
    app.update(Action::Waterfall);
    app.update(Action::Figure);
    assert!(last_message(&app).contains("hypoid figure --waterfall"));
    app.update(Action::Map);
    assert!(!app.map_shown() && app.messages.last.as_ref().unwrap().error);
}

#[test]
fn the_config_file_rebinds_the_waterfall_by_name_and_help_lists_it() {
    use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
    let keys = [("waterfall", "X")]
        .map(|(a, k)| (a.to_string(), k.to_string()))
        .into();
    let mut app = App::load("fig05d").unwrap();
    app.keys = hypoid::tui::keymap::Keymap::with(&keys).unwrap();
    let press = |app: &mut App, c| app.on_key(&KeyEvent::new(KeyCode::Char(c), KeyModifiers::NONE));
    press(&mut app, 'W');
    assert!(!app.waterfall_shown());
    press(&mut app, 'X');
    assert!(app.waterfall_shown());
    app.update(Action::Help);
    let screen = text(&crate::util::screen::render(
        &app,
        &hypoid::tui::theme::Theme::color(),
        120,
        40,
    ));
    assert!(
        screen.contains("X         order waterfall / chart"),
        "{screen}"
    );
}

#[test]
fn a_new_sweep_clears_the_waterfall_and_the_export_writes_its_lines_once() {
    let dir = std::env::temp_dir().join(format!("hypoid-waterfall-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut app = fig05d_swept();
    app.out_dir = dir.clone();
    app.update(Action::Waterfall);
    app.update(Action::Export);
    let name = app.prompt().expect("e asks for a name").text.clone();
    assert_eq!(name, "fig05d-waterfall-f-up.csv");
    app.update(Action::Confirm);
    let written = std::fs::read_to_string(dir.join(&name)).unwrap();
    let rows: Vec<&str> = written.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(rows[0], "omega,direction,order,amplitude,period,kind");
    // every line of the up sweep, as the core's waterfall lists them
    let core = waterfall(
        &app.setup.params,
        &app.setup.settings,
        &[Direction::Up],
        (Signal::Force, 6.0),
    );
    assert_eq!(rows.len() - 1, core.len());
    let p2 = rows.iter().find(|r| r.starts_with("1.46,up,0.5,")).unwrap();
    assert!(p2.ends_with(",2,periodic"), "{p2}");
    // again: the file is there, so Enter asks before replacing it
    app.update(Action::Export);
    app.update(Action::Confirm);
    assert!(
        app.prompt().is_some_and(|p| p.replacing),
        "asked to replace"
    );
    app.update(Action::Close);
    assert_eq!(std::fs::read_to_string(dir.join(&name)).unwrap(), written);
    // a parameter change: a new sweep, the old spectra gone with its points
    app.setup.params.rk += 0.01;
    app.restart();
    let n = app.grid_len();
    assert!((0..n).all(|i| app.spectrum_at(Direction::Up, i, Signal::Force).is_none()));
    assert!(app.waterfall_readout().unwrap().contains("not solved yet"));
    std::fs::remove_dir_all(&dir).ok();
}
