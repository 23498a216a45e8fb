//! The explorer's rough edges (issue 18), beyond the chart: undo and redo,
//! rebindable keys with help and hints following, the picker's columns, `s`
//! on an unchanged preset, the config printout and the map's legend.

use crate::util::screen;
use crate::util::screen::last_message;
use hypoid::tui::app::App;
use hypoid::tui::keymap::Keymap;
use hypoid::tui::keys::{Action, Mode};
use hypoid::tui::rows::Row;
use hypoid::tui::theme::Theme;
use hypoid_core::ParamId;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use screen::{render, text};

const SIZES: [(u16, u16); 4] = [(60, 18), (80, 24), (120, 40), (200, 60)];

#[test]
fn z_undoes_the_last_change_and_shift_z_redoes_it() {
    let mut app = App::load("fig03").unwrap();
    while app.row() != Row::Param(ParamId::Rk) {
        app.update(Action::Down);
    }
    let first = app.setup.clone();
    app.update(Action::Right);
    let second = app.setup.clone();
    app.update(Action::Right);
    let third = app.setup.clone();
    assert!(first != second && second != third);
    let z =
        |app: &mut App, c: char| app.on_key(&KeyEvent::new(KeyCode::Char(c), KeyModifiers::NONE));
    assert!(!z(&mut app, 'z').is_empty(), "an undo sweeps again");
    assert_eq!(app.setup, second);
    assert!(last_message(&app).starts_with("undone: rk back to"));
    z(&mut app, 'z');
    assert_eq!(app.setup, first);
    z(&mut app, 'z');
    assert!(app.messages.last.as_ref().unwrap().error, "nothing to undo");
    z(&mut app, 'Z');
    assert_eq!(app.setup, second);
    // a new change forgets what was undone
    app.update(Action::Left);
    assert_eq!(app.setup, first);
    z(&mut app, 'Z');
    assert!(last_message(&app).contains("nothing to redo"));
    z(&mut app, 'z');
    assert_eq!(app.setup, second);
    // `r` is undone like any change; a new preset starts afresh
    app.update(Action::Restore);
    assert_eq!(app.setup, first);
    z(&mut app, 'z');
    assert_eq!(app.setup, second);
    app.load_preset("fig04a");
    assert_eq!(app.changes.undoable(), 0);
}

#[test]
fn a_rebound_key_acts_and_help_and_hints_follow_it() {
    let mut app = screen::solved_app();
    let keys = [("save", "S"), ("pin", "s")]
        .map(|(a, b)| (a.to_string(), b.to_string()))
        .into();
    app.keys = Keymap::with(&keys).unwrap();
    for (w, h) in SIZES {
        let screen = text(&render(&app, &Theme::color(), w, h));
        let hints = screen.lines().last().unwrap().to_string();
        if w >= 120 {
            assert!(
                hints.contains("S save") && hints.contains("s pin"),
                "{hints}"
            );
        }
    }
    app.update(Action::Help);
    let screen = text(&render(&app, &Theme::color(), 200, 60));
    assert!(
        screen.contains(" S         save as a RON preset"),
        "{screen}"
    );
    assert!(screen.contains(" s         pin the curve"), "{screen}");
    app.update(Action::Close);
    let press = |c| KeyEvent::new(KeyCode::Char(c), KeyModifiers::NONE);
    app.on_key(&press('s'));
    assert_eq!(app.results.pins.len(), 1);
    app.on_key(&press('S'));
    assert_eq!(app.mode(), Mode::Prompt);
}

#[test]
fn the_picker_fits_long_names_and_cuts_long_titles_with_an_ellipsis() {
    let mut app = App::load("fig03").unwrap();
    app.update(Action::Picker);
    let title = hypoid_core::Preset::load("automotive-heavy")
        .unwrap()
        .1
        .title;
    for (w, h) in SIZES {
        app.picker_mut().unwrap().selected = 0;
        let screen = text(&render(&app, &Theme::color(), w, h));
        let line = screen.lines().find(|l| l.contains("automotive-heavy"));
        let Some(line) = line else { continue };
        // the name whole, then a blank, then the title or its start and …
        let after = line.split("automotive-heavy ").nth(1).unwrap();
        let shown = after.trim_start().trim_end_matches(['│', ' ']);
        assert!(
            title.starts_with(shown)
                || shown.ends_with('…') && title.starts_with(shown.trim_end_matches('…')),
            "{w}×{h}: {line:?}"
        );
        if title.chars().count() > w as usize {
            assert!(shown.ends_with('…'), "{w}×{h}: {line:?}");
        }
        // every title starts in one column, past the longest name
        let column = |l: &str, t: &str| l.find(t).map(|i| l[..i].chars().count());
        let fig = screen.lines().find_map(|l| column(l, "Fig. 2(a)"));
        if let Some(fig) = fig {
            assert_eq!(column(line, "Automotive"), Some(fig), "{w}×{h}\n{screen}");
        }
    }
}

#[test]
fn s_on_an_unchanged_preset_saves_it_under_its_own_name_and_title() {
    let dir = std::env::temp_dir().join(format!("hypoid-polish-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut app = App::load("fig03").unwrap();
    app.out_dir = dir.clone();
    app.update(Action::Save);
    assert_eq!(app.prompt().unwrap().text, "fig03.ron");
    app.update(Action::Confirm);
    let saved = hypoid_core::Preset::load(dir.join("fig03.ron").to_str().unwrap())
        .unwrap()
        .1;
    let preset = hypoid_core::Preset::load("fig03").unwrap().1;
    assert_eq!(saved.title, preset.title);
    assert_eq!(saved.params, preset.params);
    // changed, it is the `-modified` one
    app.update(Action::Right);
    app.update(Action::Save);
    assert_eq!(app.prompt().unwrap().text, "fig03-modified.ron");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn print_config_shows_no_none_and_reads_back() {
    let dir = std::env::temp_dir().join(format!("hypoid-polish-cfg-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("hypoid")).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hypoid"))
        .arg("--print-config")
        .env("XDG_CONFIG_HOME", &dir)
        .output()
        .unwrap();
    let printed = String::from_utf8(out.stdout).unwrap();
    assert!(
        out.status.success() && !printed.contains("None"),
        "{printed}"
    );
    assert!(printed.contains("keys: {}"), "{printed}");
    std::fs::write(dir.join("hypoid/config.ron"), &printed).unwrap();
    let again = std::process::Command::new(env!("CARGO_BIN_EXE_hypoid"))
        .arg("--print-config")
        .env("XDG_CONFIG_HOME", &dir)
        .output()
        .unwrap();
    // (but the first line, which says where the options came from)
    let body = |t: &str| t.lines().skip(1).collect::<Vec<_>>().join("\n");
    assert_eq!(
        body(&String::from_utf8(again.stdout).unwrap()),
        body(&printed)
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_maps_legend_names_its_colon() {
    let mut app = App::load("fig03").unwrap();
    while app.row() != Row::Param(ParamId::Rk) {
        app.update(Action::Down);
    }
    app.update(Action::Map);
    assert!(app.map_shown());
    let screen = text(&render(&app, &Theme::mono(), 200, 60));
    assert!(screen.contains("CAPS :=up≠down"), "{screen}");
}
