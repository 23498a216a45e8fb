//! Text that reaches the explorer other than by keys: a paste, and an Esc
//! that a terminal reads as Alt.

use super::*;

#[test]
fn a_paste_goes_into_the_editor_capped_and_is_ignored_elsewhere() {
    let mut app = app();
    // in normal mode a paste is not keys: "q" does not quit, "s" does not save
    app.on_paste("see the plot? q");
    assert!(!app.quit);
    assert!(last_message(&app).contains("paste ignored"));
    select(&mut app, Row::Param(ParamId::Zeta));
    press(&mut app, KeyCode::Enter);
    app.on_paste(&"5".repeat(5000));
    let ed = app.edit.editor.as_ref().unwrap();
    assert_eq!(ed.text.chars().count(), 64);
    assert!(last_message(&app).contains("cut to 64"));
    // and input goes on: Esc closes the editor
    press(&mut app, KeyCode::Esc);
    assert!(app.edit.editor.is_none());
}

#[test]
fn esc_then_a_key_read_as_alt_is_never_typed() {
    let mut app = app();
    select(&mut app, Row::Param(ParamId::Rk));
    press(&mut app, KeyCode::Right);
    press(&mut app, KeyCode::Enter);
    assert!(app.edit.editor.is_some());
    // ESC r, sent together, arrives as Alt+r
    app.on_key(&KeyEvent::new(KeyCode::Char('r'), KeyModifiers::ALT));
    assert!(app.edit.editor.is_none(), "the editor stayed open");
    // the r acted as itself: the preset's rk restored
    assert!(
        (app.setup.params.rk - 1.24).abs() < 1e-12,
        "{}",
        app.setup.params.rk
    );
}
