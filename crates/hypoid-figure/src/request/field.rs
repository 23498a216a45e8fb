//! The request's fields and its errors: each error names the fields it
//! is about, and a shell's [`Names`] words them (`--trace`, `trace=`), so
//! that the CLI's messages and Python's say the same in their own terms.

use crate::DrawError;
use crate::data::DataError;
use hypoid_core::Violation;
use hypoid_core::names::Named;
use hypoid_files::WriteError;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use strum::VariantArray;

/// A field of [`super::FigureRequest`] an error can name; its key, as a
/// reason's text refers to it (`{trace}`), is [`Named::name`]'s.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, VariantArray)]
#[serde(rename_all = "snake_case")]
pub enum Field {
    Figure,
    Trace,
    Orbits,
    Map,
    Basins,
    Stability,
    Waterfall,
    Branches,
    Metric,
    Units,
    From,
    To,
    Step,
    Legend,
    Dpi,
    Format,
    Data,
    P,
    V,
    Threads,
    FollowPeriods,
    Samples,
    Seed,
    Direction,
    Signal,
    Orders,
}

/// A field as given, with its value where the CLI's message shows one.
#[derive(Clone, Debug, PartialEq)]
pub struct Given {
    pub field: Field,
    pub value: Option<String>,
}

impl Given {
    pub fn bare(field: Field) -> Given {
        Given { field, value: None }
    }

    pub fn with(field: Field, value: impl Into<String>) -> Given {
        Given {
            field,
            value: Some(value.into()),
        }
    }
}

/// How a shell words the fields.
pub trait Names {
    /// A field in a reason's prose (`--waterfall`).
    fn flag(&self, field: Field) -> String;
    /// A field as given (`--metric f_max`, `a paper figure`).
    fn given(&self, given: &Given) -> String;
}

/// The fields by their keys (`trace`, `metric f_max`): the words of a
/// shell that has none of its own.
pub struct Keys;

impl Names for Keys {
    fn flag(&self, field: Field) -> String {
        field.name().to_string()
    }

    fn given(&self, g: &Given) -> String {
        match &g.value {
            Some(v) => format!("{} {v}", g.field.name()),
            None => g.field.name().to_string(),
        }
    }
}

/// A request refused before anything is solved.
#[derive(Clone, Debug, PartialEq)]
pub enum RequestError {
    /// Two modes or more, in the request's order.
    Modes(Vec<Given>),
    /// An option the mode would ignore; `mode` none for a response.
    Ignored {
        given: Given,
        mode: Option<Given>,
        why: &'static str,
    },
    /// A value refused on its own: `{given}: {why}`.
    Bad { given: Given, why: String },
    /// The map's axis refused: `{map} {why}`.
    Axis(String),
    /// The output's extension names no format, and none was given.
    NoFormat(PathBuf),
    /// No paper figure of that name.
    NoFigure(String),
}

/// `{key}` in a reason, in the shell's words.
fn fill(text: &str, names: &dyn Names) -> String {
    let mut out = text.to_string();
    for &f in Field::all() {
        let key = format!("{{{}}}", f.name());
        if out.contains(&key) {
            out = out.replace(&key, &names.flag(f));
        }
    }
    out
}

impl RequestError {
    /// The message, in the shell's words.
    pub fn words(&self, names: &dyn Names) -> String {
        match self {
            RequestError::Modes(given) => {
                let given: Vec<String> = given.iter().map(|g| names.given(g)).collect();
                fill(
                    &format!(
                        "{}: one figure at a time (a response, a paper figure, {{trace}}, {{orbits}}, {{map}}, {{basins}}, {{stability}} or {{waterfall}})",
                        given.join(" with ")
                    ),
                    names,
                )
            }
            RequestError::Ignored { given, mode, why } => {
                let what = mode
                    .as_ref()
                    .map_or_else(|| "a response".to_string(), |m| names.given(m));
                format!("{} with {what}: {}", names.given(given), fill(why, names))
            }
            RequestError::Bad { given, why } => {
                format!("{}: {}", names.given(given), fill(why, names))
            }
            RequestError::Axis(why) => format!("{} {why}", names.flag(Field::Map)),
            RequestError::NoFormat(path) => fill(
                &format!(
                    "{}: a figure is .svg, .png or .pdf (the extension says which, or {{format}})",
                    path.display()
                ),
                names,
            ),
            RequestError::NoFigure(name) => format!(
                "`{name}`: no figure of that name (the paper's are fig02 … fig12: see `hypoid presets`)"
            ),
        }
    }
}

/// Why a figure was not written.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    /// Bad input, to be worded by the shell ([`RequestError::words`]).
    #[error("{}", .0.words(&Keys))]
    Request(RequestError),
    /// Settings the core refuses (the map's).
    #[error("{}", Violation::joined(.0))]
    Invalid(Vec<Violation>),
    /// A solve that failed.
    #[error("{0}")]
    Failed(String),
    #[error(transparent)]
    Draw(#[from] DrawError),
    #[error(transparent)]
    Write(#[from] WriteError),
    #[error(transparent)]
    Data(#[from] DataError),
    /// The source asked to stop: nothing written.
    #[error("stopped")]
    Stopped,
}

impl From<RequestError> for FigureError {
    fn from(e: RequestError) -> Self {
        FigureError::Request(e)
    }
}
