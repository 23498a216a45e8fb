//! What the explorer writes when asked: the current case as a RON preset
//! (`s`), the main curve's sweeps as CSV (`e`) and, in map view, the map
//! (`e`), each atomically.

use super::rows::Setup;
use hypoid_core::export;
use hypoid_core::map::Map;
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
        // kept while it still decides the parameters as they are now
        gear: base.gear.clone().filter(|g| {
            let mut p = setup.params.clone();
            g.apply(&mut p);
            p == setup.params
        }),
        // its series are in the parameters now
        mesh_table: None,
    };
    export::atomic_write(&path, preset.to_ron().as_bytes())
        .map(|()| path.clone())
        .map_err(|e| format!("cannot save {}: {e}", path.display()))
}

/// Writes the points as `<stem>-sweep.csv` in `dir`, after the `#` lines
/// saying what made them.
pub fn export_csv(
    dir: &Path,
    preset_name: &str,
    points: &[SweepPoint],
    meta: &export::Meta,
) -> Result<PathBuf, String> {
    let path = dir.join(format!("{}-sweep.csv", stem(preset_name)));
    let text = meta.csv_lines() + &export::csv(points);
    export::atomic_write(&path, text.as_bytes())
        .map(|()| path.clone())
        .map_err(|e| format!("cannot export {}: {e}", path.display()))
}

/// Writes a map's CSV as `<stem>-map-<y>.csv` in `dir`.
pub fn export_map(dir: &Path, preset_name: &str, map: &Map, text: &str) -> Result<PathBuf, String> {
    let path = dir.join(format!(
        "{}-map-{}.csv",
        stem(preset_name),
        map.y.param.name()
    ));
    export::atomic_write(&path, text.as_bytes())
        .map(|()| path.clone())
        .map_err(|e| format!("cannot export {}: {e}", path.display()))
}

/// Writes `bytes` (a figure) as `<stem>-<what>.svg` in `dir`.
pub fn export_figure(
    dir: &Path,
    preset_name: &str,
    what: &str,
    bytes: &[u8],
) -> Result<PathBuf, String> {
    let path = dir.join(format!("{}-{what}.svg", stem(preset_name)));
    export::atomic_write(&path, bytes)
        .map(|()| path.clone())
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
}
