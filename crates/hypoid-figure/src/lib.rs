//! The painters of paper-style figures, as SVG, PNG or PDF: the frequency
//! response of a case, or of every panel of a paper figure in one grid,
//! optionally with its continued branches; a steady state's time history
//! and phase portrait; the orbit diagram; a map's heat map; the basin map
//! at one ω and basin stability along ω; the order waterfall of a sweep.
//! `hypoid figure` and Python's `hypoid.figure` ask for one through a
//! typed [`request::FigureRequest`]; `hypoid reproduce` and the explorer
//! draw with the painters directly. No argument parsing, no terminal here.

mod axes;
pub mod basins;
mod canvas;
pub mod colour_scale;
pub mod data;
mod error;
mod font;
mod glyphs;
pub mod heat;
mod history;
pub mod legend;
pub mod letters;
mod orbits;
mod pdf;
mod pdf_font;
mod rect;
pub mod request;
pub mod response;
mod response_data;
pub mod stability;
pub mod style;
pub mod waterfall;
mod waterfall_data;

pub use basins::{BasinMap, basin_figure};
pub use canvas::{FONT, Kind, Painter, render, render_with};
pub use error::{DrawError, Painted};
pub use heat::Heat;
pub use history::History;
pub use orbits::Orbits;
pub use request::{FigureRequest, Mode};
pub use response::{Panel, Response};
pub use stability::Stability;
pub use style::{Place, Style};
pub use waterfall::Waterfall;

use hypoid_core::{
    ContinuationSettings, Family, Metric, Preset, SweepSettings, branches, collect_both, preset,
    seeds_of,
};

/// The panels of a paper figure: the embedded presets `<figure><letter>`.
pub fn panels_of(figure: &str) -> Vec<&'static str> {
    preset::embedded()
        .iter()
        .map(|(n, _)| *n)
        .filter(|n| {
            n.strip_prefix(figure)
                .is_some_and(|rest| rest.len() == 1 && rest.chars().all(|c| c.is_ascii_lowercase()))
        })
        .collect()
}

/// A case's panel: both sweeps and, if asked, every branch over its grid.
pub fn panel(title: &str, preset: &Preset, s: &SweepSettings, with_branches: bool) -> Panel {
    let (up, down) = collect_both(&preset.params, s);
    let found = if with_branches {
        let cs = ContinuationSettings::over(s);
        // every periodic point of the two sweeps seeds, as `continue` does
        let seeds = seeds_of(up.iter().chain(&down));
        branches(&Family::in_omega(&preset.params, cs), s, &seeds, &|| false).0
    } else {
        Vec::new()
    };
    // linear: one sweep is the whole response
    let ltv = if preset.compare_ltv {
        hypoid_core::collect(
            &preset.params.ltv_counterpart(),
            s,
            hypoid_core::Direction::Up,
        )
    } else {
        Vec::new()
    };
    Panel {
        title: title.into(),
        up,
        down,
        branches: found,
        metric: Metric::FRms,
        ltv,
        units: preset
            .gear
            .as_ref()
            .map(hypoid_core::units::GearData::scales),
        down_start: s.down_start,
    }
}

/// A preset's title up to its first `;` (the paper's panel captions run on).
pub fn short_title(title: &str) -> &str {
    title.split(';').next().unwrap_or(title).trim()
}
