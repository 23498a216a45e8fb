//! The explorer at the four sizes users run it at (60×18, 80×24, 120×40,
//! 200×60), in colour and without: the hints end on a whole hint, a long
//! message is shown whole, rows out of view are said to be there, and the
//! chart's title is never cut by its legend.

use crate::util::screen;
use hypoid::tui::keys::{self, Action, Mode};
use hypoid::tui::rows::Row;
use hypoid::tui::theme::Theme;
use hypoid_core::ParamId;
use screen::{render, solved_app, text};

const SIZES: [(u16, u16); 4] = [(60, 18), (80, 24), (120, 40), (200, 60)];

fn rows(app: &hypoid::tui::app::App, theme: &Theme, w: u16, h: u16) -> Vec<String> {
    text(&render(app, theme, w, h))
        .lines()
        .map(String::from)
        .collect()
}

#[test]
fn the_hints_end_on_a_whole_hint_at_every_size() {
    let app = solved_app();
    let whole: Vec<String> = keys::hints(Mode::Normal)
        .map(|(k, name)| format!("{k} {name}"))
        .collect();
    for (w, h) in SIZES {
        for theme in [Theme::color(), Theme::mono()] {
            let r = rows(&app, &theme, w, h);
            let last = r[h as usize - 1].trim_end();
            assert!(
                whole.iter().any(|hint| last.ends_with(hint.as_str())),
                "{w}×{h}: the hint line ends mid-hint: {last:?}"
            );
            assert!(last.starts_with("q quit"), "{w}×{h}: {last:?}");
        }
    }
}

#[test]
fn a_long_message_is_whole_at_every_size_that_can_hold_it() {
    let mut app = solved_app();
    while app.row() != Row::Param(ParamId::Tp) {
        app.update(Action::Down);
    }
    app.update(Action::Edit);
    for c in "1.2.3".chars() {
        app.update(Action::Type(c));
    }
    app.update(Action::Confirm);
    let said = app.messages.last.clone().unwrap().text;
    for (w, h) in SIZES {
        let r = rows(&app, &Theme::color(), w, h);
        // the status line and the hint line hold it, wrapped if need be
        let bottom = format!("{} {}", r[h as usize - 2].trim(), r[h as usize - 1].trim());
        let words: Vec<&str> = said.split_whitespace().collect();
        let shown: Vec<&str> = bottom.split_whitespace().collect();
        let held = shown
            .windows(words.len().min(4))
            .any(|w| w == &words[..words.len().min(4)]);
        assert!(held, "{w}×{h}: {said:?} is not shown:\n{bottom}");
        assert!(
            bottom.contains(words.last().unwrap()),
            "{w}×{h}: its end is cut:\n{bottom}"
        );
    }
}

#[test]
fn rows_out_of_view_are_marked_and_the_title_is_whole() {
    let app = solved_app();
    for (w, h) in SIZES {
        let r = rows(&app, &Theme::color(), w, h);
        let shown = h as usize - 2 - 2;
        let hidden = app.edit.rows.len().saturating_sub(shown);
        let marked = r.iter().any(|l| l.contains(&format!("↓ {hidden} more")));
        assert_eq!(marked, hidden > 0, "{w}×{h}: {hidden} rows hidden");
        assert!(
            r.iter().any(|l| l.contains("F rms vs ω")),
            "{w}×{h}: the title is cut"
        );
    }
}
