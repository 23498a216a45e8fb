//! Getting around the explorer and comparing: Home/End/PgUp/PgDn, the
//! preset's frequencies of interest, the metric key, named pins, zoom, pan
//! and log-y. App state only: no terminal, no threads.

use crate::util::screen;
use hypoid::tui::app::{App, Effect, Focus, MAX_PINS, Overlay};
use hypoid::tui::keys::Mode;
use hypoid::tui::rows::Row;
use hypoid::tui::theme::Theme;
use hypoid::worker::{Curve, Lane, Output, Report};
use hypoid_core::{Direction, Impact, Metric, ParamId};
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use screen::{point, render, text};

fn press(app: &mut App, code: KeyCode) -> Vec<Effect> {
    app.on_key(&KeyEvent::new(code, KeyModifiers::NONE))
}

fn key(app: &mut App, c: char) -> Vec<Effect> {
    press(app, KeyCode::Char(c))
}

/// Both sweeps of the current generation solved, F rms = `scale` · ω.
fn solve(app: &mut App, scale: f64) {
    let grid = app.setup.settings.grid;
    let n = grid.len();
    for dir in [Direction::Up, Direction::Down] {
        for k in 0..n {
            let i = if dir == Direction::Up { k } else { n - 1 - k };
            let omega = grid.omega(i);
            app.on_report(Report {
                ticket: app.ticket(Lane::Solve),
                output: Output::Point {
                    curve: Curve::Main,
                    point: point(dir, k, omega, scale * omega, Impact::None),
                    spectra: None,
                },
            });
        }
    }
}

fn fig03() -> App {
    let mut app = App::load("fig03").unwrap();
    app.restart();
    app
}

#[test]
fn home_end_and_pages_move_in_the_list_and_on_the_chart() {
    let mut app = fig03();
    solve(&mut app, 1.0);
    let last = app.edit.rows.len() - 1;
    press(&mut app, KeyCode::End);
    assert_eq!(app.edit.selected, last);
    assert_eq!(app.row(), Row::Metric, "the metric row is the last");
    press(&mut app, KeyCode::PageUp);
    assert_eq!(app.edit.selected, last - 10);
    press(&mut app, KeyCode::Home);
    assert_eq!(app.edit.selected, 0);
    press(&mut app, KeyCode::PageDown);
    assert_eq!(app.edit.selected, 10);

    app.edit.focus = Focus::Chart;
    let n = app.grid_len();
    let effects = press(&mut app, KeyCode::Home);
    assert_eq!(app.chart.cursor, 0);
    assert!(
        matches!(effects.as_slice(), [Effect::Trace(_)]),
        "a new trace"
    );
    press(&mut app, KeyCode::PageDown);
    assert_eq!(app.chart.cursor, n / 10);
    press(&mut app, KeyCode::End);
    assert_eq!(app.chart.cursor, n - 1);
    assert!(press(&mut app, KeyCode::End).is_empty(), "no move, no job");
}

#[test]
fn t_visits_the_frequencies_of_interest_in_order_and_y_the_metrics() {
    let mut app = fig03();
    // fig03 names 0.5, 1.0 and 0.8 (the paper's order): visited by ω
    let mut seen = Vec::new();
    for _ in 0..4 {
        key(&mut app, 't');
        seen.push((app.cursor_omega() * 100.0).round() / 100.0);
    }
    assert_eq!(seen, [0.8, 1.0, 0.5, 0.8], "from the preset's first, 0.5");
    let before = app.setup.metric;
    let effects = key(&mut app, 'y');
    assert_ne!(app.setup.metric, before);
    assert_eq!(Metric::ALL[1], app.setup.metric);
    assert!(
        effects.is_empty(),
        "the metric is drawn from the solved points"
    );
}

