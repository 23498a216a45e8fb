//! `hypoid` and `hypoid tui`: the interactive explorer, its configuration
//! and preset checked before the terminal is taken over.

use super::{Cli, Run, emit};
use crate::error::CliError;
use crate::tui::TuiOptions;
use clap::CommandFactory;
use std::io::IsTerminal;

impl Run for TuiOptions {
    fn run(&self) -> Result<(), CliError> {
        explore(self)
    }
}

fn explore(t: &TuiOptions) -> Result<(), CliError> {
    use crate::tui::config;
    let file = config::path(|k| std::env::var(k).ok());
    let cfg = config::load(file.as_deref())?.with(t);
    if t.print_config {
        let from = match file.as_ref().filter(|f| f.exists()) {
            Some(f) => format!("// flags over {}\n", f.display()),
            None => "// flags over the defaults (no config file)\n".into(),
        };
        return emit(&None, &(from + &cfg.to_ron() + "\n"));
    }
    // Check the preset before the terminal is taken over, so that a bad one
    // is reported like everywhere else: file:line:col, exit code 2.
    hypoid_core::Preset::load(&cfg.preset).map_err(|e| {
        match config::preset_origin(t, file.as_deref()) {
            Some(from) => CliError::input_at(from, e),
            None => e.into(),
        }
    })?;
    // Before any escape code: without a terminal there is nothing to draw on.
    if !(std::io::stdin().is_terminal() && std::io::stdout().is_terminal()) {
        return Err(CliError::Other(no_terminal()));
    }
    match crate::tui::run(cfg)? {
        // ended by a signal, the terminal restored and the workers stopped
        Some(signal) => std::process::exit(128 + signal),
        None => Ok(()),
    }
}

/// Why the explorer does not start here, and what works instead: the
/// subcommands that need no terminal, from the command definitions.
fn no_terminal() -> String {
    // (the explorer itself, and the ones that print files for the shell)
    let other = ["tui", "completions", "man", "help"];
    let headless: Vec<String> = Cli::command()
        .get_subcommands()
        .map(|c| c.get_name().to_string())
        .filter(|n| !other.contains(&n.as_str()))
        .collect();
    format!(
        "the explorer needs a terminal, and standard input or output is not one; \
         the headless commands work anywhere: hypoid {} (hypoid --help)",
        headless.join(", ")
    )
}
