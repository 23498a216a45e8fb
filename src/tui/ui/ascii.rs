//! The ASCII fallback: every cell of a drawn frame turned into ASCII, one
//! character for one, so that layouts stay as they are. It runs over the
//! whole buffer after drawing, so nothing drawn can escape it.

use ratatui::buffer::Buffer;

/// The ASCII stand-in for a character (itself if already ASCII).
pub fn char_of(c: char) -> char {
    if c.is_ascii() {
        return c;
    }
    if let Some(dots) = braille_dots(c) {
        return braille(dots);
    }
    match c {
        '─' | '━' | '╌' | '╍' | '┄' | '┅' | '┈' | '═' | '—' | '–' | '−' => {
            '-'
        }
        '│' | '┃' | '║' | '╎' | '▏' => '|',
        '┌' | '┐' | '└' | '┘' | '├' | '┤' | '┬' | '┴' | '┼' | '╭' | '╮' | '╯' | '╰' => {
            '+'
        }
        '↑' => '^',
        '↓' => 'v',
        '←' => '<',
        '→' => '>',
        'ω' => 'w',
        'π' => 'p',
        'ζ' => 'z',
        'η' => 'h',
        'λ' => 'l',
        'φ' => 'f',
        'µ' | 'μ' => 'u',
        '·' => '.',
        '□' | '■' => '#',
        '○' => 'o',
        '◌' => 'O',
        '▽' => 'V',
        '●' => '@',
        '◆' => '%',
        '•' => '&',
        '×' => 'x',
        '±' => '~',
        '≠' => '!',
        '≥' => '>',
        '≈' => '~',
        '÷' => '/',
        '…' => '~',
        '⌫' => '<',
        '▀' | '▄' | '█' => '#',
        '▓' => '*',
        '▒' => '=',
        '░' => '-',
        '▲' => '^',
        '▼' => 'v',
        _ => '?',
    }
}

/// The dots of a braille cell, bit k for dot k+1.
fn braille_dots(c: char) -> Option<u8> {
    let u = c as u32;
    (0x2800..=0x28FF).contains(&u).then(|| (u - 0x2800) as u8)
}

/// A braille cell as the ASCII mark its dots suggest: ' above, . below,
/// : both, | a column of three or more.
fn braille(dots: u8) -> char {
    // dots 1, 2, 4, 5 are the top two rows; 3, 6, 7, 8 the bottom two
    let top = dots & 0b0001_1011 != 0;
    let bottom = dots & 0b1110_0100 != 0;
    match (top, bottom, dots.count_ones()) {
        (false, false, _) => ' ',
        (_, _, n) if n >= 3 && top && bottom => '|',
        (true, true, _) => ':',
        (true, false, _) => '\'',
        (false, true, _) => '.',
    }
}

/// Turns every cell of `buf` into ASCII.
pub fn transliterate(buf: &mut Buffer) {
    for cell in &mut buf.content {
        let sym = cell.symbol();
        if !sym.is_ascii() {
            let c = sym.chars().next().map_or(' ', char_of);
            cell.set_char(c);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_glyph_the_explorer_draws_has_an_ascii_stand_in() {
        // the non-ASCII characters in the explorer's source, by hand
        for c in "─│┌┐└┘┼┴━╌╍┄┅┈▏↑↓←→ωπζηλφµμ·□■○▽●◆•×±≠≥≈÷…⌫▀—–−".chars()
        {
            let a = char_of(c);
            assert!(a.is_ascii() && a != '?', "{c} has no stand-in");
        }
        assert_eq!(char_of('\u{2800}'), ' ');
        assert_eq!(char_of('⠁'), '\'');
        assert_eq!(char_of('⣀'), '.');
        assert_eq!(char_of('⡇'), '|');
    }

    #[test]
    fn the_up_and_down_markers_stay_apart() {
        let up: Vec<char> = "*·+".chars().map(char_of).collect();
        let down: Vec<char> = "□○▽".chars().map(char_of).collect();
        for d in &down {
            assert!(!up.contains(d), "{d} is also an up marker");
        }
    }
}