#[test]
fn pins_are_named_by_what_differs_at_most_four_listed_and_removed() {
    let mut app = fig03();
    key(&mut app, 'c');
    assert!(
        app.results.pins.is_empty(),
        "nothing solved: nothing pinned"
    );
    solve(&mut app, 1.0);
    key(&mut app, 'c');
    assert_eq!(app.results.pins[0].label, "fig03");
    key(&mut app, 'c');
    assert_eq!(app.results.pins.len(), 1, "the same curve twice is refused");
    for (k, rk) in [(2, 1.01), (3, 1.02), (4, 1.03)] {
        while app.row() != Row::Param(ParamId::Rk) {
            press(&mut app, KeyCode::Down);
        }
        press(&mut app, KeyCode::Right);
        assert!((app.setup.params.rk - rk).abs() < 1e-9);
        solve(&mut app, k as f64);
        key(&mut app, 'c');
        assert_eq!(app.results.pins.len(), k);
        assert_eq!(app.results.pins[k - 1].label, format!("fig03 rk 1→{rk}"));
    }
    key(&mut app, 'c');
    assert_eq!(app.results.pins.len(), MAX_PINS, "a fifth is refused");
    assert!(app.messages.last.as_ref().unwrap().error);

    // every pin's value at the cursor, in the readout
    app.edit.focus = Focus::Chart;
    let omega = app.cursor_omega();
    let screen = text(&render(&app, &Theme::color(), 120, 40));
    for k in 1..=4 {
        let want = format!("{k}:{:.4}", f64::from(k) * omega);
        assert!(screen.contains(&want), "no {want} in\n{screen}");
    }
    assert!(screen.contains("2 fig03 rk 1→1.01"), "the legend\n{screen}");

    // P lists them; d removes the selected one
    key(&mut app, 'P');
    assert_eq!(app.mode(), Mode::Pins);
    press(&mut app, KeyCode::Down);
    key(&mut app, 'd');
    let labels: Vec<&str> = app.results.pins.iter().map(|p| p.label.as_str()).collect();
    assert_eq!(labels, ["fig03", "fig03 rk 1→1.02", "fig03 rk 1→1.03"]);
    press(&mut app, KeyCode::Esc);
    assert_ne!(app.mode(), Mode::Pins);
}

#[test]
fn zoom_halves_the_window_around_the_cursor_follows_it_and_resets() {
    let mut app = fig03();
    solve(&mut app, 1.0);
    app.edit.focus = Focus::Chart;
    let n = app.grid_len();
    let c = app.chart.cursor;
    key(&mut app, '+');
    let w = app.window();
    assert_eq!(w.hi - w.lo, (n - 1) / 2);
    assert!(w.lo <= c && c <= w.hi, "the cursor stays in view");
    key(&mut app, '+');
    let w2 = app.window();
    assert_eq!(w2.hi - w2.lo, (n - 1) / 4);
    // the window follows the cursor past its edge
    press(&mut app, KeyCode::End);
    let w3 = app.window();
    assert_eq!((w3.hi, w3.hi - w3.lo), (n - 1, w2.hi - w2.lo));
    // pan moves by half a window, never past the grid
    key(&mut app, '<');
    assert_eq!(app.window().lo, w3.lo - (w3.hi - w3.lo) / 2);
    // the x axis shows the window's ω, the whole grid's ends do not
    let screen = text(&render(&app, &Theme::color(), 120, 40));
    assert!(screen.contains("(zoomed)"), "{screen}");
    key(&mut app, '0');
    assert_eq!(app.window().hi - app.window().lo, n - 1);
    // zooming out past the grid is the whole grid; so is a new grid
    key(&mut app, '+');
    key(&mut app, '-');
    key(&mut app, '-');
    assert!(app.chart.zoom.is_none());
    key(&mut app, '+');
    app.edit.focus = Focus::Params;
    while app.row() != Row::Step {
        press(&mut app, KeyCode::Down);
    }
    press(&mut app, KeyCode::Right);
    assert!(app.chart.zoom.is_none(), "a new grid resets the zoom");
}

#[test]
fn log_y_plots_log10_of_the_metric() {
    let mut app = fig03();
    solve(&mut app, 100.0);
    key(&mut app, 'Y');
    assert!(app.chart.log_y);
    // F rms 100 ω on ω 0.2..2: log10 from 1.3 to 2.3
    let screen = text(&render(&app, &Theme::color(), 120, 40));
    assert!(screen.contains("log10 F rms vs ω"), "{screen}");
    assert!(
        screen.contains("2.0") && !screen.contains("200"),
        "{screen}"
    );
    key(&mut app, 'Y');
    assert!(!app.chart.log_y);
}

