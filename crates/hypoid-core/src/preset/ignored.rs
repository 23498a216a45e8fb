//! What a preset gives that its model does not read (`ParamId::used_by`):
//! the preset is still used, and each such value is a [`Warning`] at its
//! place, for the caller to show (the CLI on standard error, the explorer
//! in its messages). The core prints nothing.

use super::locate;
use crate::model::Params;
use crate::names::Named;
use crate::param::ParamId;
use std::fmt;

/// Something a preset gives that changes nothing, and where it is.
#[derive(Clone, Debug, PartialEq)]
pub struct Warning {
    /// The file (or embedded name) the place is in: the preset, or its
    /// mesh table.
    pub origin: String,
    /// 1-based, in characters.
    pub line: usize,
    pub col: usize,
    pub message: String,
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}:{}:{}: {}",
            self.origin, self.line, self.col, self.message
        )
    }
}

/// The series of the coast side's variation, which a model reads exactly
/// when it reads k2a.
const COAST_SERIES: &str = "k2";

/// Each value of `params` (as `text`, named `origin`, states it) that its
/// model does not read. A value at Table 1's is left alone: stating it
/// changes nothing either way, and a saved preset states every parameter.
pub fn in_params(text: &str, origin: &str, params: &Params) -> Vec<Warning> {
    let model = params.model;
    let table1 = Params::default();
    let mut out = Vec::new();
    let mut warn = |(line, col): (usize, usize), message: String| {
        out.push(Warning {
            origin: origin.to_string(),
            line,
            col,
            message,
        });
    };
    for id in params.ignored() {
        let v = params.get(id);
        let Some(at) = locate::value_position(text, &["params", id.name()]) else {
            continue;
        };
        if v != table1.get(id) {
            let message = format!(
                "params {} = {}: the {} model ignores this parameter",
                id.name(),
                crate::violation::short(v),
                model.name()
            );
            warn(at, message);
        }
    }
    // (an empty series is Table 1's)
    let read = ParamId::K2a.used_by(model) || params.harmonics.k2.is_empty();
    let series = locate::value_position(text, &["params", "harmonics", COAST_SERIES]);
    if let Some(at) = series.filter(|_| !read) {
        let message = format!(
            "params harmonics {COAST_SERIES}: the {} model ignores this series",
            model.name()
        );
        warn(at, message);
    }
    out
}

/// A mesh table's column the model does not read: `columns` as
/// [`super::table::columns`] gives them, in the table `csv` named `origin`.
pub fn in_table(
    csv: &str,
    origin: &str,
    columns: &[(&'static str, usize)],
    params: &Params,
) -> Vec<Warning> {
    let model = params.model;
    columns
        .iter()
        .filter(|(col, _)| *col == COAST_SERIES && !ParamId::K2a.used_by(model))
        .map(|&(col, byte)| {
            let (line, col_at) = locate::line_col(csv, byte);
            Warning {
                origin: origin.to_string(),
                line,
                col: col_at,
                message: format!(
                    "column {col}: the {} model ignores this column",
                    model.name()
                ),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Variant;

    #[test]
    fn a_value_the_model_ignores_is_warned_of_at_its_place_unless_it_is_table_1s() {
        let text = "(\n  title: \"x\",\n  params: (\n    model: ltv,\n    k2a: 0.2,\n    rk: 1.24,\n    harmonics: (k2: [(0.01, 0.0)]),\n  ),\n)\n";
        let mut p = Params {
            model: Variant::Ltv,
            k2a: 0.2,
            ..Params::default()
        };
        p.harmonics.k2 = vec![(0.01, 0.0)];
        let w = in_params(text, "f.ron", &p);
        let shown: Vec<String> = w.iter().map(std::string::ToString::to_string).collect();
        // rk is ignored too, but at Table 1's 1.24
        assert_eq!(
            shown,
            [
                "f.ron:5:10: params k2a = 0.2: the ltv model ignores this parameter",
                "f.ron:7:21: params harmonics k2: the ltv model ignores this series",
            ]
        );
        // the full model reads them all
        p.model = Variant::Full;
        assert_eq!(in_params(text, "f.ron", &p), []);
    }
}
