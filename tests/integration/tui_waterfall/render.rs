//! What the waterfall draws: half blocks coloured by level in colour, the
//! cursor's column marked above and below the plot, the key and the
//! readout under it; under NO_COLOR shade glyphs and no colour at all.

use super::{at, fig05d_swept};
use crate::util::screen::{render, text};
use hypoid::tui::app::App;
use hypoid::tui::keys::Action;
use hypoid::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::style::Color;

/// At 120×40 the chart is right of the 29-wide parameter panel, 60 % of
/// the rows under nothing; the plot starts after its border and the
/// 7-wide order labels and ends at the border.
const PLOT_LEFT: u16 = 29 + 1 + 7;
const PLOT_RIGHT: u16 = 120 - 2;

fn row(buf: &Buffer, y: u16) -> String {
    (0..buf.area.width).map(|x| buf[(x, y)].symbol()).collect()
}

/// The column of the marker `glyph` in row `y`, if any.
fn marker_at(buf: &Buffer, y: u16, glyph: &str) -> Option<u16> {
    (0..buf.area.width).find(|&x| buf[(x, y)].symbol() == glyph)
}

/// The marker's column above the plot (the chart's top border) and below
/// it (the ω labels' row, the first row under the plot).
fn markers(buf: &Buffer) -> (Option<u16>, Option<u16>) {
    let below = (1..buf.area.height).find(|&y| marker_at(buf, y, "▲").is_some());
    (
        marker_at(buf, 0, "▼"),
        below.and_then(|y| marker_at(buf, y, "▲")),
    )
}

fn shown() -> App {
    let mut app = fig05d_swept();
    app.update(Action::Waterfall);
    app
}

#[test]
fn in_colour_it_draws_half_blocks_of_two_levels_and_marks_the_cursors_column() {
    let mut app = shown();
    at(&mut app, 1.2);
    let buf = render(&app, &Theme::color(), 120, 40);
    let screen = text(&buf);
    // half blocks whose two halves differ: two order bands a character
    let plot = (1..20).flat_map(|y| (PLOT_LEFT..=PLOT_RIGHT).map(move |x| (x, y)));
    let halves: Vec<_> = plot
        .map(|p| &buf[p])
        .filter(|c| c.symbol() == "▀")
        .collect();
    assert!(halves.len() > 1000, "{screen}");
    assert!(halves.iter().any(|c| c.fg != c.bg), "{screen}");
    // the cursor at the window's first ω: its marker on the first column
    assert_eq!(
        markers(&buf),
        (Some(PLOT_LEFT), Some(PLOT_LEFT)),
        "{screen}"
    );
    at(&mut app, 1.5);
    let buf = render(&app, &Theme::color(), 120, 40);
    assert_eq!(markers(&buf), (Some(PLOT_RIGHT), Some(PLOT_RIGHT)));
    // and halfway, halfway
    at(&mut app, 1.35);
    let (top, _) = markers(&render(&app, &Theme::color(), 120, 40));
    let mid = u16::midpoint(PLOT_LEFT, PLOT_RIGHT);
    assert!(
        top.is_some_and(|x| x.abs_diff(mid) <= 1),
        "{top:?} vs {mid}"
    );
    // the key, the readout and the title
    at(&mut app, 1.46);
    let screen = text(&render(&app, &Theme::color(), 120, 40));
    assert!(screen.contains("|F| dB re max "), "{screen}");
    assert!(
        screen.contains("≥-10 ") && screen.contains("≥-60 "),
        "{screen}"
    );
    assert!(screen.contains("ω 1.460 ↑ P2 F: 1 "), "{screen}");
    assert!(
        screen.contains(" waterfall |F| by order vs ω ↑ 31/31 "),
        "{screen}"
    );
}

#[test]
fn without_colour_levels_are_shade_glyphs_and_no_cell_has_a_colour() {
    let mut app = shown();
    at(&mut app, 1.46);
    let buf = render(&app, &Theme::mono(), 120, 40);
    let screen = text(&buf);
    assert!(!screen.contains('▀'), "{screen}");
    // the largest line's cell is solid, fainter ones shaded
    let plot: String = (1..20).map(|y| row(&buf, y)).collect();
    for g in ['█', '▒', '·'] {
        assert!(plot.contains(g), "no {g}:\n{screen}");
    }
    assert!(
        buf.content
            .iter()
            .all(|c| c.fg == Color::Reset && c.bg == Color::Reset),
        "a colour under NO_COLOR"
    );
    assert!(
        screen.contains("█≥-10 ▓≥-20 ▒≥-30 ░≥-40 :≥-50 ·≥-60 blank below"),
        "{screen}"
    );
    assert!(
        markers(&buf).0.is_some() && markers(&buf).1.is_some(),
        "{screen}"
    );
    // order 0.5 of the period-2 band stands on a row of its own: at ω 1.46
    // its row has a glyph, at 1.2 (period 1) the same row is blank
    let col = markers(&buf).0.unwrap();
    let half_row = order_row(&buf, 0.5);
    assert_ne!(buf[(col, half_row)].symbol(), " ", "{screen}");
    at(&mut app, 1.2);
    let buf = render(&app, &Theme::mono(), 120, 40);
    assert_eq!(buf[(PLOT_LEFT, half_row)].symbol(), " ", "{}", text(&buf));
}

/// The row order `o` falls in: the plot's rows span orders 6 (top) to 0,
/// from row 1 to the row above the ω labels (where `▲` is).
fn order_row(buf: &Buffer, o: f64) -> u16 {
    let labels = (1..buf.area.height)
        .find(|&y| marker_at(buf, y, "▲").is_some())
        .unwrap();
    let rows = f64::from(labels - 1);
    1 + ((6.0 - o) / 6.0 * rows).floor() as u16
}
