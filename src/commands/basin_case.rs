//! What `attractors`, `basins` and `stability` share: the case and its
//! settings, the orbits continuation finds (listed beside the attractors,
//! and how attractors are matched to branches), the default box of initial
//! states, the `#` lines of their files and the progress bar.

use super::{BoxArgs, CaseArgs, load_case};
use crate::error::CliError;
use hypoid_core::basin::{self, BasinSettings, Census};
use hypoid_core::preset::Preset;
use hypoid_core::{SweepSettings, short};

/// A case loaded for the basin commands.
pub struct BasinCase {
    /// The preset as given (name or path).
    pub name: String,
    pub preset: Preset,
    /// The sweeps' settings (the preset's grid): identification and the
    /// continuation's starts use them.
    pub sweep: SweepSettings,
}

pub fn load(case: &CaseArgs) -> Result<BasinCase, CliError> {
    let (_, preset) = load_case(case)?;
    let sweep = basin::sweep_of(&preset);
    Ok(BasinCase {
        name: case.preset.clone(),
        preset,
        sweep,
    })
}

/// Refuses an ω that is not a frequency, naming `flag`.
pub fn check_omega(flag: &str, omega: f64) -> Result<(), CliError> {
    basin::check_omega(omega)
        .map_err(|why| CliError::Input(format!("{flag} {}: {why}", short(omega))))
}

impl BasinCase {
    /// How the basins are computed, from the shared flags.
    pub fn settings(&self, b: &BoxArgs) -> BasinSettings {
        BasinSettings::of(&self.sweep, b.follow_periods, b.threads())
    }

    /// The case's sweeps and branches over the preset's grid, widened to
    /// hold `lo..=hi`: what the orbits at ω, the attractors' branches and
    /// the default box come from.
    pub fn census(&self, range: (f64, f64)) -> Census {
        let bar = spinner("sweeps and continuation");
        let tick = || {
            bar.tick();
            false
        };
        let census = Census::around(&self.preset.params, &self.sweep, range, &tick);
        bar.finish_and_clear();
        census
    }

    /// The `#` lines every basin file starts with (without line ends):
    /// what it is (`what`: basins, stability), the case, then `lines`.
    pub fn head(&self, what: &str, lines: &[(&str, String)]) -> Vec<String> {
        let one_line = |s: &str| s.replace(|c: char| c.is_control(), " ");
        let mut out = vec![
            format!("# hypoid {} {what}", env!("CARGO_PKG_VERSION")),
            format!("# preset: {}", one_line(&self.name)),
            format!("# title: {}", one_line(&self.preset.title)),
        ];
        out.extend(lines.iter().map(|(k, v)| format!("# {k}: {v}")));
        out.push(format!("# params: {}", json(&self.preset.params)));
        out.push(format!("# settings: {}", json(&self.sweep)));
        out
    }
}

/// A value as one line of JSON.
fn json(v: &impl serde::Serialize) -> String {
    serde_json::to_string(v).expect("parameters and settings serialize")
}

/// A progress bar on standard error, where it is a terminal (indicatif
/// hides itself elsewhere).
pub fn bar(prefix: &str, len: u64, what: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(len);
    bar.set_style(
        indicatif::ProgressStyle::with_template(&format!(
            "{{prefix}} [{{bar:30}}] {{pos}}/{{len}} {what}, {{elapsed}} elapsed, {{eta}} left"
        ))
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    bar.set_prefix(prefix.to_string());
    bar
}

fn spinner(prefix: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new_spinner();
    bar.set_prefix(prefix.to_string());
    bar
}
