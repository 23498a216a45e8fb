//! What validation reports: the field a constraint is about, and why.

use std::fmt;

/// One violated constraint. `fields` names the value(s) it is about, as a
/// file names them (`rk`, `to`): a preset loader reports it at the first of
/// them that the file gives, without reading the message.
#[derive(Clone, Debug, PartialEq)]
pub struct Violation {
    pub fields: Vec<&'static str>,
    pub message: String,
}

impl Violation {
    pub fn new(field: &'static str, message: impl Into<String>) -> Self {
        Violation {
            fields: vec![field],
            message: message.into(),
        }
    }

    /// A constraint between several values.
    pub fn between(fields: &[&'static str], message: impl Into<String>) -> Self {
        Violation {
            fields: fields.to_vec(),
            message: message.into(),
        }
    }

    /// The first field named.
    pub fn field(&self) -> &'static str {
        self.fields.first().copied().unwrap_or("")
    }
}

impl fmt::Display for Violation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

/// `Ok` when nothing is violated.
pub fn result(violations: Vec<Violation>) -> Result<(), Vec<Violation>> {
    if violations.is_empty() {
        Ok(())
    } else {
        Err(violations)
    }
}

impl Violation {
    /// The messages joined with `; `, as one line of an error.
    pub fn joined(violations: &[Violation]) -> String {
        let v: Vec<_> = violations.iter().map(|v| v.message.as_str()).collect();
        v.join("; ")
    }
}

/// A number as a message shows it: as written for ordinary sizes, in short
/// scientific form beyond (1e300, not 301 digits).
pub fn short(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 || !v.is_finite() || (1e-4..1e9).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

#[cfg(test)]
mod tests {
    use super::short;

    #[test]
    fn numbers_in_messages_stay_short() {
        assert_eq!(short(1e300), "1e300");
        assert_eq!(short(-2.5e-9), "-2.5e-9");
        assert_eq!(short(0.57), "0.57");
        assert_eq!(short(-1.0), "-1");
        assert_eq!(short(f64::NAN), "NaN");
    }
}
