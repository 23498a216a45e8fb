//! The standard PDF fonts a figure's text is set in, so that nothing needs
//! embedding: Helvetica (WinAnsiEncoding) for Latin text, Symbol for the
//! Greek and mathematical signs Helvetica lacks. Widths are Adobe's AFM
//! metrics (thousandths of an em), as groff's `devps` tables give them.

/// Which of the two fonts a character is set in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Face {
    Helvetica,
    Symbol,
}

/// Helvetica's widths of ASCII 32 (space) to 126 (`~`).
const ASCII: [u16; 95] = [
    278, 278, 355, 556, 556, 889, 667, 222, 333, 333, 389, 584, 278, 333, 278, 278, 556, 556, 556,
    556, 556, 556, 556, 556, 556, 556, 278, 278, 584, 584, 584, 556, 1015, 667, 667, 722, 722, 667,
    611, 778, 722, 278, 500, 667, 556, 833, 722, 778, 667, 778, 722, 667, 611, 722, 667, 944, 667,
    667, 611, 278, 278, 278, 333, 556, 222, 556, 556, 500, 556, 556, 278, 556, 556, 222, 222, 500,
    222, 833, 556, 556, 556, 556, 333, 500, 278, 556, 500, 722, 500, 500, 500, 334, 260, 334, 333,
];

/// Helvetica's non-ASCII characters of WinAnsiEncoding that figures use.
const LATIN: &[(char, u8, u16)] = &[
    ('µ', 0xB5, 578),
    ('·', 0xB7, 278),
    ('–', 0x96, 556),
    ('—', 0x97, 1000),
    ('…', 0x85, 1000),
    ('°', 0xB0, 400),
    ('×', 0xD7, 584),
    ('±', 0xB1, 584),
    ('²', 0xB2, 333),
    ('’', 0x92, 222),
];

/// Symbol's codes and widths of the signs figures use.
const SYMBOL: &[(char, u8, u16)] = &[
    ('ω', 0x77, 686),
    ('′', 0xA2, 247),
    ('≠', 0xB9, 549),
    ('−', 0x2D, 549),
    ('≤', 0xA3, 549),
    ('≥', 0xB3, 549),
    ('→', 0xAE, 987),
    ('α', 0x61, 631),
    ('β', 0x62, 549),
    ('γ', 0x67, 411),
    ('δ', 0x64, 494),
    ('ε', 0x65, 439),
    ('ζ', 0x7A, 494),
    ('η', 0x68, 603),
    ('θ', 0x71, 521),
    ('κ', 0x6B, 549),
    ('λ', 0x6C, 549),
    ('μ', 0x6D, 576),
    ('ν', 0x6E, 521),
    ('ξ', 0x78, 493),
    ('π', 0x70, 549),
    ('ρ', 0x72, 549),
    ('σ', 0x73, 603),
    ('τ', 0x74, 439),
    ('φ', 0x66, 521),
    ('χ', 0x63, 549),
    ('ψ', 0x79, 686),
    ('Ω', 0x57, 768),
    ('Δ', 0x44, 612),
    ('Σ', 0x53, 592),
    ('∞', 0xA5, 713),
];

/// A character's face, its code in that face's encoding and its width;
/// a character neither has is set as `?`.
pub fn encode(c: char) -> (Face, u8, u16) {
    let u = c as u32;
    if (32..=126).contains(&u) {
        return (Face::Helvetica, u as u8, ASCII[(u - 32) as usize]);
    }
    if let Some(&(_, code, w)) = LATIN.iter().find(|e| e.0 == c) {
        return (Face::Helvetica, code, w);
    }
    if let Some(&(_, code, w)) = SYMBOL.iter().find(|e| e.0 == c) {
        return (Face::Symbol, code, w);
    }
    (Face::Helvetica, b'?', ASCII[(b'?' - 32) as usize])
}

/// `text` in runs of one face: each run's face and its encoded bytes; the
/// whole width in ems.
pub fn runs(text: &str) -> (Vec<(Face, Vec<u8>)>, f64) {
    let mut out: Vec<(Face, Vec<u8>)> = Vec::new();
    let mut width = 0u32;
    for c in text.chars() {
        let (face, code, w) = encode(c);
        width += u32::from(w);
        match out.last_mut() {
            Some((f, bytes)) if *f == face => bytes.push(code),
            _ => out.push((face, vec![code])),
        }
    }
    (out, f64::from(width) / 1000.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ascii_is_helvetica_and_omega_is_symbol() {
        // AFM: Helvetica `m` 833, `i` 222; Symbol `omega` 686
        assert_eq!(encode('m'), (Face::Helvetica, b'm', 833));
        assert_eq!(encode('i'), (Face::Helvetica, b'i', 222));
        assert_eq!(encode('ω'), (Face::Symbol, b'w', 686));
        let (r, w) = runs("ω = 1");
        assert_eq!(r.len(), 2);
        assert_eq!(r[1], (Face::Helvetica, b" = 1".to_vec()));
        assert!((w - (0.686 + 0.278 * 2.0 + 0.584 + 0.556)).abs() < 1e-9);
        assert_eq!(encode('漢').1, b'?');
    }
}
