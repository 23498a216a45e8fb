//! Rendering into ratatui's TestBackend: panels, a chart with data, the help
//! overlay, the too-small message, and the monochrome theme.

use crate::util::screen;
use hypoid::tui::app::{App, Overlay};
use hypoid::tui::keys::{Action, BINDINGS};
use hypoid::tui::theme::Theme;
use hypoid::worker::{Lane, Output, Report};
use hypoid_core::Direction;
use ratatui::style::{Color, Modifier};
use screen::{render, solved_app, text};

#[test]
fn the_panels_and_a_chart_with_data_render_at_80x24_and_160x48() {
    let app = solved_app();
    for (w, h) in [(80, 24), (160, 48)] {
        let screen = text(&render(&app, &Theme::color(), w, h));
        for needle in [
            "Parameters",
            "Tp",
            "2.01",
            "-0.57π",
            "ω step",
            "F rms vs ω",
            "━up",
            "p(t)",
            "p' vs p",
            "table1-heavy",
            "↑181/181 123ms",
            "↓181/181 123ms",
            "[done]",
            "q quit",
        ] {
            assert!(
                screen.contains(needle),
                "{w}×{h}: no `{needle}` in\n{screen}"
            );
        }
        // impact symbols of both sweeps are drawn on the curve
        let chart_rows: String = screen.lines().take(h as usize * 6 / 10).collect();
        for glyph in ['*', '·', '+', '□', '○', '▽'] {
            let inside = chart_rows.matches(glyph).count();
            // the legend holds each glyph once; the data add more
            assert!(inside >= 2, "{w}×{h}: `{glyph}` only {inside}×\n{screen}");
        }
        // braille cells: the lines are drawn
        assert!(
            screen
                .chars()
                .any(|c| ('\u{2801}'..='\u{28ff}').contains(&c))
        );
        // the cursor readout shows both sweeps at ω = 1
        assert!(screen.contains("ω 1.000"), "{screen}");
    }
}

#[test]
fn the_help_overlay_lists_every_binding_of_the_key_table() {
    let mut app = solved_app();
    for (w, h) in [(80, 24), (160, 48)] {
        // every page
        let mut p = 1;
        app.open(Overlay::Help { page: 0 });
        let mut screen = String::new();
        loop {
            let page = text(&render(&app, &Theme::color(), w, h));
            let last = !page.contains("→ ← pages") || page.contains(&format!("page {p}/{p}"));
            assert!(p < 10, "the help's pages never end");
            screen += &page;
            if last {
                break;
            }
            app.update(Action::Right);
            p += 1;
        }
        assert!(screen.contains("Help"), "{screen}");
        for b in BINDINGS {
            assert!(
                screen.contains(b.what),
                "{w}×{h}: help lacks `{}`\n{screen}",
                b.what
            );
        }
        assert!(screen.contains("▽ double"));
    }
}

#[test]
fn a_terminal_too_small_gets_a_message() {
    let app = solved_app();
    let screen = text(&render(&app, &Theme::color(), 40, 10));
    assert!(screen.contains("Terminal too small"), "{screen}");
    assert!(!screen.contains("Parameters"));
}

#[test]
fn the_monochrome_theme_sets_no_colour_and_keeps_sweeps_apart_by_modifiers() {
    let app = solved_app();
    let buf = render(&app, &Theme::mono(), 80, 24);
    assert!(
        buf.content
            .iter()
            .all(|c| c.fg == Color::Reset && c.bg == Color::Reset),
        "a colour would become a bare reset under NO_COLOR"
    );
    assert!(
        buf.content
            .iter()
            .any(|c| c.modifier.contains(Modifier::BOLD))
    );
    assert!(
        buf.content
            .iter()
            .any(|c| c.modifier.contains(Modifier::REVERSED))
    );
    let screen = text(&buf);
    for glyph in ['*', '□', '▽'] {
        assert!(screen.contains(glyph));
    }
}

