//! How the response chart's axes read: the model's units, or SI.

use super::super::app::{App, Pin};
use hypoid_core::Metric;
use hypoid_core::units::Scales;

/// How the chart's axes read: the model's units, or SI (`u`, with a gear
/// section): ω as pinion rpm, forces in N, displacements in µm. Linear, so
/// the data are scaled and the ticks fall on round SI values.
pub struct View {
    pub sx: f64,
    pub sy: f64,
    pub x_name: &'static str,
    pub y_unit: String,
}

impl View {
    pub fn of(app: &App, metric: Metric) -> View {
        View::new(app.si_scales(), metric)
    }

    /// The view of pin `pin` beside the chart's `main` one: in SI by the
    /// pin's own gear, so that its N are its case's; `None` where the chart
    /// is in SI and the pin's case had no gear section.
    pub fn of_pin(main: &View, pin: &Pin, metric: Metric) -> Option<View> {
        match (main.is_si(), pin.scales) {
            (false, _) => Some(View::new(None, metric)),
            (true, Some(s)) => Some(View::new(Some(s), metric)),
            (true, None) => None,
        }
    }

    /// In SI by `scales`, else in the model's units.
    pub fn new(scales: Option<Scales>, metric: Metric) -> View {
        match scales {
            Some(s) => View {
                sx: s.pinion_rpm(1.0),
                sy: if metric.is_force() {
                    s.force
                } else {
                    s.length * 1e6
                },
                x_name: "rpm",
                y_unit: if metric.is_force() { "N" } else { "µm" }.into(),
            },
            None => View {
                sx: 1.0,
                sy: 1.0,
                x_name: "ω",
                y_unit: metric.unit().into(),
            },
        }
    }

    pub fn is_si(&self) -> bool {
        self.x_name == "rpm"
    }

    pub fn scale(&self, pts: &mut [(f64, f64)]) {
        for p in pts {
            (p.0, p.1) = (p.0 * self.sx, p.1 * self.sy);
        }
    }

    pub fn x_text(&self, omega: f64) -> String {
        if self.sx == 1.0 {
            format!("ω {omega:.3}")
        } else {
            format!("{:.0} rpm", omega * self.sx)
        }
    }

    pub fn y_text(&self, v: f64) -> String {
        if self.sy == 1.0 {
            return format!("{v:.4}");
        }
        // four significant digits: 8135 N, 12.35 µm
        let v = v * self.sy;
        let d = match v.abs() {
            a if a >= 1000.0 => 0,
            a if a >= 100.0 => 1,
            a if a >= 10.0 => 2,
            _ => 3,
        };
        format!("{v:.d$} {}", self.y_unit)
    }
}
