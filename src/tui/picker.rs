//! The preset picker's state: every embedded preset, then the RON files of
//! `./presets` and of the working folder (where `s` saves) that are not just
//! a copy of an embedded one; `/` filters them by name and title.

use super::keys::Action;
use hypoid_core::preset::{self, Preset, PresetError};
use std::path::Path;

/// A line of the preset picker.
#[derive(Clone, Debug)]
pub struct PickerEntry {
    /// What [`Preset::load`] takes: an embedded name or a file path.
    pub source: String,
    pub name: String,
    /// The title, or why the file does not load.
    pub title: Result<String, PresetError>,
}

#[derive(Clone, Debug)]
pub struct Picker {
    pub entries: Vec<PickerEntry>,
    /// Position in [`Picker::visible`].
    pub selected: usize,
    /// Shown are the entries whose name or title holds this (any case).
    pub filter: String,
    /// Keys type into the filter (after `/`).
    pub filtering: bool,
}

/// What a key did in the picker.
pub enum Picked {
    Stay,
    Close,
    /// Load this source.
    Load(String),
}

impl Picker {
    /// The picker over the files of `dirs`, on the entry named `current`.
    pub fn open(dirs: &[&Path], current: &str) -> Picker {
        let entries = picker_entries(dirs);
        let selected = entries.iter().position(|e| e.name == current).unwrap_or(0);
        Picker {
            entries,
            selected,
            filter: String::new(),
            filtering: false,
        }
    }

    /// Indices of the entries the filter lets through, in order.
    pub fn visible(&self) -> Vec<usize> {
        let f = self.filter.to_lowercase();
        let holds = |e: &PickerEntry| {
            let title = e.title.as_deref().unwrap_or_default();
            e.name.to_lowercase().contains(&f) || title.to_lowercase().contains(&f)
        };
        (0..self.entries.len())
            .filter(|&i| holds(&self.entries[i]))
            .collect()
    }

    pub fn update(&mut self, action: Action) -> Picked {
        let shown = self.visible();
        let n = shown.len().max(1);
        let last = shown.len().saturating_sub(1);
        match action {
            Action::Up => self.selected = (self.selected + n - 1) % n,
            Action::Down => self.selected = (self.selected + 1) % n,
            Action::Home => self.selected = 0,
            Action::End => self.selected = last,
            Action::PageUp => self.selected = self.selected.saturating_sub(10),
            Action::PageDown => self.selected = (self.selected + 10).min(last),
            Action::Filter => self.filtering = true,
            Action::Type(c) if self.filtering => self.refilter(|f| f.push(c)),
            Action::Backspace if self.filtering => self.refilter(|f| {
                f.pop();
            }),
            // Esc ends the filter first, then closes
            Action::Close if self.filtering => {
                self.filtering = false;
                self.refilter(String::clear);
            }
            Action::Close => return Picked::Close,
            Action::Confirm => {
                if let Some(e) = shown.get(self.selected).map(|&i| &self.entries[i]) {
                    return Picked::Load(e.source.clone());
                }
            }
            _ => {}
        }
        Picked::Stay
    }

    /// Changes the filter, keeping the selected entry where it still shows.
    fn refilter(&mut self, change: impl FnOnce(&mut String)) {
        let was = self.visible().get(self.selected).copied();
        change(&mut self.filter);
        let shown = self.visible();
        self.selected = was
            .and_then(|w| shown.iter().position(|&i| i == w))
            .unwrap_or(0);
    }
}

/// Every embedded preset, then the RON files of `dirs` that are not just a
/// copy of an embedded one (a file in two of them once).
pub fn picker_entries(dirs: &[&Path]) -> Vec<PickerEntry> {
    let mut entries: Vec<PickerEntry> = preset::embedded()
        .iter()
        .map(|(name, text)| PickerEntry {
            source: name.to_string(),
            name: name.to_string(),
            title: Preset::parse(text, name).map(|p| p.title),
        })
        .collect();
    let mut seen = std::collections::HashSet::new();
    for dir in dirs {
        for (name, loaded) in preset::files_in(dir) {
            let path = dir.join(format!("{name}.ron"));
            let same_as_embedded = preset::embedded().iter().any(|(n, text)| {
                *n == name && loaded.as_ref().ok() == Preset::parse(text, n).ok().as_ref()
            });
            let fresh = seen.insert(std::fs::canonicalize(&path).unwrap_or(path.clone()));
            if !same_as_embedded && fresh {
                entries.push(PickerEntry {
                    source: path.display().to_string(),
                    name,
                    title: loaded.map(|p| p.title),
                });
            }
        }
    }
    entries
}
