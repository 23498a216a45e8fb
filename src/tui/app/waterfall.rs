//! The order waterfall (`W`): the chart becomes the spectra of the branch
//! it shows, order against ω, one column a point, filled as the sweep's
//! points arrive (each carries its spectra, taken in the worker from its
//! own samples). `F` switches F/p inside it, `e` exports it as
//! `hypoid waterfall` writes it, `W` or Esc leaves. The spectrum panel
//! (`F` outside it) draws the same captured spectrum of the cursor's point.

use super::App;
use super::Effect;
use crate::tui::theme::arrow;
use hypoid_core::names::Named;
use hypoid_core::spectrum::{Signal, Spectrum};
use hypoid_core::waterfall::{OrderLine, TOP_ORDER, lines};
use hypoid_core::{Direction, Kind, SweepPoint};

/// Orders the readout names, strongest first.
const READOUT_ORDERS: usize = 4;

/// What a signal is called on screen.
pub fn signal_name(signal: Signal) -> &'static str {
    match signal {
        Signal::Force => "F",
        Signal::Displacement => "p",
    }
}

impl App {
    pub fn waterfall_shown(&self) -> bool {
        self.chart.waterfall.is_some()
    }

    pub(super) fn toggle_waterfall(&mut self) -> Vec<Effect> {
        if self.chart.waterfall.take().is_some() {
            self.info("frequency response");
            return Vec::new();
        }
        if self.map_shown() {
            self.error("waterfall: leave the map view first (M)");
            return Vec::new();
        }
        self.chart.waterfall = Some(Signal::Force);
        let keys = [
            super::super::keys::Action::Spectrum,
            super::super::keys::Action::Export,
            super::super::keys::Action::Waterfall,
        ]
        .map(|a| self.key_label(a));
        self.info(format!(
            "order waterfall of the {} sweep: {} switches F/p, {} exports, {} or Esc goes back",
            self.chart.branch.name(),
            keys[0],
            keys[1],
            keys[2]
        ));
        self.spectra_needed()
    }

    /// `F` in the waterfall: the other signal.
    pub(super) fn switch_waterfall_signal(&mut self) {
        let next = match self.chart.waterfall {
            Some(Signal::Force) => Signal::Displacement,
            _ => Signal::Force,
        };
        self.chart.waterfall = Some(next);
        self.info(format!("waterfall of {}", signal_name(next)));
    }

    /// The spectrum of `signal` of the main curve's point at grid index `i`
    /// on the `dir` sweep, as its sweep captured it; `None` while it is
    /// not solved, or failed.
    pub fn spectrum_at(&self, dir: Direction, i: usize, signal: Signal) -> Option<&Spectrum> {
        let n = self.grid_len();
        Some(self.results.main.spectra_at(dir, i, n)?.get(signal))
    }

    /// The cursor's point on the chart's branch and its spectrum of
    /// `signal`: the waterfall's row there, and the spectrum panel's bars.
    pub fn cursor_spectrum(&self, signal: Signal) -> Option<(&SweepPoint, &Spectrum)> {
        let (dir, i, n) = (self.chart.branch, self.chart.cursor, self.grid_len());
        let point = self.results.main.at(dir, i, n)?;
        Some((point, self.spectrum_at(dir, i, signal)?))
    }

    /// The cursor's row read out: ω, branch, period or kind, and the
    /// strongest orders with their amplitudes (in SI where the chart is).
    pub fn waterfall_readout(&self) -> Option<String> {
        let signal = self.chart.waterfall?;
        let omega = self.cursor_omega();
        let head = format!("ω {omega:.3} {}", arrow(self.chart.branch));
        let Some((point, s)) = self.cursor_spectrum(signal) else {
            return Some(format!("{head}: not solved yet, or failed"));
        };
        let scale = self.amplitude_scale(signal);
        let mut strongest: Vec<(f64, f64)> = s
            .order
            .iter()
            .copied()
            .zip(s.amplitude.iter().copied())
            .collect();
        strongest.sort_by(|a, b| b.1.total_cmp(&a.1));
        let orders: Vec<String> = strongest
            .iter()
            .take(READOUT_ORDERS)
            .map(|&(o, a)| format!("{} {}", order_text(o), amplitude_text(a * scale.0)))
            .collect();
        Some(format!(
            "{head} {} {}{}: {}",
            kind_text(point),
            signal_name(signal),
            scale.1,
            orders.join(" · ")
        ))
    }

    /// The factor from the model's amplitude to the one shown, and its
    /// unit (" N", " µm", or none): SI where the chart is in SI.
    pub fn amplitude_scale(&self, signal: Signal) -> (f64, &'static str) {
        match (self.si_scales(), signal) {
            (Some(s), Signal::Force) => (s.newtons(1.0), " N"),
            (Some(s), Signal::Displacement) => (s.micrometres(1.0), " µm"),
            (None, _) => (1.0, ""),
        }
    }

    /// Every line of the shown signal on the chart's branch, in sweep
    /// order, as `hypoid waterfall` lists them.
    pub fn waterfall_lines(&self, signal: Signal) -> Vec<OrderLine> {
        let dir = self.chart.branch;
        let n = self.grid_len();
        let mut out = Vec::new();
        for (k, p) in self.results.main.get(dir).iter().enumerate() {
            let i = dir.grid_index(k, n).unwrap_or(k);
            if let Some(s) = self.spectrum_at(dir, i, signal) {
                out.extend(lines(p, s));
            }
        }
        out
    }

    /// `e` in the waterfall: its lines as `hypoid waterfall` writes them
    /// (SI columns where the chart is in SI), after the `#` lines.
    pub(super) fn export_waterfall(&mut self) {
        let Some(signal) = self.chart.waterfall else {
            return;
        };
        if self.is_solving() {
            return self
                .error("the sweeps are not done yet: e exports the waterfall once they are");
        }
        let lines = self.waterfall_lines(signal);
        if lines.is_empty() {
            return self.error("nothing to export: no point of this sweep was solved");
        }
        let mut meta = hypoid_core::export::Meta::new(
            &self.case.name,
            &self.case.preset.title,
            &self.setup.params,
            &self.setup.settings,
        );
        let dir = self.chart.branch;
        meta.extra = Some(serde_json::json!({
            "signal": signal_name(signal).to_lowercase(),
            "orders": TOP_ORDER,
            "direction": dir.name(),
        }));
        let units = self.si_scales();
        let text =
            meta.csv_lines() + &hypoid_core::export::waterfall_csv(&lines, signal, units.as_ref());
        let what = format!("{}-{}", signal_name(signal).to_lowercase(), dir.name());
        let file = crate::tui::files::export_waterfall(&self.out_dir, &self.case.name, &what, text);
        self.ask(
            file,
            format!("exported the {} waterfall lines to", lines.len()),
        );
    }
}

/// An order as the readout prints it: 1, 0.5, 0.031.
fn order_text(o: f64) -> String {
    crate::tui::rows::num((o * 1e3).round() / 1e3)
}

/// Three significant digits.
pub fn amplitude_text(a: f64) -> String {
    if a == 0.0 || !a.is_finite() {
        return format!("{a}");
    }
    let d = (2 - a.abs().log10().floor() as i32).clamp(0, 6) as usize;
    format!("{a:.d$}")
}

/// P2, chaotic, quasi-periodic…: what the point's spectrum spans.
pub fn kind_text(p: &SweepPoint) -> String {
    match (p.period, p.kind) {
        (Some(m), _) => format!("P{m}"),
        (None, Kind::Periodic) => "no period".into(),
        (None, k) => k.name().replace('_', "-"),
    }
}
