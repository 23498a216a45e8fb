//! `hypoid`: a terminal explorer for hypoid gear dynamics. With no subcommand
//! it opens the explorer; the other subcommands drive the same core headless.

use clap::{CommandFactory, Parser, Subcommand};
use hypoid::bench::{self, BenchCmd};
use hypoid::cli::{self, CliError, SweepCmd};
use hypoid::continuation::{self, BoundariesCmd, ContinueCmd};
use hypoid::figure::{self, FigureCmd};
use hypoid::map::{self, MapCmd, MergeCmd};
use hypoid::trace::{self as trace_cmd, TraceCmd};
use hypoid::tui::TuiOptions;

mod man;

#[derive(Parser, Debug)]
#[command(
    name = "hypoid",
    version,
    about = "Frequency response of a nonlinear time-varying hypoid gear pair (backlash, asymmetric drive/coast mesh stiffness)",
    long_about = None,
    args_conflicts_with_subcommands = true
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    /// With no subcommand: the explorer's options.
    #[command(flatten)]
    tui: TuiOptions,
}

#[derive(Subcommand, Debug)]
enum Command {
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
    /// Join the shards of a map into the map one run writes, checking that
    /// they are of one map and hold every row once.
    Merge(MergeCmd),
    /// Paper-style figures as SVG or PNG: a frequency response, every panel
    /// of a paper figure, a time history, a map.
    Figure(FigureCmd),
    /// Time history (t, p, v, F) of the steady state at one frequency.
    Trace(TraceCmd),
    /// List the embedded presets, or print one (`presets show NAME`).
    Presets {
        #[command(subcommand)]
        action: Option<PresetsAction>,
    },
    /// Time a full sweep of both directions (and optionally check its accuracy).
    Bench(BenchCmd),
    /// Run every figure of the paper and write a report of what holds: images and README.md.
    Reproduce(hypoid::reproduce::ReproduceCmd),
    /// Print a shell's completion script, e.g. `hypoid completions bash >
    /// ~/.local/share/bash-completion/completions/hypoid`.
    Completions {
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
    /// Print the manual page (roff), e.g. `hypoid man | man -l -`; with
    /// `--dir`, write it and one page per subcommand there (hypoid-sweep.1, …).
    Man {
        #[arg(long)]
        dir: Option<std::path::PathBuf>,
    },
}

#[derive(Subcommand, Debug)]
enum PresetsAction {
    /// Print a preset's RON text.
    Show { name: String },
}

fn explore(t: &TuiOptions) -> Result<(), CliError> {
    use hypoid::tui::config;
    let file = config::path(|k| std::env::var(k).ok());
    let cfg = config::load(file.as_deref())
        .map_err(CliError::Input)?
        .with(t);
    if t.print_config {
        let from = match file.as_ref().filter(|f| f.exists()) {
            Some(f) => format!("// flags over {}\n", f.display()),
            None => "// flags over the defaults (no config file)\n".into(),
        };
        return cli::emit(&None, &(from + &cfg.to_ron() + "\n"));
    }
    // Check the preset before the terminal is taken over, so that a bad one
    // is reported like everywhere else: file:line:col, exit code 2.
    hypoid_core::Preset::load(&cfg.preset).map_err(|e| {
        CliError::Input(match config::preset_origin(t, file.as_deref()) {
            Some(from) => format!("{from}: {e}"),
            None => e.to_string(),
        })
    })?;
    // Before any escape code: without a terminal there is nothing to draw on.
    use std::io::IsTerminal;
    if !(std::io::stdin().is_terminal() && std::io::stdout().is_terminal()) {
        return Err(CliError::Other(no_terminal()));
    }
    match hypoid::tui::run(cfg).map_err(CliError::Other)? {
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

/// The headless commands end on SIGTERM, SIGINT, SIGHUP or SIGQUIT with
/// 128 + the signal, and leave no temporary file of a write in progress.
fn end_cleanly_on_signals() {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGQUIT, SIGTERM};
    let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGTERM, SIGINT, SIGHUP, SIGQUIT])
    else {
        return;
    };
    let _ = std::thread::Builder::new()
        .name("hypoid-signals".into())
        .spawn(move || {
            if let Some(s) = signals.forever().next() {
                hypoid_core::export::remove_current_temporary();
                if let Some(note) = hypoid::map::interrupted_note() {
                    hypoid::out::stderr(&note);
                }
                std::process::exit(128 + s);
            }
        });
}

fn main() {
    let cli = Cli::parse();
    // (the explorer handles its own signals: it must restore the terminal)
    if !matches!(cli.command, None | Some(Command::Tui(_))) {
        end_cleanly_on_signals();
    }
    let result: Result<(), CliError> = match &cli.command {
        None => explore(&cli.tui),
        Some(Command::Tui(t)) => explore(t),
        Some(Command::Sweep(c)) => cli::run_sweep(c),
        Some(Command::Trace(c)) => trace_cmd::run_trace(c),
        Some(Command::Map(c)) => map::run_map(c),
        Some(Command::Figure(c)) => figure::run_figure(c),
        Some(Command::Merge(c)) => map::run_merge(c),
        Some(Command::Continue(c)) => continuation::run_continue(c),
        Some(Command::Boundaries(c)) => continuation::run_boundaries(c),
        Some(Command::Presets { action }) => cli::run_presets(match action {
            Some(PresetsAction::Show { name }) => Some(name.as_str()),
            None => None,
        }),
        Some(Command::Bench(c)) => bench::run_bench(c),
        Some(Command::Reproduce(c)) => hypoid::reproduce::run_reproduce(c),
        Some(Command::Completions { shell }) => {
            let mut out = Vec::new();
            clap_complete::generate(*shell, &mut Cli::command(), "hypoid", &mut out);
            cli::emit(&None, &String::from_utf8_lossy(&out))
        }
        Some(Command::Man { dir }) => man::write(Cli::command(), dir.as_deref()),
    };
    if let Err(e) = result {
        hypoid::out::stderr(&format!("hypoid: {}", e.message()));
        std::process::exit(e.code());
    }
}
