//! Why the parameter panel refuses a change: text it cannot read, a
//! parameter the gear section decides, or a setup the core's validations
//! refuse. The status line shows it after `refused: `.

use hypoid_core::SetError;
use hypoid_core::{Metric, Violation};

/// A change of a row refused, with what the status line says of it.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RowError {
    /// The result breaks the core's constraints (joined with `; `).
    #[error("{}", Violation::joined(.0))]
    Invalid(Vec<Violation>),
    /// A parameter the gear section derives, changed on its own.
    #[error("{label} is derived from the gear section here: change {by}")]
    Decided {
        label: &'static str,
        by: &'static str,
    },
    /// A gear row on a preset without a gear section.
    #[error("the preset has no gear section")]
    NoGear,
    #[error("{row}: `{text}` is not a number")]
    NotANumber { row: &'static str, text: String },
    #[error("{row}: `{text}` is not a whole number")]
    NotACount { row: &'static str, text: String },
    #[error("plot: `{0}` is not one of {names}", names = Metric::names())]
    UnknownMetric(String),
    /// The model row's text, as `--set model=…` refuses it.
    #[error(transparent)]
    Set(#[from] SetError),
}

impl From<Vec<Violation>> for RowError {
    fn from(v: Vec<Violation>) -> Self {
        RowError::Invalid(v)
    }
}

#[cfg(test)]
mod tests {
    use super::super::Row;
    use super::super::tests::setup;
    use super::*;

    #[test]
    fn each_refusal_is_its_own_kind_with_the_text_the_status_line_shows() {
        let s = setup();
        let e = Row::Measure.parse(&s, "x").unwrap_err();
        assert_eq!(
            e,
            RowError::NotACount {
                row: "measure",
                text: "x".into()
            }
        );
        assert_eq!(e.to_string(), "measure: `x` is not a whole number");
        let e = Row::Metric.parse(&s, "nope").unwrap_err();
        assert_eq!(
            e.to_string(),
            format!("plot: `nope` is not one of {}", Metric::names())
        );
        assert!(matches!(
            Row::Model.parse(&s, "nope"),
            Err(RowError::Set(SetError::UnknownVariant(_)))
        ));
        // a grid the core refuses: its violations, as the core joins them
        let mut bad = s.clone();
        bad.settings.grid.from = 3.0;
        let core = bad.settings.validate().unwrap_err();
        assert_eq!(
            Row::From.parse(&s, "3").unwrap_err(),
            RowError::Invalid(core)
        );
        assert_eq!(Row::Gear(0).parse(&s, "1").unwrap_err(), RowError::NoGear);
    }
}
