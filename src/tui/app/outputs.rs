//! What `s` and `e` write: the setup as a RON preset, the sweeps as CSV,
//! each through the file-name prompt.

use super::App;
use crate::tui::files;

impl App {
    pub(super) fn save(&mut self) {
        // an unchanged case is the preset itself: its own name and title
        if !self.is_modified() {
            let preset = hypoid_core::Preset {
                compare_ltv: self.chart.show_ltv,
                ..self.case.preset.clone()
            };
            let path = self.out_dir.join(format!("{}.ron", self.case.name));
            return self.ask((path, preset.to_ron().into_bytes()), "saved");
        }
        let file = files::save_preset(
            &self.out_dir,
            &self.case.name,
            &self.case.preset,
            &self.setup,
            self.chart.show_ltv,
        );
        self.ask(file, "saved");
    }

    pub(super) fn export(&mut self) {
        if self.results.main.is_empty() {
            return self.error("nothing to export yet");
        }
        let points = self.results.main.points();
        let meta = hypoid_core::export::Meta::new(
            &self.case.name,
            &self.case.preset.title,
            &self.setup.params,
            &self.setup.settings,
        );
        let file = files::export_csv(&self.out_dir, &self.case.name, &points, &meta);
        self.ask(file, format!("exported {} points to", points.len()));
    }
}
