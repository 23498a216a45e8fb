//! The explorer's files: saving and exporting, a folder where a file name
//! belongs, and the warnings of a preset loaded.

use super::*;

#[test]
fn save_and_export_write_files_and_show_their_paths() {
    let dir = std::env::temp_dir().join(format!("hypoid-tui-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut app = app();
    app.out_dir = dir.clone();
    select(&mut app, Row::Param(ParamId::Rk));
    press(&mut app, KeyCode::Right);
    press(&mut app, KeyCode::Char('e'));
    assert!(
        app.messages.last.as_ref().unwrap().error,
        "nothing to export yet"
    );
    app.on_report(Report {
        ticket: app.ticket(Lane::Solve),
        output: Output::Point {
            curve: Curve::Main,
            point: point(Direction::Up, 0, 0.2),
            spectra: None,
        },
    });
    press(&mut app, KeyCode::Char('e'));
    // the name is proposed; Enter takes it
    assert_eq!(app.prompt().unwrap().text, "table1-heavy-sweep.csv");
    press(&mut app, KeyCode::Enter);
    let csv = dir.join("table1-heavy-sweep.csv");
    assert!(last_message(&app).contains(&csv.display().to_string()));
    let text = std::fs::read_to_string(&csv).unwrap();
    // what made it first, as `# key: value` lines, then the header and the point
    let (meta, rows): (Vec<&str>, Vec<&str>) = text.lines().partition(|l| l.starts_with('#'));
    assert_eq!(rows.len(), 2);
    assert!(meta.contains(&"# preset: table1-heavy"), "{text}");
    assert!(meta.iter().any(|l| l.starts_with("# params: {")), "{text}");
    // f: the chart as an SVG figure, the up sweep in it
    press(&mut app, KeyCode::Char('f'));
    press(&mut app, KeyCode::Enter);
    let svg = dir.join("table1-heavy-figure.svg");
    let msg = app.messages.last.clone().unwrap();
    assert!(
        msg.text.contains(&svg.display().to_string()),
        "{}",
        msg.text
    );
    let drawn = std::fs::read_to_string(&svg).unwrap();
    assert!(drawn.starts_with("<svg") && drawn.contains("increasing ω"));
    press(&mut app, KeyCode::Char('s'));
    press(&mut app, KeyCode::Enter);
    let ron = dir.join("table1-heavy-modified.ron");
    assert!(last_message(&app).contains(&ron.display().to_string()));
    let (_, saved) = hypoid_core::preset::Preset::load(ron.to_str().unwrap()).unwrap();
    assert!((saved.params.rk - 1.25).abs() < 1e-12);
    // again: the file exists, so it asks; n keeps the old one
    let before = std::fs::read_to_string(&csv).unwrap();
    app.on_report(Report {
        ticket: app.ticket(Lane::Solve),
        output: Output::Point {
            curve: Curve::Main,
            point: point(Direction::Up, 1, 0.21),
            spectra: None,
        },
    });
    press(&mut app, KeyCode::Char('e'));
    press(&mut app, KeyCode::Enter);
    assert!(app.prompt().unwrap().replacing);
    assert!(last_message(&app).contains("replace it?"));
    press(&mut app, KeyCode::Char('n'));
    assert_eq!(
        std::fs::read_to_string(&csv).unwrap(),
        before,
        "not replaced"
    );
    // another name: written beside it
    for _ in 0..4 {
        press(&mut app, KeyCode::Backspace);
    }
    typed(&mut app, "-2.csv");
    press(&mut app, KeyCode::Enter);
    assert!(app.prompt().is_none());
    let other = dir.join("table1-heavy-sweep-2.csv");
    assert_eq!(
        std::fs::read_to_string(&other)
            .unwrap()
            .lines()
            .filter(|l| !l.starts_with('#'))
            .count(),
        3
    );
    // and y replaces
    press(&mut app, KeyCode::Char('e'));
    press(&mut app, KeyCode::Enter);
    press(&mut app, KeyCode::Char('y'));
    assert_ne!(std::fs::read_to_string(&csv).unwrap(), before, "replaced");
    // Esc writes nothing
    press(&mut app, KeyCode::Char('s'));
    press(&mut app, KeyCode::Esc);
    assert!(
        app.prompt().is_none()
            && app
                .messages
                .last
                .as_ref()
                .unwrap()
                .text
                .contains("nothing written")
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A name that is a folder is refused as one at Enter, before any question
/// of replacing it (replacing a folder could only fail).
#[test]
fn saving_onto_a_folder_says_it_is_a_folder_and_asks_nothing() {
    let dir = std::env::temp_dir().join(format!("hypoid-tui-folder-{}", std::process::id()));
    // (an unchanged preset is proposed under its own name)
    let folder = dir.join("table1-heavy.ron");
    std::fs::create_dir_all(&folder).unwrap();
    let mut app = app();
    app.out_dir = dir.clone();
    press(&mut app, KeyCode::Char('s'));
    assert_eq!(app.prompt().unwrap().text, "table1-heavy.ron");
    press(&mut app, KeyCode::Enter);
    let msg = app.messages.last.clone().unwrap();
    assert!(msg.error, "{}", msg.text);
    assert_eq!(
        msg.text,
        format!("{} is a folder: give a file name", folder.display())
    );
    let pr = app
        .prompt()
        .expect("the prompt stays open for another name");
    assert!(!pr.replacing);
    // y is a letter of the name now, not a yes: nothing replaces the folder
    press(&mut app, KeyCode::Char('y'));
    assert!(folder.is_dir());
    assert_eq!(app.prompt().unwrap().text, "table1-heavy.rony");
    // another name is written
    press(&mut app, KeyCode::Backspace);
    typed(&mut app, "2");
    press(&mut app, KeyCode::Enter);
    assert!(app.prompt().is_none());
    assert!(dir.join("table1-heavy.ron2").is_file());
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A preset with a value its model does not read: loaded, with the warning
/// at its place on the status line and in the messages, at start-up and
/// from the picker.
#[test]
fn a_value_the_model_ignores_is_a_warning_when_the_preset_is_loaded() {
    let dir = std::env::temp_dir().join(format!("hypoid-tui-ignored-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("ltv.ron");
    let text = "(\n  title: \"x\",\n  params: (model: ltv, k2a: 0.2),\n)\n";
    std::fs::write(&file, text).unwrap();
    let path = file.to_str().unwrap();
    let want =
        format!("warning: {path}:3:29: params k2a = 0.2: the ltv model ignores this parameter");
    let app = App::load(path).unwrap();
    assert_eq!(app.setup.params.k2a, 0.2);
    let msg = app.messages.last.clone().unwrap();
    assert_eq!((msg.text.as_str(), msg.error), (want.as_str(), true));
    // from the picker's path: after "loaded", so the status line keeps it
    let mut other = App::load("table1-heavy").unwrap();
    other.load_preset(path);
    assert_eq!(last_message(&other), want);
    let texts: Vec<&str> = other
        .messages
        .history
        .iter()
        .map(|m| m.text.as_str())
        .collect();
    assert_eq!(texts[texts.len() - 2..], ["loaded ltv", want.as_str()]);
    // nothing of the kind for a preset whose model reads all it gives
    std::fs::write(&file, text.replace("ltv", "full")).unwrap();
    assert!(App::load(path).unwrap().messages.last.is_none());
    std::fs::remove_dir_all(&dir).unwrap();
}
