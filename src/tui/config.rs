//! The explorer's options: the command line's flags over the config file
//! (`$XDG_CONFIG_HOME/hypoid/config.ron`, else `~/.config/hypoid/config.ron`)
//! over the defaults here. `--print-config` shows the result.

use super::keymap::Refused;
use super::term;
use super::theme::{MarkerKind, Theme};
use hypoid_core::DownStart;
use hypoid_core::preset::PresetError;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// How colour is chosen.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum ThemeChoice {
    /// Colour, or none where NO_COLOR is set.
    #[default]
    Auto,
    Color,
    /// No colour at all: modifiers and glyphs tell things apart.
    Mono,
}

/// What the explorer runs with, resolved.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Config {
    /// The preset it opens on: an embedded name or a RON file.
    pub preset: String,
    /// Most redraws per second.
    pub fps: u32,
    pub marker: MarkerKind,
    /// ASCII only (true), Unicode (false), or as the locale and TERM say
    /// (left out).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ascii: Option<bool>,
    pub theme: ThemeChoice,
    /// Capture the mouse.
    pub mouse: bool,
    /// Keys rebound: a binding's name (`save`, `picker.close`) to its keys.
    pub keys: BTreeMap<String, String>,
    /// Where the down sweep starts, for every case opened.
    pub down_start: DownStart,
}

impl Default for Config {
    fn default() -> Config {
        Config {
            preset: hypoid_core::preset::DEFAULT.into(),
            fps: 20,
            marker: MarkerKind::Braille,
            ascii: None,
            theme: ThemeChoice::Auto,
            mouse: false,
            keys: BTreeMap::new(),
            down_start: DownStart::Rest,
        }
    }
}

/// The explorer's flags; each one given overrides the config file.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct TuiOptions {
    /// Embedded preset name (see `hypoid presets`) or path to a RON file
    /// [default: table1-heavy].
    #[arg(long, short = 'p')]
    pub preset: Option<String>,
    /// Most redraws per second (lower it over slow SSH links) [default: 20].
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=240), allow_hyphen_values = true)]
    pub fps: Option<u32>,
    /// Chart marker: braille (finest), dot or halfblock for fonts without
    /// braille [default: braille].
    #[arg(long, value_enum)]
    pub marker: Option<MarkerKind>,
    /// Capture the mouse: click a row or the chart, wheel to change (off by
    /// default so the terminal's selection works).
    #[arg(long)]
    pub mouse: bool,
    /// Draw in ASCII only: markers, borders and names. The default where the
    /// locale (LC_ALL, LC_CTYPE, LANG) is not UTF-8 or TERM is linux or vt*.
    #[arg(long, conflicts_with = "unicode")]
    pub ascii: bool,
    /// Draw braille, box drawing and Greek letters even where the locale does
    /// not say UTF-8.
    #[arg(long)]
    pub unicode: bool,
    /// Colour: auto (none under NO_COLOR), color or mono [default: auto].
    #[arg(long, value_enum)]
    pub theme: Option<ThemeChoice>,
    /// Where the down sweep starts: rest (at the top ω, as the up sweep
    /// starts at the bottom) or up-end (from the up sweep's end state)
    /// [default: rest].
    #[arg(long, value_parser = down_start)]
    pub down_start: Option<DownStart>,
    /// Print the options in effect (flags over the config file) and exit.
    #[arg(long)]
    pub print_config: bool,
}

/// `--down-start`'s value (`rest`, `up-end`).
fn down_start(s: &str) -> Result<DownStart, String> {
    DownStart::from_flag(s).ok_or_else(|| format!("expected {}", DownStart::flag_choices()))
}

impl Config {
    /// The flags given, over `self` (the file's or the defaults).
    pub fn with(self, o: &TuiOptions) -> Config {
        Config {
            preset: o.preset.clone().unwrap_or(self.preset),
            fps: o.fps.unwrap_or(self.fps),
            marker: o.marker.unwrap_or(self.marker),
            ascii: match (o.ascii, o.unicode) {
                (true, _) => Some(true),
                (_, true) => Some(false),
                _ => self.ascii,
            },
            theme: o.theme.unwrap_or(self.theme),
            mouse: o.mouse || self.mouse,
            keys: self.keys,
            down_start: o.down_start.unwrap_or(self.down_start),
        }
    }

