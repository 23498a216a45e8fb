//! A mistyped preset name is answered with the nearest names, by every
//! command that takes `--preset`: exit 2, nothing on standard output.

use crate::util::run;
use run::hypoid;

/// Each command that takes --preset, with what else it needs to get as far
/// as reading the preset.
const WITH_PRESET: &[&[&str]] = &[
    &[],
    &["tui"],
    &["sweep"],
    &["trace", "--omega", "0.8"],
    &["continue"],
    &["boundaries", "--param", "rk", "--from", "0.5", "--to", "1"],
    &["map", "--y", "rk=0.5:1:0.5"],
    &["attractors", "--omega", "0.85"],
    &["basins", "--omega", "0.85"],
    &["stability"],
    &["waterfall"],
    &["figure", "-o", "never-written.svg"],
    &["bench"],
];

#[test]
fn every_command_with_a_preset_suggests_the_nearest_name() {
    for args in WITH_PRESET {
        for (typed, meant) in [("fig3", "fig03"), ("Table1-Heavy", "table1-heavy")] {
            let a = [args, &["--preset", typed][..]].concat();
            let (code, out, err) = hypoid(&a);
            assert_eq!(code, 2, "{a:?}: {err}");
            assert!(out.is_empty(), "{a:?}: {out}");
            assert!(
                err.contains(&format!("{typed}: no embedded preset"))
                    && err.contains(&format!("did you mean {meant}?")),
                "{a:?}: {err}"
            );
        }
    }
    assert!(!std::path::Path::new("never-written.svg").exists());
    // several at the least distance: all of them; none near: no guess
    let (code, _, err) = hypoid(&["sweep", "--preset", "fig5"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("did you mean fig05a, fig05b, fig05c or fig05d?"),
        "{err}"
    );
    let (code, _, err) = hypoid(&["sweep", "--preset", "gearbox"]);
    assert_eq!(code, 2);
    assert!(!err.contains("did you mean"), "{err}");
    assert!(err.contains("`hypoid presets` lists the names"), "{err}");
    // presets show names one too
    let (code, _, err) = hypoid(&["presets", "show", "fig3"]);
    assert_eq!(code, 2);
    assert!(err.contains("did you mean fig03?"), "{err}");
}

/// The list above holds every command whose --help offers --preset.
#[test]
fn the_list_covers_every_command_with_a_preset() {
    let (_, help, _) = hypoid(&["--help"]);
    let commands = help
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next())
        .filter(|&c| c != "help");
    for c in commands {
        let (_, sub, _) = hypoid(&[c, "--help"]);
        if sub.contains("--preset") {
            assert!(
                WITH_PRESET.iter().any(|a| a.first() == Some(&c)),
                "{c} takes --preset and is not checked"
            );
        }
    }
}
