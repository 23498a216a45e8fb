//! What the terminal can show, from the environment: UTF-8 (the locale and
//! the terminal type), 256 colours or the basic 16, and whether it can run
//! a full-screen program at all.

/// The terminal's abilities, as the environment states them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Caps {
    /// Braille, box drawing, Greek letters and arrows can be drawn.
    pub unicode: bool,
    /// The xterm-256 palette is advertised (else the 16 basic colours).
    pub colors256: bool,
}

/// Terminal types whose fonts or protocol lack UTF-8 glyphs (the Linux
/// console has no braille; the DEC terminals are 7-bit).
const ASCII_TERMS: &[&str] = &["linux", "vt100", "vt102", "vt220", "ansi", "cons25"];

/// The abilities that `var` (an environment lookup) states. The locale is
/// the first of LC_ALL, LC_CTYPE and LANG that is set and not empty, as
/// POSIX reads it; none set is the C locale, which is ASCII.
pub fn detect(var: impl Fn(&str) -> Option<String>) -> Caps {
    let set = |k: &str| var(k).filter(|v| !v.is_empty());
    let locale = ["LC_ALL", "LC_CTYPE", "LANG"]
        .into_iter()
        .find_map(set)
        .unwrap_or_default()
        .to_ascii_lowercase();
    let utf8 = locale.contains("utf-8") || locale.contains("utf8");
    let term = set("TERM").unwrap_or_default();
    let base = term.split('-').next().unwrap_or("");
    let colorterm = set("COLORTERM").is_some();
    Caps {
        unicode: utf8 && !term.is_empty() && !ASCII_TERMS.contains(&base),
        colors256: colorterm || term.contains("256color") || term.ends_with("-direct"),
    }
}

/// Why this terminal cannot run the explorer, if it cannot.
pub fn refusal(var: impl Fn(&str) -> Option<String>) -> Option<String> {
    (var("TERM").as_deref() == Some("dumb")).then(|| {
        "TERM=dumb cannot move the cursor, which the explorer needs; \
         the headless commands (hypoid sweep, trace, map, figure) work anywhere"
            .to_string()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn env<'a>(pairs: &'a [(&'a str, &'a str)]) -> impl Fn(&str) -> Option<String> + 'a {
        move |k| {
            pairs
                .iter()
                .find(|(n, _)| *n == k)
                .map(|(_, v)| v.to_string())
        }
    }

    #[test]
    fn the_locale_and_the_terminal_decide_unicode() {
        let utf8 = |term: &str| detect(env(&[("LANG", "en_GB.UTF-8"), ("TERM", term)])).unicode;
        assert!(utf8("xterm-256color") && utf8("screen") && utf8("tmux-256color"));
        assert!(!utf8("linux") && !utf8("vt100") && !utf8(""));
        // LC_ALL overrides LANG, either way; an empty one is not set
        let c = env(&[("LC_ALL", "C"), ("LANG", "en_US.UTF-8"), ("TERM", "xterm")]);
        assert!(!detect(c).unicode);
        let u = env(&[("LC_ALL", ""), ("LC_CTYPE", "C.utf8"), ("TERM", "xterm")]);
        assert!(detect(u).unicode);
        assert!(!detect(env(&[("TERM", "xterm")])).unicode, "no locale is C");
    }

    #[test]
    fn only_an_advertised_palette_gets_256_colours() {
        let colors = |pairs: &[(&str, &str)]| detect(env(pairs)).colors256;
        assert!(colors(&[("TERM", "xterm-256color")]));
        assert!(colors(&[("TERM", "xterm"), ("COLORTERM", "truecolor")]));
        assert!(!colors(&[("TERM", "xterm")]) && !colors(&[("TERM", "screen")]));
        assert!(!colors(&[("TERM", "linux")]) && !colors(&[]));
    }

    #[test]
    fn a_dumb_terminal_is_refused_with_what_works_instead() {
        let why = refusal(env(&[("TERM", "dumb")])).unwrap();
        assert!(why.contains("hypoid sweep"), "{why}");
        assert_eq!(refusal(env(&[("TERM", "xterm")])), None);
        assert_eq!(refusal(env(&[])), None);
    }
}