#[test]
fn the_picker_lists_saved_files_and_slash_filters_it() {
    let dir = std::env::temp_dir().join(format!("hypoid-picker-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = hypoid_core::Preset::load("fig03").unwrap().1.to_ron();
    std::fs::write(dir.join("my-study.ron"), text.replace("Fig. 3", "My study")).unwrap();
    let mut app = fig03();
    app.out_dir = dir.clone();
    key(&mut app, 'p');
    let names = |app: &App| -> Vec<String> {
        let p = app.picker().unwrap();
        p.visible()
            .iter()
            .map(|&i| p.entries[i].name.clone())
            .collect()
    };
    assert!(
        names(&app).contains(&"my-study".to_string()),
        "{:?}",
        names(&app)
    );
    // `/` then text: by name or title, any case
    key(&mut app, '/');
    for c in "FIG12".chars() {
        key(&mut app, c);
    }
    assert_eq!(
        names(&app),
        ["fig12a", "fig12b", "fig12c", "fig12d", "fig12e", "fig12f"]
    );
    press(&mut app, KeyCode::Esc);
    assert!(app.picker().is_some(), "Esc clears the filter first");
    assert!(names(&app).len() > 50);
    key(&mut app, '/');
    for c in "my study".chars() {
        key(&mut app, c);
    }
    assert_eq!(names(&app), ["my-study"]);
    press(&mut app, KeyCode::Enter);
    assert!(app.picker().is_none());
    assert_eq!(app.case.name, "my-study");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn f_turns_the_phase_portrait_into_the_spectrum_of_f_then_of_p() {
    let mut app = screen::solved_app();
    let shown = |app: &App| text(&render(app, &Theme::color(), 120, 40));
    assert!(shown(&app).contains("p' vs p"));
    key(&mut app, 'F');
    let screen = shown(&app);
    assert!(screen.contains("|F| by order"), "{screen}");
    assert!(!screen.contains("p' vs p"));
    key(&mut app, 'F');
    // p = 1.5 + 2 sin t: its mean is 1.5
    let screen = shown(&app);
    assert!(screen.contains("|p| by order, mean 1.5"), "{screen}");
    key(&mut app, 'F');
    assert!(shown(&app).contains("p' vs p"));
}

#[test]
fn a_click_selects_a_row_or_places_the_cursor_and_the_wheel_changes_values() {
    use ratatui::crossterm::event::{MouseButton, MouseEvent, MouseEventKind};
    let mouse = |kind, column, row| MouseEvent {
        kind,
        column,
        row,
        modifiers: KeyModifiers::NONE,
    };
    let mut app = fig03();
    solve(&mut app, 1.0);
    // where a frame drew the panels
    render(&app, &Theme::color(), 120, 40);
    let (params, _) = app.hits.params.get().expect("the parameters were drawn");
    let (plot, (lo, hi)) = app.hits.chart.get().expect("the chart was drawn");
    // (the axis spans the grid, 0.2 to 2)
    assert_eq!((lo, hi), (0.2, 2.0), "fig03's ω axis");
    // the 5th row (rk) is at the panel's top + 1 + 4
    let click = MouseEventKind::Down(MouseButton::Left);
    app.on_mouse(&mouse(click, params.x + 3, params.y + 5));
    assert_eq!(app.row(), Row::Param(ParamId::Rk));
    app.on_mouse(&mouse(MouseEventKind::ScrollUp, params.x + 3, params.y + 5));
    assert!(
        (app.setup.params.rk - 1.01).abs() < 1e-9,
        "{}",
        app.setup.params.rk
    );
    // the middle of the plot is ω = 1.1
    let mid = plot.x + (plot.width - 1) / 2;
    app.on_mouse(&mouse(click, mid, plot.y + 2));
    assert_eq!(app.edit.focus, Focus::Chart);
    let half_cell = 1.8 / f64::from(plot.width - 1);
    assert!(
        (app.cursor_omega() - 1.1).abs() <= half_cell,
        "{}",
        app.cursor_omega()
    );
    let before = app.chart.cursor;
    app.on_mouse(&mouse(MouseEventKind::ScrollDown, mid, plot.y + 2));
    assert_eq!(app.chart.cursor, before - 1);
}

#[test]
fn one_overlay_at_a_time_and_the_mode_follows_it() {
    let mut app = App::load("fig03").unwrap();
    key(&mut app, '?');
    assert_eq!(app.mode(), Mode::Help);
    // the pin list's key means nothing over the help
    key(&mut app, 'P');
    assert_eq!(app.mode(), Mode::Help);
    // opening another overlay replaces the help: closing it leaves none
    app.open(Overlay::Pins { selected: 0 });
    assert_eq!(app.mode(), Mode::Pins);
    assert!(!matches!(app.overlay(), Some(Overlay::Help { .. })));
    press(&mut app, KeyCode::Esc);
    assert_eq!(app.mode(), Mode::Normal);
    assert!(app.overlay().is_none());
    // a prompt closes by Esc too, and the editor is a mode, not an overlay
    press(&mut app, KeyCode::Enter);
    assert_eq!(app.mode(), Mode::Edit);
    assert!(app.overlay().is_none());
}
