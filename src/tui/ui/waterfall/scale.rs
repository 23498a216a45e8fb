//! The waterfall's amplitude scale: dB relative to the view's largest
//! line over a fixed range, in [`LEVELS`] steps of [`STEP_DB`], each a
//! colour (xterm-256, or the basic 16) and, without colour, a shade glyph;
//! below the range, the floor. And the key that names them.

use super::super::super::theme::Theme;
use ratatui::style::{Color, Style};
use ratatui::text::{Line, Span};

/// Levels above the floor, and the dB each spans: 60 dB in all.
pub const LEVELS: usize = 6;
pub const STEP_DB: f64 = 10.0;

/// Dark to bright (a viridis-like ramp), the floor's colour before them.
const COLORS_256: [u8; LEVELS] = [53, 61, 30, 35, 113, 226];
const FLOOR_256: u8 = 235;
const COLORS_16: [Color; LEVELS] = [
    Color::Blue,
    Color::Magenta,
    Color::Cyan,
    Color::Green,
    Color::Yellow,
    Color::LightYellow,
];
/// Without colour: faint to solid; the floor is blank.
const GLYPHS: [char; LEVELS] = ['·', ':', '░', '▒', '▓', '█'];

/// A cell's amplitude against the view's largest: `None` for no data (not
/// solved), `Some(None)` for the floor, else its level, 0 the faintest.
pub type Level = Option<Option<usize>>;

/// The level of amplitude `a` where `max` is the largest line.
pub fn level(a: f64, max: f64) -> Option<usize> {
    if !(a > 0.0 && max > 0.0) {
        return None;
    }
    let db = 20.0 * (a / max).log10();
    let from_floor = (db + LEVELS as f64 * STEP_DB) / STEP_DB;
    (from_floor >= 0.0).then(|| (from_floor.floor() as usize).min(LEVELS - 1))
}

pub fn color(l: Level, colors256: bool) -> Color {
    match (l, colors256) {
        (None, _) => Color::Reset,
        (Some(None), true) => Color::Indexed(FLOOR_256),
        (Some(None), false) => Color::Black,
        (Some(Some(k)), true) => Color::Indexed(COLORS_256[k]),
        (Some(Some(k)), false) => COLORS_16[k],
    }
}

pub fn glyph(l: Level) -> char {
    match l {
        Some(Some(k)) => GLYPHS[k],
        _ => ' ',
    }
}

/// The key: what is shown, the largest line in its unit, then each
/// level's swatch with the dB it starts at, brightest first.
pub fn key(theme: &Theme, (signal, max, unit): (&str, f64, &str), glyphs: bool) -> Line<'static> {
    let mut spans = vec![Span::raw(format!(
        " |{signal}| dB re max {}{unit}: ",
        crate::tui::app::amplitude_text(max)
    ))];
    let swatch = |l: Level| -> Span<'static> {
        let c = color(l, theme.colors256);
        match (glyphs, theme.mono) {
            (true, true) => Span::raw(glyph(l).to_string()),
            (true, false) => Span::styled(glyph(l).to_string(), Style::new().fg(c)),
            (false, _) => Span::styled("■", Style::new().fg(c)),
        }
    };
    for k in (0..LEVELS).rev() {
        let from = -((LEVELS - k) as f64) * STEP_DB;
        spans.push(swatch(Some(Some(k))));
        spans.push(Span::raw(format!("≥{from:.0} ")));
    }
    let floor = if glyphs && theme.mono {
        Span::raw("blank")
    } else {
        swatch(Some(None))
    };
    spans.push(floor);
    spans.push(Span::raw(" below"));
    Line::from(spans)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn levels_are_ten_db_steps_down_from_the_largest_line() {
        assert_eq!(level(1.0, 1.0), Some(LEVELS - 1));
        // 0.5 is −6 dB, 0.05 −26 dB, 0.001 −60 dB exactly, 1e-4 −80 dB
        assert_eq!(level(0.5, 1.0), Some(LEVELS - 1));
        assert_eq!(level(0.05, 1.0), Some(LEVELS - 3));
        assert_eq!(level(0.001_000_001, 1.0), Some(0));
        assert_eq!(level(1e-4, 1.0), None);
        assert_eq!(level(0.0, 1.0), None);
    }
}
