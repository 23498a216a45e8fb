//! The colours and glyphs of a steady state's impact class, one source for
//! the explorer's map view and the figures' heat map: the xterm-256 index,
//! the same as RGB, and the glyph without colour (the terminal's colour
//! type and the nearest basic colour are the explorer's, `hypoid::palette`).

use crate::names::Named;
use crate::{Impact, Status, SweepPoint};

/// What a cell shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Class {
    Pending,
    Failed,
    NoPeriod,
    Impact(Impact),
}

impl Class {
    pub fn of(p: &SweepPoint) -> Class {
        match (p.status, p.period) {
            (Status::Ok, Some(_)) => Class::Impact(p.impact),
            (Status::Ok, None) => Class::NoPeriod,
            _ => Class::Failed,
        }
    }

    /// The xterm-256 colour index; none for a cell not solved yet.
    pub fn index(self) -> Option<u8> {
        match self {
            Class::Pending => None,
            Class::Failed => Some(240),
            Class::NoPeriod => Some(133),
            Class::Impact(Impact::None) => Some(25),
            Class::Impact(Impact::Single) => Some(178),
            Class::Impact(Impact::Double) => Some(160),
        }
    }

    /// The same colour as RGB, for figures (xterm's 6×6×6 cube and greys).
    pub fn rgb(self) -> (u8, u8, u8) {
        let Some(i) = self.index() else {
            return (255, 255, 255);
        };
        if i >= 232 {
            let g = 8 + 10 * (i - 232);
            return (g, g, g);
        }
        let level = |c: u8| if c == 0 { 0 } else { 55 + 40 * c };
        let c = i - 16;
        (level(c / 36), level(c / 6 % 6), level(c % 6))
    }

    /// The glyph code without colour; capitals where up ≠ down.
    pub fn glyph(self, hysteresis: bool) -> char {
        match (self, hysteresis) {
            (Class::Pending, _) => ' ',
            (Class::Failed, _) => '!',
            (Class::NoPeriod, _) => '~',
            (Class::Impact(Impact::None), false) => '.',
            (Class::Impact(Impact::None), true) => ':',
            (Class::Impact(Impact::Single), h) => {
                if h {
                    'S'
                } else {
                    's'
                }
            }
            (Class::Impact(Impact::Double), h) => {
                if h {
                    'D'
                } else {
                    'd'
                }
            }
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Class::Pending => "…",
            Class::Failed => "failed",
            Class::NoPeriod => "no period",
            Class::Impact(i) => i.name(),
        }
    }
}
