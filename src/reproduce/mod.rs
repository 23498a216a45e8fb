//! `hypoid reproduce`: every figure of the paper solved again, its images
//! written, and a README that sets the paper's claims about each figure
//! beside what was measured.

mod claims;
mod events;
mod measure;
mod report;
mod solve;
mod text;

use crate::cli::CliError;
use std::path::PathBuf;
use std::time::Instant;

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
    let all = solve::figures();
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

pub fn run_reproduce(cmd: &ReproduceCmd) -> Result<(), CliError> {
    let ids = chosen(&cmd.only)?;
    folder(&cmd.output)?;
    let start = Instant::now();
    let mut done: Vec<solve::Solved> = Vec::new();
    let mut sections = Vec::new();
    for id in &ids {
        let fig = solve::solve(id, &cmd.output)?;
        let (title, claims) = claims::of(&fig, &done);
        let held = claims
            .iter()
            .filter(|c| c.verdict == claims::Verdict::Holds)
            .count();
        crate::out::stderr(&format!(
            "{id}: {} panel(s) in {:.1} s; {held} of {} claims hold in full",
            fig.cases.len(),
            fig.seconds,
            claims.len()
        ));
        sections.push(report::section(&fig, &title, &claims));
        done.push(fig);
    }
    let readme = cmd.output.join("README.md");
    let text = report::document(&sections);
    hypoid_core::export::atomic_write(&readme, text.as_bytes())
        .map_err(|e| CliError::Other(format!("cannot write {}: {e}", readme.display())))?;
    crate::out::stderr(&format!(
        "wrote {} in {:.1} s",
        readme.display(),
        start.elapsed().as_secs_f64()
    ));
    Ok(())
}
