//! The report of `hypoid reproduce`: every figure of the paper solved
//! again, its images written, and a README that sets the paper's claims
//! about each figure beside what was measured.

pub mod basins;
mod claims;
mod events;
pub mod measure;
#[cfg(test)]
mod readings_tests;
mod report;
mod solve;
mod text;
mod variants;

use crate::error::CliError;
use std::path::Path;
use std::time::Instant;

pub use solve::figures;

/// Solves the figures `ids` (of [`figures`]), writes their images and the
/// README into the folder `dir`.
pub fn write_report(ids: &[String], dir: &Path) -> Result<(), CliError> {
    let start = Instant::now();
    let mut done: Vec<solve::Solved> = Vec::new();
    let mut sections = Vec::new();
    let mut scores = Vec::new();
    for id in ids {
        let fig = solve::solve(id, dir)?;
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
        scores.push(report::Score::of(&title, &claims));
        done.push(fig);
    }
    let readme = dir.join("README.md");
    let text = report::document(&scores, &sections);
    crate::files::atomic_write(&readme, text.as_bytes())?;
    crate::out::stderr(&format!(
        "wrote {} in {:.1} s",
        readme.display(),
        start.elapsed().as_secs_f64()
    ));
    Ok(())
}
