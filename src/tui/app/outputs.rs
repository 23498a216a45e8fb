//! What `s` and `e` write: the setup as a RON preset, the sweeps as CSV,
//! each through the file-name prompt.

use super::App;
use crate::tui::files;

impl App {
    pub(super) fn save(&mut self) {
        let file = files::save_preset(
            &self.out_dir,
            &self.preset_name,
            &self.preset,
            &self.setup,
            self.show_ltv,
        );
        self.ask(file, "saved");
    }

    pub(super) fn export(&mut self) {
        if self.main.is_empty() {
            return self.error("nothing to export yet");
        }
        let points = self.main.points();
        let meta = hypoid_core::export::Meta::new(
            &self.preset_name,
            &self.preset.title,
            &self.setup.params,
            &self.setup.settings,
        );
        let file = files::export_csv(&self.out_dir, &self.preset_name, &points, &meta);
        self.ask(file, format!("exported {} points to", points.len()));
    }
}
