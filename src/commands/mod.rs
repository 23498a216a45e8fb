//! The subcommands of `hypoid`, one module each, over the libraries of the
//! crate (which never import a command): the only place clap's derives and
//! [`CliError`]'s exit codes meet the core.
//!
//! A subcommand is a type that derives clap's `Args` and implements
//! [`Run`], in a file of its own here. Adding one is that file, its `mod`
//! line and its [`Command`] variant; the `match` in [`run`] is exhaustive,
//! so the compiler names the arm that is missing, and the variant's type
//! must implement [`Run`]. (An enum over a trait object: clap needs the
//! variants to derive the parser, and a `match` is what the compiler checks.)
//!
//! What the commands share: [`args`] (which case, how it is solved, the grid,
//! units, formats) and [`case`] (the case loaded and checked, each refusal
//! naming its flag).

mod args;
mod attractors;
mod basin_args;
mod basin_case;
mod basins;
mod bench;
mod boundaries;
mod case;
mod completions;
mod continuation;
mod r#continue;
mod explore;
mod figure;
mod man;
mod map;
mod merge;
mod presets;
mod reproduce;
mod stability;
mod sweep;
mod trace;
mod waterfall;

pub use args::{
    CaseArgs, Format, GridArgs, SignalArg, SolveArgs, Units, Which, at_least, flag_value, named,
    top_order,
};
pub use attractors::AttractorsCmd;
pub use basin_args::{BoxArgs, SampleArgs};
pub use basins::BasinsCmd;
pub use bench::BenchCmd;
pub use boundaries::BoundariesCmd;
pub use case::{csv_with, load_case, refused, scales, settings, solve_sweeps};
pub use completions::CompletionsCmd;
pub use r#continue::ContinueCmd;
pub use figure::FigureCmd;
pub use man::ManCmd;
pub use map::MapCmd;
pub use merge::MergeCmd;
pub use presets::PresetsCmd;
pub use reproduce::ReproduceCmd;
pub use stability::StabilityCmd;
pub use sweep::SweepCmd;
pub use trace::TraceCmd;
pub use waterfall::WaterfallCmd;

pub use crate::error::CliError;
pub use crate::out::{emit, emit_with};
use crate::tui::TuiOptions;
use clap::{Parser, Subcommand};

/// A subcommand: what it does with its parsed arguments.
pub trait Run {
    fn run(&self) -> Result<(), CliError>;
}

#[derive(Parser, Debug)]
#[command(
    name = "hypoid",
    version,
    about = "Frequency response of a nonlinear time-varying hypoid gear pair (backlash, asymmetric drive/coast mesh stiffness)",
    long_about = None,
    args_conflicts_with_subcommands = true
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
    /// With no subcommand: the explorer's options.
    #[command(flatten)]
    pub tui: TuiOptions,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Open the interactive explorer (the default with no subcommand).
    Tui(TuiOptions),
    /// Solve up and down frequency sweeps and print every point's metrics.
    Sweep(SweepCmd),
    /// Continue every branch of periodic orbits through a range of ω or a
    /// parameter, stable or not, with its folds, period doublings and grazings.
    Continue(ContinueCmd),
    /// Continue the folds, period doublings and grazings of the ω-branches
    /// in a second parameter: boundary curves in the (ω, parameter) plane.
    Boundaries(BoundariesCmd),
    /// Map over ω and a second parameter: up and down sweeps at every value
    /// of it, over every core, or in shards for a cluster.
    Map(MapCmd),
    /// Every attractor at one frequency in a box of initial states, with
    /// its basin's share, and the unstable orbits between them.
    #[command(long_about = attractors::LONG)]
    Attractors(AttractorsCmd),
    /// Basins of attraction on a grid of initial states at one frequency:
    /// which attractor each settles on.
    #[command(long_about = basins::LONG)]
    Basins(BasinsCmd),
    /// Basin stability along ω: each attractor's share of random initial
    /// states at every frequency of a grid.
    #[command(long_about = stability::LONG)]
    Stability(StabilityCmd),
    /// Join the shards of a map (or of basins, or of stability) into the
    /// file one run writes, checking that they are of one run and hold
    /// every row once.
    Merge(MergeCmd),
    /// Paper-style figures as SVG or PNG: a frequency response, every panel
    /// of a paper figure, a time history, a map.
    Figure(FigureCmd),
    /// Time history (t, p, v, F) of the steady state at one frequency.
    Trace(TraceCmd),
    /// The order waterfall: the spectrum of F or p by order of the mesh
    /// frequency at every point of the sweeps (the NVH view).
    Waterfall(WaterfallCmd),
    /// List the embedded presets, or print one (`presets show NAME`).
    Presets(PresetsCmd),
    /// Time a full sweep of both directions (and optionally check its accuracy).
    Bench(BenchCmd),
    /// Run every figure of the paper and write a report of what holds: images and README.md.
    Reproduce(ReproduceCmd),
    /// Print a shell's completion script, e.g. `hypoid completions bash >
    /// ~/.local/share/bash-completion/completions/hypoid`.
    Completions(CompletionsCmd),
    /// Print the manual page (roff), e.g. `hypoid man | man -l -`; with
    /// `--dir`, write it and one page per subcommand there (hypoid-sweep.1, …).
    Man(ManCmd),
}

impl Cli {
    /// Whether the command is the explorer, which handles its own signals
    /// (it must restore the terminal).
    pub fn explores(&self) -> bool {
        matches!(self.command, None | Some(Command::Tui(_)))
    }
}

/// Runs the parsed command line.
pub fn run(cli: &Cli) -> Result<(), CliError> {
    let command: &dyn Run = match &cli.command {
        None => &cli.tui,
        Some(Command::Tui(c)) => c,
        Some(Command::Sweep(c)) => c,
        Some(Command::Continue(c)) => c,
        Some(Command::Boundaries(c)) => c,
        Some(Command::Map(c)) => c,
        Some(Command::Attractors(c)) => c,
        Some(Command::Basins(c)) => c,
        Some(Command::Stability(c)) => c,
        Some(Command::Merge(c)) => c,
        Some(Command::Figure(c)) => c,
        Some(Command::Trace(c)) => c,
        Some(Command::Waterfall(c)) => c,
        Some(Command::Presets(c)) => c,
        Some(Command::Bench(c)) => c,
        Some(Command::Reproduce(c)) => c,
        Some(Command::Completions(c)) => c,
        Some(Command::Man(c)) => c,
    };
    command.run()
}

/// The headless commands end on SIGTERM, SIGINT, SIGHUP or SIGQUIT with
/// 128 + the signal, and leave no temporary file of a write in progress.
pub fn end_cleanly_on_signals() {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGQUIT, SIGTERM};
    let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGTERM, SIGINT, SIGHUP, SIGQUIT])
    else {
        return;
    };
    let _ = std::thread::Builder::new()
        .name("hypoid-signals".into())
        .spawn(move || {
            if let Some(s) = signals.forever().next() {
                if let Some(partial) = crate::files::on_signal() {
                    crate::out::stderr(&map::interrupted_note(&partial));
                }
                std::process::exit(128 + s);
            }
        });
}
