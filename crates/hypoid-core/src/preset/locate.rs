//! Where a field's value stands in a RON text, found by walking the text's
//! structure (strings, comments and nesting), so that a validation error is
//! reported at the value it is about: never inside a string or a comment
//! that happens to contain the field's name.

/// 1-based line and column (in characters) of the value at `path`: field
/// names from the outermost struct down, e.g. `["params", "rk"]`.
pub fn value_position(text: &str, path: &[&str]) -> Option<(usize, usize)> {
    value_offset(text, path).map(|at| line_col(text, at))
}

/// 1-based line and column of a byte offset.
pub fn line_col(text: &str, at: usize) -> (usize, usize) {
    let before = &text[..at];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().unwrap_or("").chars().count() + 1;
    (line, col)
}

fn value_offset(text: &str, path: &[&str]) -> Option<usize> {
    let b = text.as_bytes();
    // The field that opened each enclosing bracket (None: a list element,
    // the top level, a tuple).
    let mut open: Vec<Option<&str>> = Vec::new();
    let mut key: Option<&str> = None;
    let mut i = 0;
    while let Some(at) = skip_blank(b, i) {
        i = at;
        if let Some(k) = key.take() {
            let here = open.iter().flatten().copied().chain([k]);
            if here.clone().eq(path.iter().copied()) {
                return Some(i);
            }
            if matches!(b[i], b'(' | b'[' | b'{') {
                open.push(Some(k));
                i += 1;
                continue;
            }
        }
        match b[i] {
            b'(' | b'[' | b'{' => {
                open.push(None);
                i += 1;
            }
            b')' | b']' | b'}' => {
                open.pop();
                i += 1;
            }
            b'"' => i = skip_string(b, i + 1, 0),
            b'\'' => i = skip_char(b, i + 1),
            c if c == b'_' || c.is_ascii_alphabetic() => {
                let end = i + b[i..]
                    .iter()
                    .take_while(|c| **c == b'_' || c.is_ascii_alphanumeric())
                    .count();
                let word = &text[i..end];
                i = end;
                // a raw string r"…" or r#"…"#
                if word == "r" && matches!(b.get(i), Some(b'"' | b'#')) {
                    let hashes = b[i..].iter().take_while(|c| **c == b'#').count();
                    i = skip_string(b, i + hashes + 1, hashes);
                    continue;
                }
                if let Some(colon) = skip_blank(b, i).filter(|&j| b[j] == b':') {
                    key = Some(word);
                    i = colon + 1;
                }
            }
            _ => i += 1,
        }
    }
    None
}

/// The next byte that is neither white space nor inside a comment.
fn skip_blank(b: &[u8], mut i: usize) -> Option<usize> {
    loop {
        while i < b.len() && b[i].is_ascii_whitespace() {
            i += 1;
        }
        if b[i..].starts_with(b"//") {
            i += b[i..]
                .iter()
                .position(|c| *c == b'\n')
                .unwrap_or(b.len() - i);
        } else if b[i..].starts_with(b"/*") {
            // RON's block comments nest
            let mut depth = 0;
            while i < b.len() {
                if b[i..].starts_with(b"/*") {
                    depth += 1;
                    i += 2;
                } else if b[i..].starts_with(b"*/") {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
        } else {
            return (i < b.len()).then_some(i);
        }
    }
}

/// Past the end of a string whose body starts at `i`; raw with `hashes`.
fn skip_string(b: &[u8], mut i: usize, hashes: usize) -> usize {
    while i < b.len() {
        match b[i] {
            b'\\' if hashes == 0 => i += 2,
            b'"' if b[i + 1..]
                .iter()
                .take(hashes)
                .filter(|c| **c == b'#')
                .count()
                == hashes =>
            {
                return i + 1 + hashes;
            }
            _ => i += 1,
        }
    }
    b.len()
}

fn skip_char(b: &[u8], mut i: usize) -> usize {
    while i < b.len() && b[i] != b'\'' {
        i += if b[i] == b'\\' { 2 } else { 1 };
    }
    (i + 1).min(b.len())
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = r#"// rk: in a comment
Preset(
    title: "rk: in a string, grid: (to: 9)",
    /* params: ( rk: 5 ) */
    params: (tp: 0.4,
        rk:   -1.0, // rk: 3
    ),
    grid: (to: 0.1),
    trace_omegas: [0.5, 1.0],
)
"#;

    #[test]
    fn finds_values_and_not_their_names_in_strings_or_comments() {
        assert_eq!(value_position(TEXT, &["params", "rk"]), Some((6, 15)));
        assert_eq!(value_position(TEXT, &["params", "tp"]), Some((5, 18)));
        assert_eq!(value_position(TEXT, &["grid", "to"]), Some((8, 16)));
        assert_eq!(value_position(TEXT, &["grid"]), Some((8, 11)));
        assert_eq!(value_position(TEXT, &["trace_omegas"]), Some((9, 19)));
        assert_eq!(value_position(TEXT, &["grid", "from"]), None);
        assert_eq!(value_position(TEXT, &["rk"]), None);
    }

    #[test]
    fn columns_count_characters() {
        let t = "(title: \"ω π\", params: (zeta: -1))";
        assert_eq!(value_position(t, &["params", "zeta"]), Some((1, 31)));
    }
}
