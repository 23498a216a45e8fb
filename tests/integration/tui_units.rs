//! The explorer with a gear section: SI axes (`u`), the gear rows, and the
//! parameters they decide.

use hypoid::tui::app::{App, Effect};
use hypoid::tui::keys::Action;
use hypoid::tui::rows::Row;
use hypoid::tui::theme::Theme;
use hypoid::tui::ui;
use hypoid_core::ParamId;
use ratatui::Terminal;
use ratatui::backend::TestBackend;

fn screen(app: &App) -> String {
    let mut t = Terminal::new(TestBackend::new(120, 40)).unwrap();
    t.draw(|f| ui::draw(f, app, &Theme::color())).unwrap();
    t.backend()
        .buffer()
        .content
        .iter()
        .map(ratatui::buffer::Cell::symbol)
        .collect()
}

fn select(app: &mut App, row: Row) {
    for _ in 0..app.edit.rows.len() {
        if app.row() == row {
            return;
        }
        app.update(Action::Down);
    }
    panic!("no row {row:?}");
}

#[test]
fn a_gear_preset_shows_si_axes_and_u_toggles_them() {
    let mut app = App::load("automotive-light").unwrap();
    app.restart();
    assert!(app.chart.si);
    let s = screen(&app);
    assert!(s.contains("F rms vs rpm") && s.contains("rpm"), "{s}");
    // the readout: ω = 1 at the cursor is ωn/(2π)·60/11 = 9946 rpm (hand: ωn = √(3e8·0.4375))
    let rpm = (3e8f64 * 0.4375).sqrt() / (2.0 * std::f64::consts::PI) * 60.0 / 11.0;
    let want = format!("{:.0} rpm", app.cursor_omega() * rpm);
    assert!(s.contains(&want), "{want} in\n{s}");
    app.update(Action::Units);
    assert!(!app.chart.si);
    assert!(screen(&app).contains("F rms vs ω"));
    // no gear section: refused
    let mut plain = App::load("fig03").unwrap();
    plain.update(Action::Units);
    assert!(!plain.chart.si && plain.messages.last.as_ref().unwrap().error);
}

#[test]
fn a_gear_quantity_derives_the_model_again_and_the_derived_ones_are_refused() {
    let mut app = App::load("automotive-light").unwrap();
    app.restart();
    assert!((app.setup.params.rk - 0.9).abs() < 1e-12);
    // k2m one relative step (1 %) up: rk = k2m/k1m follows, a new sweep
    select(&mut app, Row::Gear(5));
    let fx = app.update(Action::Right);
    assert!(matches!(fx.first(), Some(Effect::Sweep(_))), "{fx:?}");
    assert!(
        (app.setup.params.rk - 0.9 * 1.01).abs() < 1e-9,
        "{}",
        app.setup.params.rk
    );
    // torque typed: T̃p = λpm Tp/(b ωn² Ip) = Tp/525
    select(&mut app, Row::Gear(7));
    app.update(Action::Edit);
    while app.edit.editor.as_ref().is_some_and(|e| !e.text.is_empty()) {
        app.update(Action::Backspace);
    }
    for c in "1050".chars() {
        app.update(Action::Type(c));
    }
    app.update(Action::Confirm);
    assert!(
        (app.setup.params.tp - 1050.0 / 525.0).abs() < 1e-9,
        "{}",
        app.setup.params.tp
    );
    // rk itself is the gear section's to decide
    select(&mut app, Row::Param(ParamId::Rk));
    let before = app.setup.params.rk;
    assert!(app.update(Action::Right).is_empty());
    assert_eq!(app.setup.params.rk, before);
    let msg = app.messages.last.clone().unwrap();
    assert!(msg.error && msg.text.contains("k2m or k1m"), "{}", msg.text);
}

/// The trace panel reads in SI with the chart: p in µm, p' in m/s, F in N;
/// `u` gives the model's back.
#[test]
fn the_trace_panel_follows_the_charts_units() {
    use hypoid::tui::app::TraceState;
    let mut app = App::load("automotive-light").unwrap();
    app.restart();
    // (the spectrum panel draws the cursor point's own spectrum)
    crate::util::screen::deliver_sampled(&mut app);
    let s = app.setup.settings.clone();
    let (_, trace) =
        hypoid_core::trace(&app.setup.params, &s, 0.8, None, 4, 96, &|| false).unwrap();
    app.results.trace = TraceState::Ready {
        direction: hypoid_core::Direction::Up,
        trace,
    };
    let si = screen(&app);
    assert!(si.contains("p µm") && si.contains("p' m/s"), "{si}");
    app.update(Action::Spectrum);
    assert!(screen(&app).contains("F N"), "{}", screen(&app));
    app.update(Action::Units);
    let model = screen(&app);
    assert!(!model.contains("p µm") && !model.contains("F N"), "{model}");
}
