//! `hypoid`: a terminal explorer for hypoid gear dynamics. With no subcommand
//! it opens the explorer; the other subcommands drive the same core headless.

use clap::{Parser, Subcommand};
use hypoid::cli::{self, BenchCmd, CliError, SweepCmd, TraceCmd};

#[derive(Parser, Debug)]
#[command(
    name = "hypoid",
    version,
    about = "Frequency response of a nonlinear time-varying hypoid gear pair (backlash, asymmetric drive/coast mesh stiffness)",
    long_about = None
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Solve up and down frequency sweeps and print every point's metrics.
    Sweep(SweepCmd),
    /// Time history (t, p, v, F) of the steady state at one frequency.
    Trace(TraceCmd),
    /// List the embedded presets, or print one (`presets show NAME`).
    Presets {
        #[command(subcommand)]
        action: Option<PresetsAction>,
    },
    /// Time a full sweep of both directions (and optionally check its accuracy).
    Bench(BenchCmd),
}

#[derive(Subcommand, Debug)]
enum PresetsAction {
    /// Print a preset's RON text.
    Show { name: String },
}

fn main() {
    let cli = Cli::parse();
    let result: Result<(), CliError> = match &cli.command {
        None => Err(CliError::Input(
            "the explorer is not built yet: use a subcommand (see --help)".into(),
        )),
        Some(Command::Sweep(c)) => cli::run_sweep(c),
        Some(Command::Trace(c)) => cli::run_trace(c),
        Some(Command::Presets { action }) => cli::run_presets(match action {
            Some(PresetsAction::Show { name }) => Some(name.as_str()),
            None => None,
        }),
        Some(Command::Bench(c)) => cli::run_bench(c),
    };
    if let Err(e) = result {
        eprintln!("hypoid: {}", e.message());
        std::process::exit(e.code());
    }
}
