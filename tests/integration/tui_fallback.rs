//! Any terminal: the ASCII fallback draws nothing but ASCII at every size,
//! 16 colours are used where 256 are not advertised, and without colour the
//! two sweeps still look different in the plot.

use crate::util::screen;
use hypoid::tui::app::{App, Overlay};
use hypoid::tui::keys::Action;
use hypoid::tui::term::Caps;
use hypoid::tui::theme::Theme;
use hypoid::tui::ui::map::{Class, Tint};
use hypoid::worker::{Curve, Lane, Output, Report};
use hypoid_core::{Direction, Impact};
use ratatui::style::Color;
use screen::{point, render, solved_app, text};

fn ascii() -> Theme {
    let caps = Caps {
        unicode: false,
        colors256: false,
    };
    Theme::for_terminal(caps, true, false)
}

#[test]
fn ascii_mode_draws_only_ascii_at_every_size() {
    let mut app = solved_app();
    for (w, h) in [(60, 18), (80, 24), (120, 40), (200, 60)] {
        for help in [false, true] {
            if help {
                app.open(Overlay::Help { page: 0 });
            } else {
                app.update(Action::Close);
            }
            let buf = render(&app, &ascii(), w, h);
            let bad: Vec<&str> = buf
                .content
                .iter()
                .map(ratatui::buffer::Cell::symbol)
                .filter(|s| !s.is_ascii())
                .collect();
            assert!(bad.is_empty(), "{w}x{h}: {bad:?}\n{}", text(&buf));
        }
        app.update(Action::Close);
        let screen = text(&render(&app, &ascii(), w, h));
        // parameters by the names --set takes; angles in units of "pi"
        assert!(
            screen.contains("zeta ") && screen.contains("tp "),
            "{screen}"
        );
        if h >= 24 {
            assert!(
                screen.contains("lambda_pa") && screen.contains("0.22pi"),
                "{screen}"
            );
        }
        if w >= 80 {
            assert!(
                screen.contains("=up *.+") && screen.contains("-down #oV"),
                "{screen}"
            );
        }
    }
}

#[test]
fn sixteen_colours_where_256_are_not_advertised() {
    let classes = [
        Class::Failed,
        Class::NoPeriod,
        Class::Impact(Impact::None),
        Class::Impact(Impact::Single),
        Class::Impact(Impact::Double),
    ];
    let basic = |c: Color| !matches!(c, Color::Indexed(_) | Color::Rgb(..));
    for c in classes {
        assert!(basic(c.color(false)), "{c:?}");
        assert!(matches!(c.color(true), Color::Indexed(_)), "{c:?}");
    }
    let distinct: std::collections::HashSet<String> = classes
        .iter()
        .map(|c| format!("{:?}", c.color(false)))
        .collect();
    assert_eq!(distinct.len(), classes.len(), "two classes share a colour");
    let caps = Caps {
        unicode: true,
        colors256: false,
    };
    let buf = render(
        &solved_app(),
        &Theme::for_terminal(caps, false, false),
        120,
        40,
    );
    assert!(buf.content.iter().all(|c| basic(c.fg) && basic(c.bg)));
}

/// Only one sweep solved, along the same curve either way.
fn one_sweep(dir: Direction) -> App {
    let mut app = App::load("table1-heavy").unwrap();
    app.restart();
    let grid = app.setup.settings.grid;
    let n = grid.len();
    for k in 0..n {
        let i = if dir == Direction::Up { k } else { n - 1 - k };
        let w = grid.omega(i);
        let f = 1.0 + w;
        app.on_report(Report {
            ticket: app.ticket(Lane::Solve),
            output: Output::Point {
                curve: Curve::Main,
                point: point(dir, k, w, f, Impact::None),
                spectra: None,
            },
        });
    }
    app
}

/// How many cells of the response chart hold braille dots of a line.
fn line_cells(app: &App, theme: &Theme) -> usize {
    let buf = render(app, theme, 120, 40);
    let w = buf.area.width as usize;
    // the response chart: the top 60 % of the rows right of the parameters
    (1..22)
        .flat_map(|y| (30..w).map(move |x| (x, y)))
        .filter(|&(x, y)| {
            let s = buf.content[y * w + x].symbol();
            s.chars().any(|c| ('\u{2801}'..='\u{28FF}').contains(&c))
        })
        .count()
}

#[test]
fn without_colour_the_down_sweep_is_dashed_and_the_up_sweep_whole() {
    let cells = |dir, theme: &Theme| line_cells(&one_sweep(dir), theme);
    let (up, down) = (
        cells(Direction::Up, &Theme::mono()),
        cells(Direction::Down, &Theme::mono()),
    );
    assert!(up > 60, "no up line drawn ({up} cells)");
    // dashes of equal on and off lengths: about half the cells
    let ratio = down as f64 / up as f64;
    assert!(
        (0.3..0.75).contains(&ratio),
        "down {down} against up {up} cells"
    );
    // in colour both are whole lines
    let colour = cells(Direction::Down, &Theme::color()) as f64 / up as f64;
    assert!(
        colour > 0.9,
        "in colour the down line has {colour} of the cells"
    );
}
