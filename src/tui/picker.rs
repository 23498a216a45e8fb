//! The preset picker's state: every embedded preset, then the RON files of
//! `./presets` that are not just a copy of an embedded one.

use super::keys::Action;
use hypoid_core::preset::{self, Preset};
use std::path::Path;

/// A line of the preset picker.
#[derive(Clone, Debug)]
pub struct PickerEntry {
    /// What [`Preset::load`] takes: an embedded name or a file path.
    pub source: String,
    pub name: String,
    /// The title, or why the file does not load.
    pub title: Result<String, String>,
}

#[derive(Clone, Debug)]
pub struct Picker {
    pub entries: Vec<PickerEntry>,
    pub selected: usize,
}

/// What a key did in the picker.
pub enum Picked {
    Stay,
    Close,
    /// Load this source.
    Load(String),
}

impl Picker {
    /// The picker over `dir`'s files, on the entry named `current`.
    pub fn open(dir: &Path, current: &str) -> Picker {
        let entries = picker_entries(dir);
        let selected = entries.iter().position(|e| e.name == current).unwrap_or(0);
        Picker { entries, selected }
    }

    pub fn update(&mut self, action: Action) -> Picked {
        let n = self.entries.len().max(1);
        match action {
            Action::Up => self.selected = (self.selected + n - 1) % n,
            Action::Down => self.selected = (self.selected + 1) % n,
            Action::Close => return Picked::Close,
            Action::Confirm => {
                if let Some(e) = self.entries.get(self.selected) {
                    return Picked::Load(e.source.clone());
                }
            }
            _ => {}
        }
        Picked::Stay
    }
}

/// Every embedded preset, then the RON files of `dir` that are not just a
/// copy of an embedded one.
pub fn picker_entries(dir: &Path) -> Vec<PickerEntry> {
    let mut entries: Vec<PickerEntry> = preset::embedded()
        .iter()
        .map(|(name, text)| PickerEntry {
            source: name.to_string(),
            name: name.to_string(),
            title: Preset::parse(text, name)
                .map(|p| p.title)
                .map_err(|e| e.to_string()),
        })
        .collect();
    for (name, loaded) in preset::files_in(dir) {
        let same_as_embedded = preset::embedded().iter().any(|(n, text)| {
            *n == name && loaded.as_ref().ok() == Preset::parse(text, n).ok().as_ref()
        });
        if !same_as_embedded {
            entries.push(PickerEntry {
                source: dir.join(format!("{name}.ron")).display().to_string(),
                name,
                title: loaded.map(|p| p.title).map_err(|e| e.to_string()),
            });
        }
    }
    entries
}
