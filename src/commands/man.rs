//! The manual pages. clap_mangen renders the synopsis, the options and the
//! subcommands from the argument definitions; the sections it cannot know
//! are composed here: the explorer's keys (from the one key table), exit
//! status, environment, files, and examples (from the README's shell blocks).
//! `hypoid man` prints the top page, or writes it and a page per subcommand
//! into a folder.

use super::{Cli, Run, emit};
use crate::error::CliError;
use crate::tui::keys::{BINDINGS, Mode};
use clap::{Args, CommandFactory};
use clap_mangen::Man;
use clap_mangen::roff::{Roff, bold, italic, roman};
use std::io;

#[derive(Args, Debug)]
pub struct ManCmd {
    #[arg(long)]
    pub dir: Option<std::path::PathBuf>,
}

impl Run for ManCmd {
    fn run(&self) -> Result<(), CliError> {
        write(Cli::command(), self.dir.as_deref())
    }
}

/// The README, for its examples: the page shows what the README runs.
const README: &str = include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md"));

/// What the program is, beyond the one line of NAME.
const DESCRIPTION: &[&str] = &[
    "Computes the frequency response of the nonlinear time-varying hypoid gear pair \
     of the paper \"Effect of tooth mesh stiffness asymmetric nonlinearity for drive and \
     coast sides on hypoid gear dynamics\": backlash, drive and coast mesh stiffness that \
     differ and vary with the mesh, time-varying rotation radii, transmission-error \
     excitation. Up and down sweeps with continuation show the jumps and the hysteresis; \
     every steady state is classified by tooth impact and its Floquet stability.",
    "With no subcommand it opens the explorer, a full-screen terminal interface that \
     re-solves and redraws while a parameter is turned (keys below). The subcommands \
     drive the same solver headless, for batch work and scripts; every one has --help.",
];

/// The exit codes, as `CliError` and the signal handlers give them.
const EXIT_STATUS: &[(&str, &str)] = &[
    ("0", "Success."),
    (
        "1",
        "A failure other than bad input: a solution that failed, a file that cannot be \
         written, the explorer without a terminal.",
    ),
    (
        "2",
        "Bad input: an unknown or invalid flag or value, a preset that does not parse or \
         validate. The message names what is wrong and where (file:line:col for presets).",
    ),
    (
        "128+N",
        "Ended by signal N (SIGHUP 129, SIGINT 130, SIGQUIT 131, SIGTERM 143): the terminal \
         is restored and no temporary file of a write in progress is left.",
    ),
];

/// Every environment variable the program reads (and the cluster recipes).
const ENVIRONMENT: &[(&str, &str)] = &[
    (
        "NO_COLOR",
        "Set and not empty: the explorer draws without colour (the down sweep dashed, \
         map cells as glyphs), as --theme mono.",
    ),
    (
        "TERM",
        "linux, vt100, vt102, vt220, ansi or cons25: ASCII only. dumb: the explorer \
         refuses to start. A name with 256color (or COLORTERM) allows 256 colours.",
    ),
    (
        "COLORTERM",
        "Set: 256 colours are used; else the basic 16 unless TERM says so.",
    ),
    (
        "LC_ALL, LC_CTYPE, LANG",
        "The first set and not empty is the locale: not UTF-8 (or none) draws ASCII \
         only; --unicode overrides.",
    ),
    (
        "XDG_CONFIG_HOME",
        "The folder of the config file, hypoid/config.ron under it.",
    ),
    (
        "HOME",
        "Without XDG_CONFIG_HOME: the config file is ~/.config/hypoid/config.ron.",
    ),
    (
        "HYPOID_FAULT",
        "ui or worker: a panic on purpose in the explorer, for its end-to-end tests only.",
    ),
    (
        "HYPOID_SHARDS",
        "The shard count of the cluster recipes docs/recipes/slurm-map.sh and \
         parallel-map.sh (16 by default).",
    ),
];