#[test]
fn the_picker_shows_presets_with_titles() {
    let mut app = solved_app();
    app.update(hypoid::tui::keys::Action::Picker);
    let screen = text(&render(&app, &Theme::color(), 160, 48));
    assert!(screen.contains("fig12d"), "{screen}");
    assert!(screen.contains("Fig. 12(d)"), "{screen}");
}

/// Floquet stability on screen: points whose largest multiplier is close to
/// the unit circle are marked on the chart, and the trace panel shows the
/// traced point's multipliers.
#[test]
fn points_near_a_bifurcation_are_marked_and_multipliers_shown() {
    use hypoid_core::Floquet;
    let mut app = solved_app();
    let glyphs = |app: &App| {
        let screen = text(&render(app, &Theme::color(), 80, 24));
        let chart_rows: String = screen.lines().take(13).collect();
        (chart_rows.matches('!').count(), screen)
    };
    let (before, _) = glyphs(&app);
    assert_eq!(before, 0, "no point is near a bifurcation yet");
    // the points near ω = 1 of the up sweep: a complex pair of modulus 0.98
    let mut marked = 0;
    for sweep in [&mut app.results.main.up, &mut app.results.main.down] {
        for p in sweep.iter_mut() {
            let near = p.direction == Direction::Up && (p.omega - 1.0).abs() < 0.051;
            let r: f64 = if near { 0.98 } else { 0.5 };
            marked += usize::from(near);
            p.floquet = Some(Floquet {
                multipliers: [(0.0, r), (0.0, -r)],
            });
        }
    }
    assert!(marked >= 5);
    let (after, screen) = glyphs(&app);
    assert!(after >= 3, "near-bifurcation points not marked:\n{screen}");
    assert!(screen.contains("|μ| 0.980 near bifurcation"), "{screen}");
}

#[test]
fn continued_branches_are_drawn_with_their_events() {
    let (mut app, branches) = screen::fig03_continuing(0.2, 2.0);
    let (_, changed) = app.on_report(Report {
        ticket: app.ticket(Lane::Solve),
        output: Output::Continuation {
            result: Ok(branches),
            elapsed_ms: 80,
        },
    });
    assert!(changed);
    let screen = text(&render(&app, &Theme::color(), 120, 40));
    assert!(
        screen.contains("━branch") && screen.contains("╌unstable"),
        "{screen}"
    );
    // inside the plot (below the title, above the axis): the event letters
    let plot: String = screen
        .lines()
        .skip(1)
        .take(18)
        .map(|l| l.chars().skip(30).collect::<String>())
        .collect();
    // fig03's folds and grazings, and the readout names the nearest
    assert!(plot.contains('F') && plot.contains('G'), "{screen}");
    assert!(
        screen.contains("fold ω 0.65") || screen.contains("grazing ω 0.65"),
        "{screen}"
    );
}

#[test]
fn the_orbit_diagram_replaces_the_response_chart() {
    let mut app = solved_app();
    app.update(hypoid::tui::keys::Action::Orbits);
    let screen = text(&render(&app, &Theme::color(), 120, 40));
    assert!(
        screen.contains("follows once both sweeps are done") || screen.contains("orbit diagram"),
        "{screen}"
    );
    let omega = app.cursor_omega();
    app.on_report(Report {
        ticket: app.ticket(Lane::Solve),
        output: Output::Strobe {
            result: Ok(vec![
                (Direction::Up, omega, vec![1.5, 2.5]),
                (Direction::Down, omega, vec![1.5]),
            ]),
        },
    });
    let screen = text(&render(&app, &Theme::color(), 120, 40));
    assert!(screen.contains("p(kT) vs ω: orbit diagram"), "{screen}");
    // the readout counts the dots at the cursor: the period
    assert!(
        screen.contains("↑2 points") && screen.contains("↓1 point"),
        "{screen}"
    );
    assert!(!screen.contains("F rms vs ω"), "{screen}");
}
