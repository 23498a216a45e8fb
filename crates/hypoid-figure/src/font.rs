//! The one font of every figure, embedded, and the family it is registered
//! under: what the canvas, the style and the PNG glyph renderer share.

pub static FONT: &[u8] = include_bytes!("../../../assets/fonts/DejaVuSans.ttf");

/// The family every text of a figure is set in.
pub const FAMILY: &str = "sans-serif";
