//! The response chart's tick labels sit on the columns their values are
//! drawn at: the cursor, drawn by the chart at its ω, passes through the
//! centre of the label of that ω, at two sizes.

use hypoid::tui::app::App;
use hypoid::tui::keys::Action;
use hypoid::tui::theme::Theme;
use hypoid::tui::ui;
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;

fn render(app: &App, w: u16, h: u16) -> Buffer {
    let mut t = Terminal::new(TestBackend::new(w, h)).unwrap();
    t.draw(|f| ui::draw(f, app, &Theme::color())).unwrap();
    t.backend().buffer().clone()
}

#[test]
fn every_omega_label_is_centred_on_the_column_of_its_value() {
    for (w, h) in [(60, 18), (80, 24), (120, 40), (200, 60)] {
        for target in [0.5, 1.0, 1.5] {
            let mut app = App::load("fig03").unwrap();
            app.restart();
            app.update(Action::Focus);
            let grid = app.setup.settings.grid;
            app.chart.cursor = ((target - grid.from) / grid.step).round() as usize;
            assert_eq!(app.cursor_omega(), target);
            let buf = render(&app, w, h);
            // the chart's block: its top border row holds the title
            let rows: Vec<String> = (0..h)
                .map(|y| (0..w).map(|x| buf[(x, y)].symbol().to_string()).collect())
                .collect();
            let top = rows.iter().position(|r| r.contains("F rms vs ω")).unwrap();
            let bottom = (top + 1..h as usize)
                .find(|&y| rows[y].contains("└") && rows[y].contains("┘"))
                .unwrap();
            // the axis line: the last row with the corner └ inside the block
            let axis_row = (top + 1..bottom)
                .rev()
                .find(|&y| {
                    let r: Vec<&str> = (0..w).map(|x| buf[(x, y as u16)].symbol()).collect();
                    r.iter().skip(30).any(|s| *s == "└")
                })
                .unwrap();
            // the cursor: the column whose cells above the axis are all drawn
            // (a vertical line of braille dots) from the top of the plot down
            let cursor_col = (0..w)
                .filter(|&x| {
                    (top + 2..axis_row)
                        .filter(|&y| {
                            let s = buf[(x, y as u16)].symbol();
                            s.chars()
                                .next()
                                .is_some_and(|c| ('\u{2801}'..='\u{28ff}').contains(&c))
                        })
                        .count()
                        >= axis_row - top - 3
                })
                .collect::<Vec<_>>();
            assert!(!cursor_col.is_empty(), "no cursor line at {w}×{h}");
            let label_row = &rows[axis_row + 1];
            let text = match target {
                0.5 => "0.50",
                1.0 => "1.00",
                _ => "1.50",
            };
            let Some(at) = label_row.find(text) else {
                continue; // not a tick at this width
            };
            let start = label_row[..at].chars().count();
            let centre = start + text.len() / 2;
            assert!(
                cursor_col
                    .iter()
                    .any(|&c| (c as isize - centre as isize).abs() <= 1),
                "{w}×{h}: label {text} centred at {centre}, the cursor at {cursor_col:?}\n{label_row}"
            );
        }
    }
}

/// The p(t) panel: the contact surfaces p = ±1 are drawn on the rows
/// labelled 1 and −1 (they were a row apart).
#[test]
fn the_contact_surfaces_lie_on_the_rows_of_their_labels() {
    use hypoid::tui::app::TraceState;
    for (w, h) in [(120, 40), (200, 60)] {
        let mut app = App::load("fig03").unwrap();
        app.restart();
        let s = app.setup.settings.clone();
        let (_, trace) =
            hypoid_core::trace(&app.setup.params, &s, 0.5, None, 4, 96, &|| false).unwrap();
        app.results.trace = TraceState::Ready {
            direction: hypoid_core::Direction::Up,
            trace,
        };
        let buf = render(&app, w, h);
        let rows: Vec<String> = (0..h)
            .map(|y| (0..w).map(|x| buf[(x, y)].symbol().to_string()).collect())
            .collect();
        let top = rows.iter().position(|r| r.contains("p(t) ω")).unwrap();
        let start = rows[top].find("p(t) ω").unwrap();
        let col0 = rows[top][..start].chars().count().saturating_sub(2);
        let mut found = 0;
        for (y, r) in rows.iter().enumerate().skip(top + 1) {
            let cells: Vec<char> = r.chars().skip(col0 + 1).take(60).collect();
            let text: String = cells.iter().collect();
            let Some(bar) = text.find('│') else {
                continue;
            };
            let label = text[..bar]
                .trim()
                .trim_start_matches('│')
                .trim()
                .to_string();
            let v: Option<f64> = label.parse().ok();
            if v == Some(1.0) || v == Some(-1.0) {
                // a long run of one braille glyph: the wall
                let after: Vec<char> = text[bar..].chars().skip(1).take(30).collect();
                let wall = after.windows(20).any(|w| {
                    w.iter()
                        .all(|c| *c == w[0] && ('\u{2801}'..='\u{28ff}').contains(c))
                });
                assert!(
                    wall,
                    "{w}×{h}: no surface on the row labelled {label} (row {y}):\n{}",
                    rows[top..y + 2].join("\n")
                );
                found += 1;
            }
        }
        assert_eq!(found, 2, "{w}×{h}: labels 1 and -1");
    }
}
