//! How a command fails: [`CliError`], bad input (exit code 2) or anything
//! else (exit code 1), with `From` impls from the typed errors of the
//! libraries below the commands, so that a command says `?` and the kind
//! and message follow from the error's type.

use hypoid_core::Violation;
pub use hypoid_core::map::BadValue;
use hypoid_core::preset::PresetError;

/// An error and the exit code it maps to.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// Bad input: exit code 2.
    #[error("{0}")]
    Input(String),
    /// Anything else: exit code 1.
    #[error("{0}")]
    Other(String),
}

impl CliError {
    pub fn code(&self) -> i32 {
        match self {
            CliError::Input(_) => 2,
            CliError::Other(_) => 1,
        }
    }

    pub fn message(&self) -> &str {
        match self {
            CliError::Input(m) | CliError::Other(m) => m,
        }
    }

    /// Bad input with `context` before its message (`--set rk=0: …`).
    pub fn input_at(context: impl std::fmt::Display, e: impl std::fmt::Display) -> CliError {
        CliError::Input(format!("{context}: {e}"))
    }
}

/// A preset that does not load is bad input, at file:line:col.
impl From<PresetError> for CliError {
    fn from(e: PresetError) -> Self {
        CliError::Input(e.to_string())
    }
}

/// Violated constraints are bad input, joined with `; `.
impl From<Vec<Violation>> for CliError {
    fn from(e: Vec<Violation>) -> Self {
        CliError::Input(Violation::joined(&e))
    }
}

/// A map file that cannot be read or kept is bad input, at FILE:LINE.
impl From<hypoid_core::map::ReadError> for CliError {
    fn from(e: hypoid_core::map::ReadError) -> Self {
        CliError::Input(e.to_string())
    }
}

/// A value that does not parse (a flag's, a file name's extension) is bad input.
impl From<BadValue> for CliError {
    fn from(e: BadValue) -> Self {
        CliError::Input(e.to_string())
    }
}

/// `--data DIR` that cannot be written.
impl From<crate::figure::data::DataError> for CliError {
    fn from(e: crate::figure::data::DataError) -> Self {
        CliError::Other(e.to_string())
    }
}

/// A file that cannot be written (see [`crate::files`]).
impl From<crate::files::WriteError> for CliError {
    fn from(e: crate::files::WriteError) -> Self {
        CliError::Other(e.to_string())
    }
}

/// A figure that cannot be drawn (see [`crate::figure::DrawError`]).
impl From<crate::figure::DrawError> for CliError {
    fn from(e: crate::figure::DrawError) -> Self {
        CliError::Other(e.to_string())
    }
}

/// A config file of the explorer's that is refused is bad input, at
/// file:line:col.
impl From<crate::tui::config::ConfigError> for CliError {
    fn from(e: crate::tui::config::ConfigError) -> Self {
        CliError::Input(e.to_string())
    }
}

/// The explorer failing to start or losing its terminal (see
/// [`crate::tui::ExplorerError`]); its preset was checked before, as input.
impl From<crate::tui::ExplorerError> for CliError {
    fn from(e: crate::tui::ExplorerError) -> Self {
        CliError::Other(e.to_string())
    }
}
