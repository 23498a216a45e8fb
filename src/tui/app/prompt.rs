//! The file prompt of `s`, `e` and `f`: the file's name, proposed and
//! editable, and a question before a file that exists is replaced. The
//! bytes are made when the key is pressed, so what is written is what was
//! on screen then.

use super::{App, Effect, Overlay};
use crate::tui::files;
use crate::tui::keys::Action;
use std::path::PathBuf;

#[derive(Clone, Debug)]
pub struct Prompt {
    /// The file name, in the explorer's folder (a path is taken as given).
    pub text: String,
    /// The file exists: asking whether to replace it.
    pub replacing: bool,
    bytes: Vec<u8>,
    /// What the status line says once written, before the path.
    done: String,
}

/// Longest name typed.
const MAX_NAME: usize = 200;

impl App {
    /// Asks where to write `file`; `done` ("saved", "exported 362 points to").
    pub(super) fn ask(&mut self, (path, bytes): files::File, done: impl Into<String>) {
        let text = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        self.open(Overlay::Prompt(Prompt {
            text,
            replacing: false,
            bytes,
            done: done.into(),
        }));
        self.info("Enter writes the file under this name, Esc cancels");
    }

    fn target(&self, text: &str) -> PathBuf {
        let p = PathBuf::from(text);
        if p.is_absolute() {
            p
        } else {
            self.out_dir.join(p)
        }
    }

    pub(super) fn update_prompt(&mut self, action: Action) -> Vec<Effect> {
        let Some(pr) = self.prompt_mut() else {
            return Vec::new();
        };
        match (action, pr.replacing) {
            (Action::Close, _) => {
                self.take_prompt();
                self.info("nothing written");
            }
            (Action::Type('y') | Action::Confirm, true) => self.write_prompted(),
            (Action::Type(_), true) => {
                pr.replacing = false;
                self.info("not replaced: change the name, or Esc");
            }
            (Action::Type(c), false) if pr.text.chars().count() < MAX_NAME && !c.is_control() => {
                pr.text.push(c);
            }
            (Action::Backspace, _) => {
                pr.replacing = false;
                pr.text.pop();
            }
            (Action::Confirm, false) => {
                let text = pr.text.trim().to_string();
                let target = self.target(&text);
                if text.is_empty() {
                    self.error("give the file a name");
                } else if target.is_dir() {
                    // (replacing it would only fail: a folder is not replaced)
                    let shown = target.display();
                    self.error(format!("{shown} is a folder: give a file name"));
                } else if target.exists() {
                    let shown = self.target(&text).display().to_string();
                    if let Some(pr) = self.prompt_mut() {
                        pr.replacing = true;
                    }
                    self.error(format!("{shown} exists: replace it? y / n"));
                } else {
                    self.write_prompted();
                }
            }
            _ => {}
        }
        Vec::new()
    }

    fn write_prompted(&mut self) {
        let Some(pr) = self.take_prompt() else {
            return;
        };
        match files::write(&self.target(pr.text.trim()), &pr.bytes) {
            Ok(path) => self.info(format!("{} {}", pr.done, path.display())),
            Err(e) => self.error(e.to_string()),
        }
    }
}
