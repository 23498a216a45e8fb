//! The groups of the explorer's state: the case loaded, the parameter
//! rows being edited, how the chart is viewed, what the jobs produced, and
//! the messages. Plain data: the transitions are `App`'s.

use super::{
    BasinView, Continuation, Editor, Focus, MapView, Message, Orbits, Pin, StabilityView,
    TraceState,
};
use crate::tui::rows::{Row, Setup};
use crate::tui::sweeps::Sweeps;
use crate::tui::theme::MarkerKind;
use hypoid_core::Direction;
use hypoid_core::Preset;

/// The case loaded and where it came from.
pub struct Case {
    /// Name of the loaded preset (file stem for a file).
    pub name: String,
    pub preset: Preset,
    /// The preset's setup: what `r` restores and "changed" compares with.
    pub original: Setup,
}

/// The parameter panel: its rows, their steps, and what is selected.
pub struct Editing {
    pub rows: Vec<Row>,
    pub steps: Vec<f64>,
    pub selected: usize,
    pub focus: Focus,
    pub editor: Option<Editor>,
}

/// How the chart and the trace panel are looked at.
pub struct ChartView {
    /// Grid index (counted upwards) of the frequency cursor.
    pub cursor: usize,
    /// Which sweep's branch the trace panel follows.
    pub branch: Direction,
    /// The chart in SI units (`u`, with a gear section).
    pub si: bool,
    /// The chart's ω window (`+`, `-`, `<`, `>`), `None`: the whole grid.
    pub zoom: Option<super::Window>,
    /// The chart's y axis as log10 of the metric (`Y`).
    pub log_y: bool,
    /// The trace panel's spectrum (`F`) in place of the phase portrait.
    pub spectrum: Option<hypoid_core::spectrum::Signal>,
    /// The order waterfall of this signal in place of the chart (`W`).
    pub waterfall: Option<hypoid_core::spectrum::Signal>,
    pub show_ltv: bool,
    pub marker: MarkerKind,
}

/// What the worker's jobs produced (and the pins kept of it).
pub struct Results {
    pub main: Sweeps,
    pub ltv: Sweeps,
    /// Named comparisons over the chart (`c`), at most [`super::MAX_PINS`].
    pub pins: Vec<Pin>,
    /// The continued branches over the chart.
    pub continuation: Continuation,
    /// The chart shows the orbit diagram instead of the response.
    pub orbits: Orbits,
    /// The map view's rows, while `setup.map` is set.
    pub map_view: Option<MapView>,
    /// The basin map at one ω (`B`), covering the chart while shown.
    pub basins: Option<BasinView>,
    /// The basin stability strip under the chart (`K`).
    pub stability: Option<StabilityView>,
    pub trace: TraceState,
}

/// The status line's message and the session's.
#[derive(Default)]
pub struct Messages {
    pub last: Option<Message>,
    /// Every message of the session, oldest first (the last 100).
    pub history: Vec<Message>,
}
