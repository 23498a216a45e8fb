//! `hypoid presets`: the embedded presets listed, or one printed.

use super::{Run, emit};
use crate::error::CliError;
use clap::{Args, Subcommand};
use hypoid_core::preset::{self, Preset};

#[derive(Args, Debug)]
pub struct PresetsCmd {
    #[command(subcommand)]
    pub action: Option<PresetsAction>,
}

#[derive(Subcommand, Debug)]
pub enum PresetsAction {
    /// Print a preset's RON text.
    Show { name: String },
}

impl Run for PresetsCmd {
    fn run(&self) -> Result<(), CliError> {
        run_presets(match &self.action {
            Some(PresetsAction::Show { name }) => Some(name.as_str()),
            None => None,
        })
    }
}

fn run_presets(show: Option<&str>) -> Result<(), CliError> {
    match show {
        Some(name) => {
            let (_, p) = Preset::load(name)?;
            match preset::embedded().iter().find(|(n, _)| *n == name) {
                Some((_, text)) => emit(&None, text),
                None => emit(&None, &p.to_ron()),
            }
        }
        None => {
            let mut out = String::new();
            let width = preset::embedded()
                .iter()
                .map(|(n, _)| n.len())
                .max()
                .unwrap_or(0);
            for (name, text) in preset::embedded() {
                let title = Preset::parse(text, name)
                    .map(|p| p.title)
                    .unwrap_or_default();
                out += &format!("{name:<width$}  {title}\n");
            }
            emit(&None, &out)
        }
    }
}
