//! How the data are viewed: zoom and pan on the chart's ω axis, around the
//! cursor; the log-y option; the trace panel's spectrum. The zoom window is
//! a range of grid indices, so it always holds whole points; it follows the
//! cursor and resets when the grid changes.

use super::App;

/// The fewest grid points a zoomed window shows.
const MIN_POINTS: usize = 8;

/// Grid indices `lo..=hi` shown on the chart.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Window {
    pub lo: usize,
    pub hi: usize,
}

impl App {
    /// The ω indices the chart shows: the zoom's, or the whole grid.
    pub fn window(&self) -> Window {
        let last = self.grid_len().saturating_sub(1);
        self.chart.zoom.unwrap_or(Window { lo: 0, hi: last })
    }

    /// The ω range the chart shows.
    pub fn omega_window(&self) -> (f64, f64) {
        let (g, w) = (self.setup.settings.grid, self.window());
        (g.omega(w.lo), g.omega(w.hi))
    }

    /// Halves (`inward`) or doubles the window, around the cursor.
    pub(super) fn zoom_by(&mut self, inward: bool) {
        let last = self.grid_len().saturating_sub(1);
        let w = self.window();
        let span = w.hi - w.lo;
        let new_span = if inward {
            (span / 2).max(MIN_POINTS - 1)
        } else {
            span * 2
        };
        if new_span >= last {
            self.chart.zoom = None;
            return self.info("zoom: the whole ω range");
        }
        if new_span == span {
            return self.error(format!("zoom: {MIN_POINTS} points is the closest"));
        }
        // the cursor keeps its place in the window
        let frac = (self.chart.cursor - w.lo) as f64 / span.max(1) as f64;
        let lo = self.chart.cursor as f64 - frac * new_span as f64;
        self.set_window(lo.round() as i64, new_span);
        self.say_window("zoom");
    }

    /// The window as the chart's x axis draws it (its ends are the axis's).
    fn say_window(&mut self, what: &str) {
        let (a, b) = self.omega_window();
        let reset = self.key_label(crate::tui::keys::Action::ZoomReset);
        let span = match self.si_scales() {
            Some(s) => format!("{:.0} to {:.0} rpm", s.pinion_rpm(a), s.pinion_rpm(b)),
            None => format!("ω {a:.3} to {b:.3}"),
        };
        self.info(format!("{what}: {span} ({reset} resets)"));
    }

    /// Moves the window by half its width (`dir` ±1), the cursor with it.
    pub(super) fn pan(&mut self, dir: i64) {
        let Some(w) = self.chart.zoom else {
            return self.error("pan: zoom in first (+)");
        };
        let span = w.hi - w.lo;
        let by = dir * (span as i64 / 2).max(1);
        self.set_window(w.lo as i64 + by, span);
        let w = self.window();
        self.chart.cursor = self.chart.cursor.clamp(w.lo, w.hi);
        self.say_window("pan");
    }

    pub(super) fn zoom_reset(&mut self) {
        self.chart.zoom = None;
        self.info("zoom: the whole ω range");
    }

    /// Keeps the cursor inside the window by moving the window.
    pub(super) fn follow_cursor(&mut self) {
        let Some(w) = self.chart.zoom else { return };
        let span = w.hi - w.lo;
        if self.chart.cursor < w.lo {
            self.set_window(self.chart.cursor as i64, span);
        } else if self.chart.cursor > w.hi {
            self.set_window(self.chart.cursor as i64 - span as i64, span);
        }
    }

    fn set_window(&mut self, lo: i64, span: usize) {
        let last = self.grid_len().saturating_sub(1) as i64;
        let lo = lo.clamp(0, (last - span as i64).max(0)) as usize;
        self.chart.zoom = Some(Window {
            lo,
            hi: (lo + span).min(last as usize),
        });
    }

    pub(super) fn toggle_log_y(&mut self) {
        self.chart.log_y = !self.chart.log_y;
        let how = if self.chart.log_y {
            "log10 (values ≤ 0 are not drawn)"
        } else {
            "linear"
        };
        self.info(format!("y axis: {how}"));
    }

    /// The spectrum of F, then of p, then the phase portrait again.
    pub(super) fn cycle_spectrum(&mut self) -> Vec<super::Effect> {
        use hypoid_core::spectrum::Signal;
        self.chart.spectrum = match self.chart.spectrum {
            None => Some(Signal::Force),
            Some(Signal::Force) => Some(Signal::Displacement),
            Some(Signal::Displacement) => None,
        };
        let what = match self.chart.spectrum {
            Some(Signal::Force) => "the spectrum of F",
            Some(Signal::Displacement) => "the spectrum of p",
            None => "the phase portrait",
        };
        self.info(format!("trace panel: {what} (F changes it)"));
        if self.chart.spectrum.is_some() {
            self.spectra_needed()
        } else {
            Vec::new()
        }
    }
}
