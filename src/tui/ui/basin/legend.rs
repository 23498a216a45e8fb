//! The basin map's colours and its legend: each attractor with its colour,
//! F RMS, impact class, period and fraction (± its standard error), the
//! unstable orbits listed beside them, and the two labels that are not
//! attractors.

use super::super::super::theme::Theme;
use hypoid_core::basin::{AttractorKind, Basins, DIVERGED, NO_ATTRACTOR};
use hypoid_core::names::Named;
use ratatui::style::{Color, Style};
use ratatui::text::{Line, Span};

/// xterm-256 colours of attractors 0, 1, …, chosen apart from one another
/// and from the grey of "none" (the basic 16 below, for terminals without).
const COLORS_256: [u8; 8] = [33, 208, 41, 170, 226, 51, 196, 130];
const COLORS_16: [Color; 8] = [
    Color::Blue,
    Color::Yellow,
    Color::Green,
    Color::Magenta,
    Color::LightYellow,
    Color::Cyan,
    Color::Red,
    Color::LightRed,
];

/// A cell's colour by its label; `None`: not solved yet.
pub fn attractor_color(label: Option<i32>, colors256: bool) -> Color {
    match label {
        None => Color::Reset,
        Some(NO_ATTRACTOR) => {
            if colors256 {
                Color::Indexed(240)
            } else {
                Color::DarkGray
            }
        }
        Some(DIVERGED) => Color::White,
        Some(l) => {
            let k = l.unsigned_abs() as usize % COLORS_256.len();
            if colors256 {
                Color::Indexed(COLORS_256[k])
            } else {
                COLORS_16[k]
            }
        }
    }
}

/// A cell's glyph without colour: the attractor's digit (`+` past 9), `?`
/// for none, `!` for diverged, blank while not solved.
pub fn glyph(label: Option<i32>) -> char {
    match label {
        None => ' ',
        Some(NO_ATTRACTOR) => '?',
        Some(DIVERGED) => '!',
        Some(l) => char::from_digit(l.unsigned_abs(), 10).unwrap_or('+'),
    }
}

/// The legend, in as many lines as [`super::LEGEND_ROWS`] allows at
/// `width` (entries that do not fit are left off, with a `…`).
pub fn lines(b: &Basins, theme: &Theme, width: usize) -> Vec<Line<'static>> {
    let swatch = |label: i32| -> Span<'static> {
        let c = Some(label);
        if theme.mono || theme.ascii {
            let s = Span::raw(format!("{}=", glyph(c)));
            if theme.mono {
                s
            } else {
                s.style(Style::new().fg(attractor_color(c, theme.colors256)))
            }
        } else {
            Span::styled("■ ", Style::new().fg(attractor_color(c, theme.colors256)))
        }
    };
    let mut entries: Vec<Vec<Span<'static>>> = Vec::new();
    for a in &b.attractors {
        let what = match (a.kind, a.period) {
            (AttractorKind::Periodic, Some(m)) => format!("P{m}"),
            (AttractorKind::Chaotic, _) => format!(
                "chaotic λ1 {:.3}",
                a.lyapunov.map_or(f64::NAN, |l| l.largest)
            ),
            (k, Some(m)) => format!("{} P{m}", k.name()),
            (k, None) => k.name().to_string(),
        };
        let text = format!(
            "#{} F {:.3} {} {what}",
            a.id,
            a.metrics.f_rms,
            a.impact.name()
        );
        let entry = if a.kind.attracts() {
            vec![
                swatch(a.id as i32),
                Span::raw(format!(
                    "{text} {:.1}±{:.1}%  ",
                    100.0 * a.fraction,
                    100.0 * a.fraction_se
                )),
            ]
        } else {
            vec![Span::styled(format!("○ {text}  "), theme.dim)]
        };
        entries.push(entry);
    }
    let share = |label: i32| {
        let done = b.cells.iter().filter(|c| c.is_done());
        let n = done.clone().count().max(1);
        100.0 * done.filter(|c| c.attractor == label).count() as f64 / n as f64
    };
    for (label, name) in [(NO_ATTRACTOR, "-1 none"), (DIVERGED, "-2 diverged")] {
        entries.push(vec![
            swatch(label),
            Span::raw(format!("{name} {:.1}%  ", share(label))),
        ]);
    }
    flow(entries, width, super::LEGEND_ROWS as usize, theme)
}

/// Entries laid out left to right over at most `rows` lines of `width`.
fn flow(
    entries: Vec<Vec<Span<'static>>>,
    width: usize,
    rows: usize,
    theme: &Theme,
) -> Vec<Line<'static>> {
    let mut lines: Vec<Vec<Span<'static>>> = vec![Vec::new()];
    let mut used = 0;
    for e in entries {
        let w: usize = e.iter().map(Span::width).sum();
        if used + w > width && used > 0 {
            if lines.len() == rows {
                lines
                    .last_mut()
                    .expect("a line")
                    .push(Span::styled("…", theme.dim));
                break;
            }
            lines.push(Vec::new());
            used = 0;
        }
        used += w;
        lines.last_mut().expect("a line").extend(e);
    }
    lines.into_iter().map(Line::from).collect()
}
