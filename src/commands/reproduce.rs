//! `hypoid reproduce`: every figure of the paper solved again into a report
//! folder (the report is [`crate::reproduce`]'s).

use super::Run;
use crate::error::CliError;
use crate::reproduce::{figures, write_report};
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct ReproduceCmd {
    /// The report folder (created if missing): the figures' SVG images and README.md.
    #[arg(long, short = 'o')]
    pub output: PathBuf,
    /// Only these figures (e.g. --only fig12,fig05).
    #[arg(long, value_delimiter = ',')]
    pub only: Vec<String>,
}

/// The figures asked for, in the paper's order.
fn chosen(only: &[String]) -> Result<Vec<String>, CliError> {
    let all = figures();
    if let Some(bad) = only.iter().find(|o| !all.contains(o)) {
        return Err(CliError::Input(format!(
            "--only {bad}: no such figure (the paper's are {})",
            all.join(", ")
        )));
    }
    Ok(all
        .into_iter()
        .filter(|id| only.is_empty() || only.contains(id))
        .collect())
}

/// The report folder, created if missing; anything else there is refused.
fn folder(path: &PathBuf) -> Result<(), CliError> {
    match std::fs::metadata(path) {
        Ok(m) if m.is_dir() => Ok(()),
        Ok(_) => Err(CliError::Input(format!(
            "-o {}: exists and is not a directory",
            path.display()
        ))),
        Err(_) => std::fs::create_dir_all(path)
            .map_err(|e| CliError::Other(format!("cannot create {}: {e}", path.display()))),
    }
}

impl Run for ReproduceCmd {
    fn run(&self) -> Result<(), CliError> {
        let ids = chosen(&self.only)?;
        folder(&self.output)?;
        write_report(&ids, &self.output)
    }
}
