//! The README against the program: its top says how to build, install and
//! which Rust is needed, its presets table lists exactly the shipped
//! presets, every marker the explorer draws is explained, and the explorer
//! without a terminal says so instead of writing escape codes.

use crate::util::run;
use crate::util::screen;
use hypoid::tui::theme::{Theme, impact_glyph};
use hypoid::tui::ui::map::Class;
use hypoid::worker::{Lane, Output, Report};
use hypoid_core::names::Named;
use hypoid_core::{Direction, Event, EventAt, Impact};
use run::hypoid;
use std::process::{Command, Stdio};

fn readme() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap()
}

#[test]
fn the_top_says_the_rust_version_the_build_and_how_to_install() {
    let readme = readme();
    let top: String = readme.lines().take(14).collect::<Vec<_>>().join("\n");
    let manifest =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/Cargo.toml")).unwrap();
    let version = manifest
        .lines()
        .find_map(|l| l.strip_prefix("rust-version = "))
        .expect("Cargo.toml has a rust-version")
        .trim_matches('"');
    assert!(top.contains(&format!("Rust {version}")), "{top}");
    assert!(top.contains("cargo install --path ."), "{top}");
    // the expected build time, in minutes
    assert!(top.contains("Build:") && top.contains("minutes"), "{top}");
}

/// The names in the first column of the README's presets table, each range
/// `fig02a`–`fig02d` spelled out.
fn table_names(readme: &str) -> Vec<String> {
    let table = readme
        .split("| name | case |")
        .nth(1)
        .expect("a presets table");
    let mut names = Vec::new();
    for row in table.lines().skip(2).take_while(|l| l.starts_with('|')) {
        let first = row.split('|').nth(1).unwrap();
        for item in first.split(',') {
            let ends: Vec<&str> = item
                .trim()
                .split('–')
                .map(|s| s.trim_matches('`'))
                .collect();
            match ends[..] {
                [one] => names.push(one.to_string()),
                [from, to] => {
                    // the same stem, the last letter running from..to
                    let (stem, a) = from.split_at(from.len() - 1);
                    let b = to.as_bytes()[to.len() - 1];
                    assert!(to.starts_with(stem), "{item}");
                    for c in a.as_bytes()[0]..=b {
                        names.push(format!("{stem}{}", c as char));
                    }
                }
                _ => panic!("cannot read {item}"),
            }
        }
    }
    names
}

#[test]
fn the_presets_table_lists_exactly_the_shipped_presets() {
    let (code, out, err) = hypoid(&["presets"]);
    assert_eq!(code, 0, "{err}");
    let mut shipped: Vec<String> = out
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .map(String::from)
        .collect();
    let mut listed = table_names(&readme());
    shipped.sort();
    listed.sort();
    assert_eq!(listed, shipped);
}

/// Every event the chart marks (the end of a branch is not marked): a new
/// kind of event does not compile here until it is listed.
fn drawn_events() -> Vec<Event> {
    use Event::*;
    let all = [
        Fold,
        PeriodDoubling,
        NeimarkSacker,
        Grazing,
        BranchPoint,
        End,
    ];
    for e in all {
        match e {
            Fold | PeriodDoubling | NeimarkSacker | Grazing | BranchPoint | End => {}
        }
    }
    all.into_iter().filter(|&e| e != End).collect()
}

/// The glyph the explorer draws for each event of a continued branch, as
/// its readout shows it (`F fold ω 0.7000`) with the event at the cursor.
fn event_glyphs() -> Vec<(Event, char)> {
    let (mut app, branches) = screen::fig03_continuing(0.6, 0.9);
    let mut glyphs = Vec::new();
    for event in drawn_events() {
        let mut one = branches.clone();
        let mu = app.cursor_omega();
        for b in &mut one {
            b.events = vec![EventAt {
                event,
                mu,
                index: 1,
                point: None,
            }];
        }
        app.on_report(Report {
            ticket: app.ticket(Lane::Solve),
            output: Output::Continuation {
                result: Ok(one),
                elapsed_ms: 1,
            },
        });
        let screen = screen::text(&screen::render(&app, &Theme::color(), 200, 60));
        let said = format!(" {} ω ", event.name());
        let at = screen
            .find(&said)
            .unwrap_or_else(|| panic!("no readout of {event:?}:\n{screen}"));
        let glyph = screen[..at].chars().next_back().unwrap();
        glyphs.push((event, glyph));
    }
    glyphs
}

#[test]
fn every_marker_the_explorer_draws_is_explained() {
    let readme = readme();
    let named = |g: char| readme.contains(&format!("`{g}`"));
    for dir in [Direction::Up, Direction::Down] {
        for c in [Impact::None, Impact::Single, Impact::Double] {
            let g = impact_glyph(dir, c);
            assert!(named(g), "the {dir:?} sweep's {c:?} marker `{g}`");
        }
    }
    for (event, g) in event_glyphs() {
        assert!(named(g), "the {event:?} marker `{g}`");
    }
    // the map's cells without colour, as up = down and up ≠ down
    let classes = [
        Class::Failed,
        Class::NoPeriod,
        Class::Impact(Impact::None),
        Class::Impact(Impact::Single),
        Class::Impact(Impact::Double),
    ];
    for c in classes {
        for h in [false, true] {
            let g = c.glyph(h);
            assert!(named(g), "the map's {c:?} cell `{g}`");
        }
    }
}

#[test]
fn the_explorer_without_a_terminal_says_so_and_writes_nothing() {
    for args in [&[][..], &["tui"], &["--preset", "fig03"]] {
        let out = Command::new(env!("CARGO_BIN_EXE_hypoid"))
            .args(args)
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
        assert!(out.stdout.is_empty(), "{args:?}: wrote to stdout");
        assert!(!err.contains('\x1b'), "{args:?}: an escape code in {err:?}");
        assert!(err.contains("needs a terminal"), "{err}");
        for headless in ["sweep", "trace", "map", "figure"] {
            assert!(err.contains(headless), "{headless} not named: {err}");
        }
    }
    // a bad preset is still bad input first, and --print-config needs no terminal
    let (code, out, err) = hypoid(&["--preset", "nope"]);
    assert_eq!((code, out.as_str()), (2, ""), "{err}");
    let (code, out, _) = hypoid(&["--print-config"]);
    assert_eq!(code, 0);
    assert!(out.contains("fps"), "{out}");
}
