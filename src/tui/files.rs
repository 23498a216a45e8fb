//! What the explorer writes when asked: the current case as a RON preset
//! (`s`), the main curve's sweeps as CSV (`e`) and, in map view, the map
//! (`e`), the chart as SVG (`f`). Each is made here as a file name and its
//! bytes; the prompt (`app/prompt.rs`) asks for the name, and before
//! replacing a file, then writes it atomically.

use super::rows::Setup;
use crate::files::WriteError;
use hypoid_core::export;
use hypoid_core::map::Map;
use hypoid_core::{Preset, SweepPoint};
use std::path::{Path, PathBuf};

/// The stem files are named after: a saved `-modified` preset keeps its base.
fn stem(preset_name: &str) -> &str {
    preset_name.strip_suffix("-modified").unwrap_or(preset_name)
}

/// A file to write: where by default, and what.
pub type File = (PathBuf, Vec<u8>);

/// Writes `bytes` to `path` atomically; the path written.
pub fn write(path: &Path, bytes: &[u8]) -> Result<PathBuf, WriteError> {
    crate::files::atomic_write(path, bytes).map(|()| path.to_path_buf())
}

/// The setup as `<stem>-modified.ron` in `dir`.
pub fn save_preset(
    dir: &Path,
    preset_name: &str,
    base: &Preset,
    setup: &Setup,
    show_ltv: bool,
) -> File {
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
    (path, preset.to_ron().into_bytes())
}

/// The points as `<stem>-sweep.csv` in `dir`, after the `#` lines saying
/// what made them.
pub fn export_csv(
    dir: &Path,
    preset_name: &str,
    points: &[SweepPoint],
    meta: &export::Meta,
) -> File {
    let path = dir.join(format!("{}-sweep.csv", stem(preset_name)));
    (path, (meta.csv_lines() + &export::csv(points)).into_bytes())
}

/// A map's CSV as `<stem>-map-<y>.csv` in `dir`.
pub fn export_map(dir: &Path, preset_name: &str, map: &Map, text: String) -> File {
    let path = dir.join(format!(
        "{}-map-{}.csv",
        stem(preset_name),
        map.y.param.name()
    ));
    (path, text.into_bytes())
}

/// Basin cells' CSV as `<stem>-basins-<ω>.csv` in `dir`.
pub fn export_basins(dir: &Path, preset_name: &str, omega: f64, text: String) -> File {
    let path = dir.join(format!("{}-basins-{omega}.csv", stem(preset_name)));
    (path, text.into_bytes())
}

/// The waterfall of one signal and sweep (`what`: `f-up`) as
/// `<stem>-waterfall-<what>.csv` in `dir`.
pub fn export_waterfall(dir: &Path, preset_name: &str, what: &str, text: String) -> File {
    let path = dir.join(format!("{}-waterfall-{what}.csv", stem(preset_name)));
    (path, text.into_bytes())
}

/// A figure as `<stem>-<what>.svg` in `dir`.
pub fn export_figure(dir: &Path, preset_name: &str, what: &str, bytes: Vec<u8>) -> File {
    (dir.join(format!("{}-{what}.svg", stem(preset_name))), bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_write_that_fails_names_the_path_and_the_cause() {
        let dir = std::env::temp_dir().join(format!("hypoid-no-such-dir-{}", std::process::id()));
        let path = dir.join("x.ron");
        let e = write(&path, b"x").unwrap_err();
        assert_eq!(e.path, path);
        assert_eq!(e.source.kind(), std::io::ErrorKind::NotFound);
        let text = e.to_string();
        assert_eq!(
            text,
            format!("cannot write {}: {}", path.display(), e.source)
        );
        assert!(!path.exists(), "nothing half-written");
    }
}