    /// The theme for this terminal.
    pub fn theme(&self) -> Theme {
        let caps = term::detect(|k| std::env::var(k).ok());
        let ascii = self.ascii.unwrap_or(!caps.unicode);
        let mono = match self.theme {
            ThemeChoice::Auto => super::theme::no_color_requested(),
            ThemeChoice::Color => false,
            ThemeChoice::Mono => true,
        };
        Theme::for_terminal(caps, ascii, mono)
    }

    pub fn to_ron(&self) -> String {
        let cfg = ron::ser::PrettyConfig::new()
            .struct_names(false)
            .extensions(ron::extensions::Extensions::IMPLICIT_SOME);
        let text = ron::ser::to_string_pretty(self, cfg).unwrap_or_default();
        match self.ascii {
            // (what "left out" means, said where it would be)
            None => format!("// ascii: as the locale and TERM say\n{text}"),
            Some(_) => text,
        }
    }
}

/// Where the config file is looked for, from `var` (an environment lookup).
pub fn path(var: impl Fn(&str) -> Option<String>) -> Option<PathBuf> {
    let set = |k: &str| var(k).filter(|v| !v.is_empty()).map(PathBuf::from);
    let dir = set("XDG_CONFIG_HOME").or_else(|| set("HOME").map(|h| h.join(".config")))?;
    Some(dir.join("hypoid").join("config.ron"))
}

/// Why a config file is refused: it cannot be read, or what is wrong at
/// its file:line:col.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ConfigError {
    /// Not there to read, too large, or not UTF-8 (the presets' reader).
    #[error(transparent)]
    Read(#[from] PresetError),
    #[error("{file}:{line}:{col}: {fault}")]
    At {
        file: String,
        line: usize,
        col: usize,
        fault: Fault,
    },
}

/// What is wrong at a place in the config file.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Fault {
    /// Not RON, or not the fields of [`Config`].
    #[error("{0}")]
    Syntax(ron::Error),
    /// A rebinding the key table refuses.
    #[error("keys: {}: {}", .0.name, .0.why)]
    Keys(Refused),
    /// Outside the bounds `--fps` has.
    #[error("fps = {0}: must be 1 to 240")]
    Fps(u32),
}

/// The config file at `path` over the defaults; none there is the defaults.
/// A bad one is refused at its line:col.
pub fn load(path: Option<&std::path::Path>) -> Result<Config, ConfigError> {
    let Some(path) = path.filter(|p| p.exists()) else {
        return Ok(Config::default());
    };
    let file = path.display().to_string();
    let text = hypoid_core::preset::read_text(path, &file, hypoid_core::input::Kind::Config)?;
    let at = |(line, col): (usize, usize), fault| ConfigError::At {
        file: file.clone(),
        line,
        col,
        fault,
    };
    let cfg: Config = ron::Options::default()
        .with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME)
        .from_str(&text)
        .map_err(|e| at((e.span.start.line, e.span.start.col), Fault::Syntax(e.code)))?;
    if let Err(r) = super::keymap::Keymap::with(&cfg.keys) {
        let place = key_position(&text, &r.name).unwrap_or((1, 1));
        return Err(at(place, Fault::Keys(r)));
    }
    // the bounds the flag has (a preset is checked where it is loaded)
    if !(1..=240).contains(&cfg.fps) {
        let place = hypoid_core::preset::value_position(&text, &["fps"]).unwrap_or((1, 1));
        return Err(at(place, Fault::Fps(cfg.fps)));
    }
    Ok(cfg)
}

/// Line and column of the value of entry `name` of the `keys` map.
fn key_position(text: &str, name: &str) -> Option<(usize, usize)> {
    let (line, col) = hypoid_core::preset::value_position(text, &["keys"])?;
    let start: usize = text
        .split_inclusive('\n')
        .take(line - 1)
        .map(str::len)
        .sum::<usize>()
        + text
            .lines()
            .nth(line - 1)?
            .chars()
            .take(col - 1)
            .map(char::len_utf8)
            .sum::<usize>();
    let quoted = format!("\"{name}\"");
    let after = start + text[start..].find(&quoted)? + quoted.len();
    let colon = after + text[after..].find(':')? + 1;
    let value = colon + (text[colon..].len() - text[colon..].trim_start().len());
    let before = &text[..value];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().unwrap_or("").chars().count() + 1;
    Some((line, col))
}

