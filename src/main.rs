//! `hypoid`: a terminal explorer for hypoid gear dynamics. With no subcommand
//! it opens the explorer; the other subcommands drive the same core headless
//! (see `hypoid::commands`).

use clap::Parser;
use hypoid::commands::{self, Cli};

fn main() {
    let cli = Cli::parse();
    if !cli.explores() {
        commands::end_cleanly_on_signals();
    }
    if let Err(e) = commands::run(&cli) {
        hypoid::out::stderr(&format!("hypoid: {}", e.message()));
        std::process::exit(e.code());
    }
}
