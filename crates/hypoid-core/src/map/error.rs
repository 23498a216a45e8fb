//! The two ways text is refused here: a flag's value that does not parse
//! ([`BadValue`], what clap prints after `invalid value … for '--y'`), and a
//! map file that is not one this run can keep ([`ReadError`], at its file
//! and line where known). Hand-written `Display`/`Error`: the core has no
//! thiserror, and these are all it needs.

use std::fmt;

/// A value that does not parse; the message says what was expected.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BadValue(pub String);

impl fmt::Display for BadValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for BadValue {}

impl From<String> for BadValue {
    fn from(message: String) -> Self {
        BadValue(message)
    }
}

/// Why a map file (or a set of them) cannot be read or kept: shown as
/// `FILE:LINE: message`, `line LINE: message` or the message alone, as far
/// as the reader knows where.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ReadError {
    /// The file as the user named it.
    pub file: Option<String>,
    /// 1-based.
    pub line: Option<usize>,
    pub message: String,
}

impl ReadError {
    /// A refusal that needs no place (its message names the files).
    pub fn new(message: impl Into<String>) -> ReadError {
        ReadError {
            file: None,
            line: None,
            message: message.into(),
        }
    }

    /// At line `line` (1-based).
    pub fn at(line: usize, message: impl Into<String>) -> ReadError {
        ReadError {
            line: Some(line),
            ..ReadError::new(message)
        }
    }

    /// The same error, in the file `file`.
    pub fn in_file(self, file: impl fmt::Display) -> ReadError {
        ReadError {
            file: Some(file.to_string()),
            ..self
        }
    }
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (&self.file, self.line) {
            (Some(file), Some(line)) => write!(f, "{file}:{line}: {}", self.message),
            (Some(file), None) => write!(f, "{file}: {}", self.message),
            (None, Some(line)) => write!(f, "line {line}: {}", self.message),
            (None, None) => f.write_str(&self.message),
        }
    }
}

impl std::error::Error for ReadError {}

/// A value in a map's `#` lines that does not parse.
impl From<BadValue> for ReadError {
    fn from(e: BadValue) -> Self {
        ReadError::new(e.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_read_error_shows_as_far_as_it_knows_where() {
        let e = ReadError::at(3, "not UTF-8 text");
        assert_eq!(e.to_string(), "line 3: not UTF-8 text");
        assert_eq!(e.in_file("a.csv").to_string(), "a.csv:3: not UTF-8 text");
        assert_eq!(
            ReadError::new("gone").in_file("b.csv").to_string(),
            "b.csv: gone"
        );
        assert_eq!(ReadError::new("gone").to_string(), "gone");
    }
}
