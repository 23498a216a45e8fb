//! The key table in effect: [`BINDINGS`] with the config file's `keys` over
//! it (`keys: {"save": "S", "picker.filter": "f"}`), checked so that no two
//! bindings of a mode share a key. Input, the help overlay and the hints
//! read this, so a rebound key shows wherever its binding does.

use super::keys::{Action, BINDINGS, Binding, Key, Mode, matches};
use hypoid_core::map::BadValue;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyEventKind};
use std::collections::BTreeMap;

/// One binding as in effect: the table's, its keys perhaps rebound.
#[derive(Clone, Debug, PartialEq)]
pub struct Bound {
    pub mode: Mode,
    pub keys: Vec<Key>,
    /// How the keys are written in help and hints.
    pub label: String,
    pub action: Action,
    pub what: &'static str,
    pub hint: Option<&'static str>,
}

impl From<&Binding> for Bound {
    fn from(b: &Binding) -> Bound {
        Bound {
            mode: b.mode,
            keys: b.keys.to_vec(),
            label: b.label.to_string(),
            action: b.action,
            what: b.what,
            hint: b.hint,
        }
    }
}

impl Bound {
    /// Its name in the config file: `save`, `picker.close`.
    pub fn name(&self) -> String {
        match self.mode.prefix() {
            None => self.action.name().to_string(),
            Some(p) => format!("{p}.{}", self.action.name()),
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Keymap(Vec<Bound>);

impl Default for Keymap {
    fn default() -> Keymap {
        Keymap(BINDINGS.iter().map(Bound::from).collect())
    }
}

/// A rebinding refused: which entry, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct Refused {
    pub name: String,
    pub why: String,
}

impl Keymap {
    pub fn bindings(&self) -> &[Bound] {
        &self.0
    }

    /// The table with `keys` (binding name → keys, blank-separated) over it.
    pub fn with(keys: &BTreeMap<String, String>) -> Result<Keymap, Refused> {
        let mut map = Keymap::default();
        for (name, spec) in keys {
            let refuse = |why: String| Refused {
                name: name.clone(),
                why,
            };
            let Some(b) = map.0.iter_mut().find(|b| b.name() == *name) else {
                return Err(refuse(format!(
                    "no binding of that name; the names: {}",
                    names().join(", ")
                )));
            };
            if b.keys.contains(&Key::Printable) {
                return Err(refuse("typing cannot be rebound".into()));
            }
            let parsed: Vec<Key> = spec
                .split_whitespace()
                .map(parse)
                .collect::<Result<_, _>>()
                .map_err(|e| refuse(e.0))?;
            if parsed.is_empty() {
                return Err(refuse("no key given".into()));
            }
            b.label = parsed
                .iter()
                .map(|k| label(*k))
                .collect::<Vec<_>>()
                .join(" ");
            b.keys = parsed;
        }
        map.clash(keys).map(|()| map)
    }

    /// The first two bindings of a mode that share a key, told against the
    /// rebound one of them.
    fn clash(&self, rebound: &BTreeMap<String, String>) -> Result<(), Refused> {
        for (i, a) in self.0.iter().enumerate() {
            for b in self.0[i + 1..].iter().filter(|b| b.mode == a.mode) {
                let typing = |x: &Bound, y: &Bound| {
                    x.keys.contains(&Key::Printable)
                        && y.keys.iter().any(|k| matches!(k, Key::Char(_)))
                };
                let shared = a.keys.iter().find(|k| b.keys.contains(k));
                if shared.is_none() && !typing(a, b) && !typing(b, a) {
                    continue;
                }
                let (mine, other) = if rebound.contains_key(&b.name()) {
                    (b, a)
                } else {
                    (a, b)
                };
                let key = shared.map_or("a typed character".to_string(), |k| label(*k));
                return Err(Refused {
                    name: mine.name(),
                    why: format!(
                        "{key} is already {} ({}) in {}",
                        other.name(),
                        other.what,
                        mine.mode.title()
                    ),
                });
            }
        }
        Ok(())
    }

    /// The action a key press asks for in `mode`.
    pub fn action_for(&self, mode: Mode, ev: &KeyEvent) -> Option<Action> {
        if ev.kind == KeyEventKind::Release {
            return None;
        }
        let binding = self
            .0
            .iter()
            .filter(|b| b.mode == mode)
            .find(|b| b.keys.iter().any(|&k| matches(k, ev)))?;
        Some(match (binding.action, ev.code) {
            (Action::Type(_), KeyCode::Char(c)) => Action::Type(c),
            (a, _) => a,
        })
    }

    /// The status-line hints of a mode, as (keys, short name); with the
    /// chart focused ←/→ move the frequency cursor, not the value.
    pub fn hints_for(&self, mode: Mode, chart: bool) -> impl Iterator<Item = (&str, &str)> {
        self.0
            .iter()
            .filter(move |b| b.mode == mode)
            .filter_map(move |b| match (b.action, chart) {
                (Action::Right, true) => Some((b.label.as_str(), "cursor")),
                _ => Some((b.label.as_str(), b.hint?)),
            })
    }
}

/// Every name a binding can be rebound by, in table order.
pub fn names() -> Vec<String> {
    Keymap::default()
        .0
        .iter()
        .filter(|b| !b.keys.contains(&Key::Printable))
        .map(Bound::name)
        .collect()
}

/// The keys the config file can name, besides a single character.
const NAMED: [(&str, KeyCode); 14] = [
    ("tab", KeyCode::Tab),
    ("backtab", KeyCode::BackTab),
    ("enter", KeyCode::Enter),
    ("esc", KeyCode::Esc),
    ("backspace", KeyCode::Backspace),
    ("del", KeyCode::Delete),
    ("up", KeyCode::Up),
    ("down", KeyCode::Down),
    ("left", KeyCode::Left),
    ("right", KeyCode::Right),
    ("home", KeyCode::Home),
    ("end", KeyCode::End),
    ("pgup", KeyCode::PageUp),
    ("pgdn", KeyCode::PageDown),
];

/// A key as the config file writes it: `S`, `ctrl-s`, `F2`, `space`, `pgdn`.
pub fn parse(text: &str) -> Result<Key, BadValue> {
    let mut chars = text.chars();
    if let (Some(c), None) = (chars.next(), chars.next()) {
        return Ok(Key::Char(c));
    }
    let lower = text.to_lowercase();
    if let Some(rest) = lower.strip_prefix("ctrl-") {
        let mut c = rest.chars();
        return match (c.next(), c.next()) {
            (Some(c), None) if c.is_ascii_alphanumeric() => Ok(Key::Ctrl(c)),
            _ => Err(BadValue(format!(
                "{text}: Ctrl goes with one letter or digit"
            ))),
        };
    }
    if lower == "space" {
        return Ok(Key::Char(' '));
    }
    if let Some(n) = lower.strip_prefix('f').and_then(|n| n.parse::<u8>().ok())
        && (1..=12).contains(&n)
    {
        return Ok(Key::Code(KeyCode::F(n)));
    }
    NAMED
        .iter()
        .find(|(name, _)| *name == lower)
        .map(|(_, code)| Key::Code(*code))
        .ok_or_else(|| {
            let named: Vec<&str> = NAMED.iter().map(|(n, _)| *n).collect();
            BadValue(format!(
                "{text} is not a key: one character, ctrl-X, F1 to F12, space or {}",
                named.join(", ")
            ))
        })
}

/// A key as help and hints write it.
pub fn label(key: Key) -> String {
    match key {
        Key::Char(' ') => "Space".into(),
        Key::Char(c) => c.to_string(),
        Key::Ctrl(c) => format!("Ctrl-{}", c.to_ascii_uppercase()),
        Key::Printable => "a-z …".into(),
        Key::Code(code) => match code {
            KeyCode::Up => "↑".into(),
            KeyCode::Down => "↓".into(),
            KeyCode::Left => "←".into(),
            KeyCode::Right => "→".into(),
            KeyCode::PageUp => "PgUp".into(),
            KeyCode::PageDown => "PgDn".into(),
            KeyCode::Backspace => "⌫".into(),
            KeyCode::Delete => "Del".into(),
            KeyCode::F(n) => format!("F{n}"),
            other => format!("{other}"),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ratatui::crossterm::event::KeyModifiers;

    fn rebind(pairs: &[(&str, &str)]) -> Result<Keymap, Refused> {
        let keys = pairs
            .iter()
            .map(|(a, b)| (a.to_string(), b.to_string()))
            .collect();
        Keymap::with(&keys)
    }

    fn press(c: char) -> KeyEvent {
        KeyEvent::new(KeyCode::Char(c), KeyModifiers::NONE)
    }

    #[test]
    fn the_table_as_shipped_has_no_clash_and_every_name_is_one_binding() {
        assert_eq!(Keymap::default().clash(&BTreeMap::new()), Ok(()));
        let names = names();
        for n in &names {
            assert_eq!(names.iter().filter(|m| *m == n).count(), 1, "{n}");
        }
    }

    #[test]
    fn a_rebound_key_acts_and_is_written_in_help_and_hints() {
        let map = rebind(&[("save", "S ctrl-w"), ("pin", "s")]).unwrap();
        assert_eq!(
            map.action_for(Mode::Normal, &press('S')),
            Some(Action::Save)
        );
        assert_eq!(map.action_for(Mode::Normal, &press('s')), Some(Action::Pin));
        let ctrl_w = KeyEvent::new(KeyCode::Char('w'), KeyModifiers::CONTROL);
        assert_eq!(map.action_for(Mode::Normal, &ctrl_w), Some(Action::Save));
        assert!(
            map.hints_for(Mode::Normal, false)
                .any(|h| h == ("S Ctrl-W", "save"))
        );
        assert!(
            map.hints_for(Mode::Normal, false)
                .any(|h| h == ("s", "pin"))
        );
        let picker = rebind(&[("picker.down", "F3 n")]).unwrap();
        let f3 = KeyEvent::new(KeyCode::F(3), KeyModifiers::NONE);
        assert_eq!(picker.action_for(Mode::Picker, &f3), Some(Action::Down));
        assert_eq!(picker.action_for(Mode::Picker, &press('j')), None);
        // the same name in another mode is another binding
        assert_eq!(
            picker.action_for(Mode::Normal, &press('j')),
            Some(Action::Down)
        );
    }

    #[test]
    fn clashes_unknown_names_and_bad_keys_are_refused_by_name() {
        let e = rebind(&[("pin", "s")]).unwrap_err();
        assert_eq!(e.name, "pin");
        assert!(e.why.contains("s is already save"), "{}", e.why);
        let e = rebind(&[("picker.filter", "j")]).unwrap_err();
        assert!(e.why.contains("j is already picker.down"), "{}", e.why);
        // a letter in a mode that types would never be typed
        let e = rebind(&[("prompt.close", "x")]).unwrap_err();
        assert!(e.why.contains("a typed character"), "{}", e.why);
        let e = rebind(&[("pinn", "x")]).unwrap_err();
        assert!(e.why.contains("no binding of that name") && e.why.contains("zoom_in"));
        let e = rebind(&[("save", "ctrl-shift-s")]).unwrap_err();
        assert!(e.why.contains("Ctrl goes with one letter"), "{}", e.why);
        let e = rebind(&[("save", "hyper")]).unwrap_err();
        assert!(e.why.contains("hyper is not a key"), "{}", e.why);
        assert!(rebind(&[("edit.type", "x")]).is_err());
        assert!(rebind(&[("save", " ")]).is_err());
    }
}
