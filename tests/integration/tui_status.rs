//! The status line and its history: a long message takes the hint line, `m`
//! lists every message, `r` restores the step too, the editor shows the end
//! of a long text.

use hypoid::tui::app::App;
use hypoid::tui::keys::{Action, Mode};
use hypoid::tui::rows::Row;
use hypoid::tui::theme::Theme;
use hypoid::tui::ui;
use hypoid_core::ParamId;
use ratatui::Terminal;
use ratatui::backend::TestBackend;

fn lines(app: &App, w: u16, h: u16) -> Vec<String> {
    let mut t = Terminal::new(TestBackend::new(w, h)).unwrap();
    t.draw(|f| ui::draw(f, app, &Theme::color())).unwrap();
    let buf = t.backend().buffer().clone();
    buf.content
        .chunks(w as usize)
        .map(|r| r.iter().map(ratatui::buffer::Cell::symbol).collect())
        .collect()
}

fn select(app: &mut App, row: Row) {
    while app.row() != row {
        app.update(Action::Down);
    }
}

#[test]
fn a_long_message_is_shown_whole_on_the_hint_line_and_m_lists_them_all() {
    let mut app = App::load("table1-heavy").unwrap();
    app.restart();
    select(&mut app, Row::Param(ParamId::Tp));
    app.update(Action::Edit);
    for c in "1.2.3".chars() {
        app.update(Action::Type(c));
    }
    app.update(Action::Confirm);
    let said = app.messages.last.clone().unwrap().text;
    assert!(said.len() > 30, "{said}");
    let screen = lines(&app, 80, 24);
    // the bottom line is the message, not the hints
    assert!(
        screen[23].trim_end().starts_with(said.trim()),
        "{:?}",
        &screen[22..]
    );
    app.update(Action::Close);
    // older messages stay in the history, newest first in the overlay
    app.update(Action::Right);
    let newest = app.messages.last.clone().unwrap().text;
    app.update(Action::Messages);
    let overlay = lines(&app, 80, 24).join("\n");
    let a = overlay.find(&newest).expect("the newest message listed");
    let b = overlay.find(&said[..20]).expect("the older one listed");
    assert!(a < b, "newest first:\n{overlay}");
    assert!(overlay.contains("Messages, newest first"));
    app.update(Action::Close);
    assert_eq!(app.mode(), Mode::Normal);
}

#[test]
fn r_restores_the_step_and_a_long_edit_shows_its_end() {
    let mut app = App::load("table1-heavy").unwrap();
    app.restart();
    select(&mut app, Row::Param(ParamId::Tp));
    for _ in 0..3 {
        app.update(Action::StepGrow);
    }
    assert_eq!(app.step(), 100.0);
    app.update(Action::Restore);
    assert_eq!(app.step(), Row::Param(ParamId::Tp).default_step());
    app.update(Action::Edit);
    for c in "1234567890123456789012345678901234567".chars() {
        app.update(Action::Type(c));
    }
    let screen = lines(&app, 80, 24).join("\n");
    assert!(screen.contains("…") && screen.contains("4567▏"), "{screen}");
}

#[test]
fn the_hints_follow_the_focus() {
    let mut app = App::load("table1-heavy").unwrap();
    app.restart();
    let hints = |app: &App| lines(app, 120, 40)[39].clone();
    assert!(hints(&app).contains("→ l change"), "{}", hints(&app));
    app.update(Action::Focus);
    assert!(hints(&app).contains("→ l cursor"), "{}", hints(&app));
    assert!(!hints(&app).contains("change"));
}