const FILES: &[(&str, &str)] = &[
    (
        "$XDG_CONFIG_HOME/hypoid/config.ron, else ~/.config/hypoid/config.ron",
        "The explorer's options (fps, marker, mouse, theme, ascii, preset); flags override \
         them; hypoid --print-config shows what is in effect.",
    ),
    (
        "./presets/*.ron, ./*.ron",
        "Presets the explorer's picker lists beside the embedded ones.",
    ),
    (
        "FILE.partial",
        "A map being written to -o FILE, renamed to FILE once whole; --resume continues it.",
    ),
];

/// A page assembled from pieces, each of which roff starts with the same
/// preamble (the apostrophe string): it is kept once, at the top.
struct Page {
    text: String,
    preamble: String,
}

impl Page {
    fn new() -> Page {
        Page {
            text: String::new(),
            preamble: Roff::new().render(),
        }
    }

    fn push(&mut self, piece: &str) {
        match piece.strip_prefix(&self.preamble) {
            Some(rest) if !self.text.is_empty() => self.text += rest,
            _ => self.text += piece,
        }
    }

    /// One of clap_mangen's sections.
    fn clap(
        &mut self,
        man: &Man,
        f: fn(&Man, &mut dyn io::Write) -> io::Result<()>,
    ) -> io::Result<()> {
        let mut out = Vec::new();
        f(man, &mut out)?;
        self.push(&String::from_utf8_lossy(&out));
        Ok(())
    }

    fn roff(&mut self, roff: &Roff) {
        self.push(&roff.render());
    }
}

/// Tagged paragraphs under a heading: `.TP`, the tag in bold, the text.
fn tagged(roff: &mut Roff, heading: &str, items: &[(&str, &str)]) {
    roff.control("SH", [heading]);
    for (tag, text) in items {
        roff.control("TP", []);
        roff.text([bold(*tag)]);
        roff.text([roman(*text)]);
    }
}

/// The key table by mode, in the order the modes first appear in it.
fn keys(roff: &mut Roff) {
    roff.control("SH", ["KEYS"]);
    roff.text([roman(
        "In the explorer (? shows them too). Ctrl-C quits from anywhere.",
    )]);
    let mut modes: Vec<Mode> = Vec::new();
    for b in BINDINGS {
        if !modes.contains(&b.mode) {
            modes.push(b.mode);
        }
    }
    for mode in modes {
        roff.control("SS", [mode.title()]);
        // a binding a line, without the blank line between tagged paragraphs
        roff.control("PD", ["0"]);
        for b in BINDINGS.iter().filter(|b| b.mode == mode) {
            roff.control("TP", ["10"]);
            roff.text([bold(b.label)]);
            roff.text([roman(b.what)]);
        }
        roff.control("PD", []);
    }
}

/// The README's examples: each run of `cargo run --release -- …` lines in
/// its shell blocks, after the comment lines that explain it, as `hypoid …`.
pub fn examples() -> Vec<(String, Vec<String>)> {
    let mut out: Vec<(String, Vec<String>)> = Vec::new();
    let (mut in_block, mut said) = (false, Vec::<String>::new());
    // (each block starts an example of its own, commented or not)
    let mut fresh = true;
    for line in README.lines() {
        if line.starts_with("```") {
            in_block = !in_block && (line == "```sh" || line == "```bash");
            said.clear();
            fresh = true;
            continue;
        }
        let line = line.trim();
        if !in_block {
            continue;
        }
        if line.contains("cargo run --release -- ") {
            let cmd = line.replace("cargo run --release --", "hypoid");
            match out.last_mut() {
                Some((_, cmds)) if said.is_empty() && !fresh => cmds.push(cmd),
                _ => out.push((said.join(" "), vec![cmd])),
            }
            said.clear();
            fresh = false;
        } else if let Some(c) = line.strip_prefix('#') {
            if !c.starts_with('!') {
                said.push(c.trim().to_string());
            }
        } else {
            said.clear();
        }
    }
    out
}

