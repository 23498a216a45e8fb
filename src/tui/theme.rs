//! Colours (the 16 basic ones, or 256 where advertised), a monochrome theme
//! for `NO_COLOR`, and the ASCII fallback's switch.
//!
//! Under `NO_COLOR` crossterm 0.29 writes every colour change as a bare
//! `ESC[m`, which also drops bold and reversed. The monochrome theme therefore
//! sets no colour at all (so ratatui never emits a colour change) and tells
//! things apart by modifiers and glyphs alone.

use hypoid_core::{Direction, Impact};
use ratatui::style::{Color, Modifier, Style};

#[derive(Clone, Debug, PartialEq)]
pub struct Theme {
    pub mono: bool,
    /// Draw in ASCII only (`--ascii`, or no UTF-8 in the locale or terminal).
    pub ascii: bool,
    /// The xterm-256 palette may be used (the map's cells); else 16 colours.
    pub colors256: bool,
    pub up: Style,
    pub down: Style,
    pub ltv: Style,
    /// The pinned curves, each its own.
    pins: [Style; 4],
    pub cursor: Style,
    pub axis: Style,
    pub dim: Style,
    pub title: Style,
    pub focus_border: Style,
    pub selected: Style,
    pub changed: Style,
    pub error: Style,
    pub ok: Style,
    pub key: Style,
    pub contact: Style,
    pub trace: Style,
    /// Continued branches: stable parts, unstable parts, events.
    pub branch: Style,
    pub branch_unstable: Style,
    pub event: Style,
    impact_up: [Style; 3],
    impact_down: [Style; 3],
}

/// True when `NO_COLOR` is set and not empty (no-color.org).
pub fn no_color_requested() -> bool {
    std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty())
}

fn class_index(i: Impact) -> usize {
    match i {
        Impact::None => 0,
        Impact::Single => 1,
        Impact::Double => 2,
    }
}

/// The arrow that stands for a sweep direction.
pub fn arrow(dir: Direction) -> &'static str {
    match dir {
        Direction::Up => "↑",
        Direction::Down => "↓",
    }
}

/// The paper's symbol for a point of a sweep of this class.
pub fn impact_glyph(dir: Direction, i: Impact) -> char {
    match dir {
        Direction::Up => ['*', '·', '+'][class_index(i)],
        Direction::Down => ['□', '○', '▽'][class_index(i)],
    }
}

impl Theme {
    /// The theme for a terminal with `caps`: in ASCII if `ascii`, without
    /// colour if `mono`.
    pub fn for_terminal(caps: super::term::Caps, ascii: bool, mono: bool) -> Theme {
        let base = if mono { Theme::mono() } else { Theme::color() };
        Theme {
            ascii,
            colors256: caps.colors256 && !base.mono,
            ..base
        }
    }

    pub fn color() -> Theme {
        let fg = |c| Style::new().fg(c);
        Theme {
            mono: false,
            ascii: false,
            colors256: true,
            up: fg(Color::LightCyan),
            down: fg(Color::LightMagenta),
            ltv: fg(Color::Yellow),
            pins: [
                fg(Color::Gray),
                fg(Color::Green),
                fg(Color::Blue),
                fg(Color::Red),
            ],
            cursor: fg(Color::White),
            axis: fg(Color::Gray),
            dim: fg(Color::DarkGray),
            title: Style::new().add_modifier(Modifier::BOLD),
            focus_border: fg(Color::LightBlue),
            selected: Style::new().bg(Color::Blue).fg(Color::White),
            changed: fg(Color::Yellow).add_modifier(Modifier::BOLD),
            error: fg(Color::LightRed).add_modifier(Modifier::BOLD),
            ok: fg(Color::LightGreen),
            key: fg(Color::LightCyan).add_modifier(Modifier::BOLD),
            contact: fg(Color::Red),
            trace: fg(Color::LightGreen),
            branch: fg(Color::White),
            branch_unstable: fg(Color::Gray).add_modifier(Modifier::DIM),
            event: fg(Color::LightYellow).add_modifier(Modifier::BOLD),
            impact_up: [fg(Color::Cyan), fg(Color::Green), fg(Color::LightRed)],
            impact_down: [fg(Color::Magenta), fg(Color::Yellow), fg(Color::Red)],
        }
    }

    pub fn mono() -> Theme {
        let m = |modifier| Style::new().add_modifier(modifier);
        let plain = Style::new();
        Theme {
            mono: true,
            ascii: false,
            colors256: false,
            up: m(Modifier::BOLD),
            down: plain,
            ltv: m(Modifier::DIM),
            // (their digits tell them apart)
            pins: [m(Modifier::DIM); 4],
            cursor: m(Modifier::BOLD),
            axis: plain,
            dim: m(Modifier::DIM),
            title: m(Modifier::BOLD),
            focus_border: m(Modifier::BOLD),
            selected: m(Modifier::REVERSED),
            changed: m(Modifier::BOLD | Modifier::UNDERLINED),
            error: m(Modifier::BOLD | Modifier::REVERSED),
            ok: plain,
            key: m(Modifier::BOLD),
            contact: m(Modifier::DIM),
            trace: m(Modifier::BOLD),
            branch: m(Modifier::BOLD),
            branch_unstable: m(Modifier::DIM),
            event: m(Modifier::BOLD | Modifier::REVERSED),
            // the glyphs differ per class and sweep; modifiers add emphasis
            impact_up: [
                plain,
                m(Modifier::BOLD),
                m(Modifier::BOLD | Modifier::REVERSED),
            ],
            impact_down: [
                plain,
                m(Modifier::BOLD),
                m(Modifier::BOLD | Modifier::REVERSED),
            ],
        }
    }

