//! An impact class's colour in the terminal: the core's xterm-256 index
//! ([`hypoid_core::palette::Class`]), or the nearest of the basic 16 where
//! the terminal has no 256 colours.

use hypoid_core::Impact;
pub use hypoid_core::palette::Class;
use ratatui::style::Color;

/// The terminal colour of a class.
pub trait Tint {
    fn color(self, colors256: bool) -> Color;
}

impl Tint for Class {
    /// The xterm-256 colour, or the nearest of the basic 16.
    fn color(self, colors256: bool) -> Color {
        if colors256 {
            return self.index().map_or(Color::Reset, Color::Indexed);
        }
        match self {
            Class::Pending => Color::Reset,
            Class::Failed => Color::DarkGray,
            Class::NoPeriod => Color::Magenta,
            Class::Impact(Impact::None) => Color::Blue,
            Class::Impact(Impact::Single) => Color::Yellow,
            Class::Impact(Impact::Double) => Color::Red,
        }
    }
}