fn examples_section(roff: &mut Roff) {
    roff.control("SH", ["EXAMPLES"]);
    for (said, cmds) in examples() {
        roff.control("PP", []);
        if !said.is_empty() {
            roff.text([roman(said)]);
        }
        roff.control("RS", ["4"]);
        roff.control("nf", []);
        for c in cmds {
            roff.text([roman(c)]);
        }
        roff.control("fi", []);
        roff.control("RE", []);
    }
}

/// The top page, `hypoid(1)`.
pub fn page(cmd: clap::Command) -> io::Result<String> {
    let man = Man::new(cmd);
    let mut page = Page::new();
    page.clap(&man, Man::render_title)?;
    page.clap(&man, Man::render_name_section)?;
    page.clap(&man, Man::render_synopsis_section)?;
    let mut roff = Roff::default();
    roff.control("SH", ["DESCRIPTION"]);
    for (i, p) in DESCRIPTION.iter().enumerate() {
        if i > 0 {
            roff.control("PP", []);
        }
        roff.text([roman(*p)]);
    }
    page.roff(&roff);
    page.clap(&man, Man::render_options_section)?;
    page.clap(&man, Man::render_subcommands_section)?;
    let mut roff = Roff::default();
    keys(&mut roff);
    tagged(&mut roff, "EXIT STATUS", EXIT_STATUS);
    tagged(&mut roff, "ENVIRONMENT", ENVIRONMENT);
    tagged(&mut roff, "FILES", FILES);
    examples_section(&mut roff);
    roff.control("SH", ["SEE ALSO"]);
    roff.text([
        roman("A page for every subcommand, hypoid-sweep(1), hypoid-map(1), … ("),
        italic("hypoid man --dir DIR"),
        roman("); docs/MODEL.md for the model and the solver."),
    ]);
    page.roff(&roff);
    page.clap(&man, Man::render_version_section)?;
    Ok(page.text)
}

/// A subcommand's page: clap's sections (DESCRIPTION only where its help
/// says more than the line NAME shows), then the exit status all share.
pub fn subpage(cmd: clap::Command) -> io::Result<String> {
    let subcommands = cmd.has_subcommands();
    let more = cmd.get_long_about().is_some();
    let man = Man::new(cmd);
    let mut page = Page::new();
    page.clap(&man, Man::render_title)?;
    page.clap(&man, Man::render_name_section)?;
    page.clap(&man, Man::render_synopsis_section)?;
    if more {
        page.clap(&man, Man::render_description_section)?;
    }
    page.clap(&man, Man::render_options_section)?;
    if subcommands {
        page.clap(&man, Man::render_subcommands_section)?;
    }
    let mut roff = Roff::default();
    tagged(&mut roff, "EXIT STATUS", EXIT_STATUS);
    roff.control("SH", ["SEE ALSO"]);
    roff.text([roman("hypoid(1)")]);
    page.roff(&roff);
    Ok(page.text)
}

/// The manual page, roff, on standard output; or every page into `dir`.
fn write(top: clap::Command, dir: Option<&std::path::Path>) -> Result<(), CliError> {
    let failed = |e: std::io::Error| CliError::Other(format!("cannot render the manual: {e}"));
    let Some(dir) = dir else {
        return emit(&None, &page(top).map_err(failed)?);
    };
    let mut pages = vec![("hypoid".to_string(), page(top.clone()).map_err(failed)?)];
    for sub in top.get_subcommands() {
        let name = format!("hypoid-{}", sub.get_name());
        // (clap names a command with a &'static str; a few, once, in a process that ends)
        let name: &'static str = Box::leak(name.into_boxed_str());
        pages.push((
            name.to_string(),
            subpage(sub.clone().name(name)).map_err(failed)?,
        ));
    }
    for (name, page) in pages {
        let path = dir.join(format!("{name}.1"));
        crate::files::atomic_write(&path, page.as_bytes())?;
    }
    Ok(())
}