    /// Pin `k`'s style.
    pub fn pin(&self, k: usize) -> Style {
        self.pins[k % self.pins.len()]
    }

    pub fn sweep(&self, dir: Direction) -> Style {
        match dir {
            Direction::Up => self.up,
            Direction::Down => self.down,
        }
    }

    pub fn impact(&self, dir: Direction, i: Impact) -> Style {
        match dir {
            Direction::Up => self.impact_up[class_index(i)],
            Direction::Down => self.impact_down[class_index(i)],
        }
    }
}

/// A curve of the response chart. Each has a style of its own in every
/// theme: its colour, or without colour its stroke (how its line is cut).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Series {
    Up,
    Down,
    Ltv,
    /// A continued branch's stable parts, and its unstable ones.
    Branch,
    Unstable,
}

pub const SERIES: [Series; 5] = [
    Series::Up,
    Series::Down,
    Series::Ltv,
    Series::Branch,
    Series::Unstable,
];

/// How a series' line is cut on the chart (in segments between points).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stroke {
    Solid,
    /// `on` segments drawn, `off` left out, in turn.
    Dashes {
        on: usize,
        off: usize,
    },
    /// Every other point alone.
    Dots,
}

impl Theme {
    /// A panel's border: bright where the keys go, dim elsewhere.
    pub fn border(&self, focused: bool) -> Style {
        if focused { self.focus_border } else { self.dim }
    }

    pub fn series(&self, s: Series) -> Style {
        match s {
            Series::Up => self.up,
            Series::Down => self.down,
            Series::Ltv => self.ltv,
            Series::Branch => self.branch,
            Series::Unstable => self.branch_unstable,
        }
    }

    /// How the series is drawn: in colour the colours tell them apart; the
    /// down sweep's dashes scale with `dash` (segments, about four cells).
    pub fn stroke(&self, s: Series, dash: usize) -> Stroke {
        let dash = dash.max(2);
        match (self.mono, s) {
            (_, Series::Up) => Stroke::Solid,
            (false, Series::Down | Series::Branch) => Stroke::Solid,
            (false, Series::Ltv) | (true, Series::Down) => Stroke::Dashes {
                on: dash,
                off: 2 * dash,
            },
            (false, Series::Unstable) => Stroke::Dashes { on: 2, off: 4 },
            (true, Series::Ltv) => Stroke::Dashes { on: 1, off: 1 },
            (true, Series::Branch) => Stroke::Dashes { on: 3, off: 1 },
            (true, Series::Unstable) => Stroke::Dots,
        }
    }

    /// The series' sign in the legend, drawn as its line is.
    pub fn sign(&self, s: Series) -> &'static str {
        let i = SERIES.iter().position(|x| *x == s).unwrap_or(0);
        match (self.ascii, self.mono) {
            (true, _) => ["=", "-", ":", "#", "."][i],
            (false, true) => ["━", "╌", "┄", "┅", "┈"][i],
            (false, false) => ["━", "━", "╌", "━", "╌"][i],
        }
    }

    /// `text` as this theme writes it: in ASCII the arrows, ± and the like
    /// spelled out (`->`, `+/-`), where one character for one would read
    /// as another key or sign.
    pub fn spell(&self, text: &str) -> String {
        if !self.ascii {
            return text.to_string();
        }
        let mut out = String::with_capacity(text.len());
        for c in text.chars() {
            match c {
                '→' => out.push_str("->"),
                '←' => out.push_str("<-"),
                '±' => out.push_str("+/-"),
                '≠' => out.push_str("!="),
                '≥' => out.push_str(">="),
                '≤' => out.push_str("<="),
                '≈' => out.push_str("~="),
                '×' => out.push('x'),
                _ => out.push(c),
            }
        }
        out
    }
}

/// How chart lines are drawn; `dot` and `halfblock` are fallbacks for fonts
/// without braille.
#[derive(
    Clone,
    Copy,
    Debug,
    Default,
    PartialEq,
    Eq,
    clap::ValueEnum,
    serde::Serialize,
    serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum MarkerKind {
    #[default]
    Braille,
    Dot,
    #[value(name = "halfblock")]
    HalfBlock,
}

impl MarkerKind {
    pub fn marker(self) -> ratatui::symbols::Marker {
        use ratatui::symbols::Marker;
        match self {
            MarkerKind::Braille => Marker::Braille,
            MarkerKind::Dot => Marker::Dot,
            MarkerKind::HalfBlock => Marker::HalfBlock,
        }
    }
}

impl std::str::FromStr for MarkerKind {
    type Err = hypoid_core::map::BadValue;
    /// As `--marker` takes it, any case; refused with clap's words.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        <MarkerKind as clap::ValueEnum>::from_str(s, true).map_err(hypoid_core::map::BadValue)
    }
}