/// The config file, where the preset to open was named there (not by
/// `--preset`), so that a message about the preset can say so.
pub fn preset_origin(o: &TuiOptions, file: Option<&std::path::Path>) -> Option<String> {
    match (&o.preset, file.filter(|f| f.exists())) {
        (None, Some(f)) => Some(format!("{}: preset", f.display())),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flags_override_the_file_which_overrides_the_defaults() {
        let file = Config {
            fps: 5,
            mouse: true,
            ascii: Some(false),
            ..Config::default()
        };
        let flags = TuiOptions {
            preset: Some("fig03".into()),
            ascii: true,
            ..TuiOptions::default()
        };
        let c = file.with(&flags);
        assert_eq!(
            (c.preset.as_str(), c.fps, c.ascii, c.mouse),
            ("fig03", 5, Some(true), true)
        );
        assert_eq!(c.marker, MarkerKind::Braille);
    }

    #[test]
    fn the_file_is_found_by_xdg_then_home() {
        let env = |pairs: &'static [(&'static str, &'static str)]| {
            move |k: &str| {
                pairs
                    .iter()
                    .find(|(n, _)| *n == k)
                    .map(|(_, v)| v.to_string())
            }
        };
        let xdg = path(env(&[("XDG_CONFIG_HOME", "/x"), ("HOME", "/h")]));
        assert_eq!(xdg, Some(PathBuf::from("/x/hypoid/config.ron")));
        let home = path(env(&[("XDG_CONFIG_HOME", ""), ("HOME", "/h")]));
        assert_eq!(home, Some(PathBuf::from("/h/.config/hypoid/config.ron")));
        assert_eq!(path(env(&[])), None);
    }

    #[test]
    fn a_config_reads_back_and_a_bad_one_says_where() {
        let dir = std::env::temp_dir().join(format!("hypoid-config-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("config.ron");
        let c = Config {
            fps: 7,
            ascii: Some(true),
            theme: ThemeChoice::Mono,
            ..Config::default()
        };
        std::fs::write(&f, c.to_ron()).unwrap();
        assert_eq!(load(Some(&f)), Ok(c));
        // what --print-config prints reads back, `ascii: None` too
        std::fs::write(&f, Config::default().to_ron()).unwrap();
        assert_eq!(load(Some(&f)), Ok(Config::default()));
        std::fs::write(&f, "(\n  fps: 10,\n  colour: true,\n)\n").unwrap();
        let e = load(Some(&f)).unwrap_err().to_string();
        assert!(e.contains("config.ron:3:3") && e.contains("colour"), "{e}");
        std::fs::write(&f, "(\n  mouse: true,\n  fps: 0,\n)\n").unwrap();
        let e = load(Some(&f)).unwrap_err();
        assert!(
            matches!(
                &e,
                ConfigError::At {
                    line: 3,
                    col: 8,
                    fault: Fault::Fps(0),
                    ..
                }
            ),
            "{e:?}"
        );
        let e = e.to_string();
        assert!(
            e.contains("config.ron:3:8: fps = 0: must be 1 to 240"),
            "{e}"
        );
        assert_eq!(load(Some(&dir.join("none.ron"))), Ok(Config::default()));
        // what is left as the locale says is not printed as `None`
        assert!(!Config::default().to_ron().contains("None"));
        // keys: rebound, read back; a clash is refused at its value
        let rebound = Config {
            keys: [("save".to_string(), "S".to_string())].into(),
            ..Config::default()
        };
        std::fs::write(&f, rebound.to_ron()).unwrap();
        assert_eq!(load(Some(&f)), Ok(rebound));
        std::fs::write(
            &f,
            "(\n  keys: {\n    \"save\": \"S\",\n    \"pin\": \"e\",\n  },\n)\n",
        )
        .unwrap();
        let e = load(Some(&f)).unwrap_err().to_string();
        assert!(
            e.contains("config.ron:4:12: keys: pin: e is already export"),
            "{e}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
