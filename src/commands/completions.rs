//! `hypoid completions SHELL`: the shell's completion script, from the
//! command definitions.

use super::{Cli, Run, emit};
use crate::error::CliError;
use clap::{Args, CommandFactory};

#[derive(Args, Debug)]
pub struct CompletionsCmd {
    #[arg(value_enum)]
    pub shell: clap_complete::Shell,
}

impl Run for CompletionsCmd {
    fn run(&self) -> Result<(), CliError> {
        let mut out = Vec::new();
        clap_complete::generate(self.shell, &mut Cli::command(), "hypoid", &mut out);
        emit(&None, &String::from_utf8_lossy(&out))
    }
}
