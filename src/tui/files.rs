//! What the explorer writes when asked: the current case as a RON preset
//! (`s`) and the main curve's sweeps as CSV (`e`), each atomically.

use super::rows::Setup;
use hypoid_core::export;
use hypoid_core::{Preset, SweepPoint};
use std::path::{Path, PathBuf};

/// The stem files are named after: a saved `-modified` preset keeps its base.
fn stem(preset_name: &str) -> &str {
    preset_name.strip_suffix("-modified").unwrap_or(preset_name)
}

/// Saves the setup as `<stem>-modified.ron` in `dir`; the message to show.
pub fn save_preset(
    dir: &Path,
    preset_name: &str,
    base: &Preset,
    setup: &Setup,
    show_ltv: bool,
) -> Result<PathBuf, String> {
    let path = dir.join(format!("{}-modified.ron", stem(preset_name)));
    let title = base.title.trim_end_matches(" (modified)");
    let preset = Preset {
        title: format!("{title} (modified)"),
        params: setup.params.clone(),
        grid: setup.settings.grid,
        trace_omegas: base.trace_omegas.clone(),
        compare_ltv: show_ltv,
    };
    export::atomic_write(&path, preset.to_ron().as_bytes())
        .map(|()| path.clone())
        .map_err(|e| format!("cannot save {}: {e}", path.display()))
}

/// Writes the points as `<stem>-sweep.csv` in `dir`.
pub fn export_csv(dir: &Path, preset_name: &str, points: &[SweepPoint]) -> Result<PathBuf, String> {
    let path = dir.join(format!("{}-sweep.csv", stem(preset_name)));
    export::atomic_write(&path, export::csv(points).as_bytes())
        .map(|()| path.clone())
        .map_err(|e| format!("cannot export {}: {e}", path.display()))
}
