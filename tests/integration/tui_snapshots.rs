//! Whole-screen snapshots of the explorer's views at 80×24 and 120×40, as
//! gitui keeps them with insta: the main view (parameters, the chart with
//! both sweeps, the trace panels), the help overlay, the pinned curves, the
//! trace's spectrum and the map view. The substring checks of the other
//! `tui_*` modules say what must be on a screen; these say that nothing
//! else on it moved. The data are synthetic (`util::screen::solved_app`,
//! `tui_map::mapped`), so no screen depends on a solver or a clock.
//!
//! A screen that differs from its `snapshots/*.snap` fails the test. To
//! accept a change, look at it first: `cargo insta review` (cargo-insta), or
//! `INSTA_UPDATE=always cargo test --release --test integration
//! tui_snapshots` and read the diff of the `.snap` files before committing.

use crate::tui_basins::{synthetic, with_strip};
use crate::tui_map::mapped;
use crate::util::screen::{render, solved_app, text};
use hypoid::tui::app::App;
use hypoid::tui::keys::Action;
use hypoid::tui::theme::Theme;

const SIZES: [(u16, u16); 2] = [(80, 24), (120, 40)];

/// The screen's rows, each quoted so that an editor that trims lines leaves
/// the snapshot as it was, with the one clock of these screens stopped.
fn screen(app: &App, w: u16, h: u16) -> String {
    screen_in(app, &Theme::color(), w, h)
}

fn screen_in(app: &App, theme: &Theme, w: u16, h: u16) -> String {
    text(&render(app, theme, w, h))
        .lines()
        .map(|row| format!("\"{}\"\n", stopped(row)))
        .collect()
}

/// A running sweep's elapsed time (`↑0/181 15ms` in the map view, whose
/// sweeps were restarted and never run) read a clock: its digits are
/// shown as `‹t›ms`, and the row's trailing blanks, which move with its
/// width, are dropped.
fn stopped(row: &str) -> String {
    let mut out = String::with_capacity(row.len());
    let mut rest = row;
    while let Some(i) = rest.find("ms") {
        let head = &rest[..i];
        let before = head.trim_end_matches(|c: char| c.is_ascii_digit());
        out.push_str(before);
        if before.len() < head.len() {
            out.push_str("‹t›");
        }
        out.push_str("ms");
        rest = &rest[i + 2..];
    }
    out.push_str(rest);
    out.trim_end().to_string()
}

/// One snapshot per size, named `{view}_{w}x{h}`.
fn assert_screens(view: &str, app: &App) {
    for (w, h) in SIZES {
        insta::assert_snapshot!(format!("{view}_{w}x{h}"), screen(app, w, h));
    }
}

#[test]
fn the_main_view() {
    assert_screens("main", &solved_app());
}

#[test]
fn the_help_overlay() {
    let mut app = solved_app();
    app.update(Action::Help);
    assert_screens("help", &app);
}

#[test]
fn the_pinned_curves() {
    let mut app = solved_app();
    app.update(Action::Pin);
    app.update(Action::PinList);
    assert_screens("pins", &app);
}

/// The trace panels with the spectrum of p (the second press of `F`; the
/// first is F's, flat for this trace).
#[test]
fn the_trace_with_its_spectrum() {
    let mut app = solved_app();
    app.update(Action::Spectrum);
    app.update(Action::Spectrum);
    assert_screens("trace_spectrum", &app);
}

#[test]
fn the_map_view() {
    assert_screens("map", &mapped());
}

#[test]
fn the_basin_map() {
    assert_screens("basins", &synthetic());
    // without colour each cell is its attractor's digit
    let (w, h) = SIZES[1];
    insta::assert_snapshot!(
        "basins_mono_120x40",
        screen_in(&synthetic(), &Theme::mono(), w, h)
    );
}

#[test]
fn the_stability_strip() {
    assert_screens("stability", &with_strip());
    let (w, h) = SIZES[1];
    insta::assert_snapshot!(
        "stability_mono_120x40",
        screen_in(&with_strip(), &Theme::mono(), w, h)
    );
}
