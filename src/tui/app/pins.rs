//! Named comparisons: `c` pins the current curve under a label (the preset
//! and the parameters that differ from it), up to four at once; `P` lists
//! them, where `d` removes one.

use super::{App, Overlay, Sweeps};
use crate::tui::keys::Action;
use crate::tui::rows::Row;
use hypoid_core::units::Scales;
use hypoid_core::{Direction, Metric};

/// Most pins at once: each gets its own style and digit.
pub const MAX_PINS: usize = 4;

/// A pinned curve and what it was.
#[derive(Clone, Debug, PartialEq)]
pub struct Pin {
    pub label: String,
    pub sweeps: Sweeps,
    /// Its case's way to SI (from its gear section): its curve keeps its own
    /// N and rpm whatever case is loaded after it. `None`: model units only.
    pub scales: Option<Scales>,
}

impl Pin {
    /// The pinned metric at `omega` on the `dir` sweep: the nearest point's.
    pub fn value_at(&self, dir: Direction, omega: f64, metric: Metric) -> Option<f64> {
        let pts = self.sweeps.get(dir);
        let p = pts
            .iter()
            .min_by(|a, b| (a.omega - omega).abs().total_cmp(&(b.omega - omega).abs()))?;
        Some(metric.of(&p.metrics)).filter(|v| v.is_finite())
    }
}

impl App {
    /// "fig03 rk 1→2, ζ 0.05→0.1": the preset, then each row that differs
    /// from it, as it was and as it is.
    pub fn pin_label(&self) -> String {
        let diffs: Vec<String> = self
            .edit
            .rows
            .iter()
            .filter(|r| **r != Row::Metric && r.changed(&self.setup, &self.case.original))
            .map(|r| {
                format!(
                    "{} {}→{}",
                    r.label(),
                    r.value(&self.case.original),
                    r.value(&self.setup)
                )
            })
            .collect();
        if diffs.is_empty() {
            self.case.name.clone()
        } else {
            format!("{} {}", self.case.name, diffs.join(", "))
        }
    }

    pub(super) fn pin(&mut self) {
        if self.results.main.is_empty() {
            return self.error("nothing to pin yet");
        }
        if self.results.pins.len() >= MAX_PINS {
            return self.error(format!(
                "{MAX_PINS} pins already: P lists them, d there removes one"
            ));
        }
        let label = self.pin_label();
        if self.results.pins.iter().any(|p| p.label == label) {
            return self.error(format!("already pinned: {label}"));
        }
        self.results.pins.push(Pin {
            label: label.clone(),
            sweeps: self.results.main.clone(),
            scales: self
                .setup
                .gear
                .as_ref()
                .map(hypoid_core::units::GearData::scales),
        });
        self.info(format!(
            "pin {}: {label} (P lists the pins)",
            self.results.pins.len()
        ));
    }

    /// Keys while the pin list is open.
    pub(super) fn update_pins(&mut self, action: Action) {
        let n = self.results.pins.len();
        let Some(Overlay::Pins { selected }) = &mut self.overlay else {
            return;
        };
        match action {
            Action::Close | Action::PinList => self.overlay = None,
            Action::Up if n > 0 => *selected = (*selected + n - 1) % n,
            Action::Down if n > 0 => *selected = (*selected + 1) % n,
            Action::Remove if n > 0 => {
                let i = (*selected).min(n - 1);
                // (at the same place, or the last one left)
                *selected = i.min((n - 1).saturating_sub(1));
                let gone = self.results.pins.remove(i);
                self.info(format!("removed pin {}: {}", i + 1, gone.label));
            }
            _ => {}
        }
    }
}
