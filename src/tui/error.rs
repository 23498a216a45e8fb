//! Why the explorer cannot start or has to end: [`ExplorerError`], whose
//! message is what is printed on standard error (exit code 1).

use super::keymap::Refused;
use hypoid_core::preset::PresetError;
use std::io;

/// The explorer refused to start, or lost its terminal.
#[derive(Debug, thiserror::Error)]
pub enum ExplorerError {
    /// The terminal cannot do what the explorer needs (`TERM=dumb`).
    #[error("{0}")]
    Terminal(String),
    /// The preset it opens on.
    #[error(transparent)]
    Preset(#[from] PresetError),
    /// A rebinding of the config file's `keys` that the key table refuses.
    #[error("keys: {}: {}", .0.name, .0.why)]
    Keys(Refused),
    #[error("cannot watch for signals: {0}")]
    Signals(io::Error),
    #[error("cannot set up the terminal: {0}")]
    Setup(io::Error),
    #[error("cannot take the terminal back: {0}")]
    Resume(io::Error),
    #[error("cannot draw: {0}")]
    Draw(io::Error),
    #[error("cannot read the terminal: {0}")]
    Read(io::Error),
    #[error("input thread ended")]
    InputEnded,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_messages_are_the_ones_printed_before_the_type() {
        let io = || io::Error::other("gone");
        assert_eq!(ExplorerError::Draw(io()).to_string(), "cannot draw: gone");
        assert_eq!(
            ExplorerError::Resume(io()).to_string(),
            "cannot take the terminal back: gone"
        );
        assert_eq!(ExplorerError::InputEnded.to_string(), "input thread ended");
        let refused = Refused {
            name: "pin".into(),
            why: "no key given".into(),
        };
        assert_eq!(
            ExplorerError::Keys(refused).to_string(),
            "keys: pin: no key given"
        );
        // a preset: the core's own text, at file:line:col
        let e = hypoid_core::Preset::load("no-such-preset").unwrap_err();
        let shown = ExplorerError::from(e.clone()).to_string();
        assert_eq!(shown, e.to_string());
        assert_eq!(crate::tui::app::App::load("no-such-preset").err(), Some(e));
    }

    #[test]
    fn a_bad_key_or_marker_is_a_bad_value_with_its_text() {
        let e = crate::tui::keymap::parse("ctrl-").unwrap_err();
        assert_eq!(e.to_string(), "ctrl-: Ctrl goes with one letter or digit");
        assert!(
            crate::tui::keymap::parse("hyper")
                .unwrap_err()
                .0
                .starts_with("hyper is not a key")
        );
        let m = "nope".parse::<crate::tui::MarkerKind>().unwrap_err();
        let clap = <crate::tui::MarkerKind as clap::ValueEnum>::from_str("nope", true).unwrap_err();
        assert_eq!(m.0, clap);
    }
}
