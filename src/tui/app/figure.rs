//! `f`: the chart as an SVG figure, as `hypoid figure` draws it: the
//! response with the branches shown, the orbit diagram, the map, or the
//! basins.

use super::App;
use crate::figure::{Kind, Panel, Response, render};
use crate::tui::files;
use hypoid_core::Direction;

impl App {
    pub(super) fn figure(&mut self) {
        let (what, drawn) = if let Some(v) = &self.results.basins {
            // (never the response under it: the basins or nothing)
            let Some(b) = v.basins.as_ref().filter(|_| v.done) else {
                return self.error("the basins are not done yet: f draws them once they are");
            };
            let w = hypoid_core::short(b.omega);
            let title = format!(
                "{}: basins at ω {w}",
                crate::figure::short_title(&self.case.preset.title)
            );
            let size = (640 + crate::figure::basins::KEY, 560);
            let style = crate::figure::Style::default();
            (
                format!("basins-{w}"),
                crate::figure::basin_figure(Kind::Svg, size, &style, b, &title),
            )
        } else if let Some(v) = &self.results.map_view {
            let rows: Option<Vec<_>> = v
                .rows
                .iter()
                .map(|r| r.as_ref().map(|r| (r.up.clone(), r.down.clone())))
                .collect();
            let Some(rows) = rows else {
                return self.error("the map is not done yet: f draws it once it is");
            };
            let heat = crate::figure::Heat {
                map: v.map.clone(),
                rows,
            };
            (
                format!("map-{}", v.map.y.param.name()),
                render(Kind::Svg, (990, 560), &heat),
            )
        } else if self.orbits_shown() {
            let super::Orbits::Ready(dots) = &self.results.orbits else {
                return self.error("the orbit diagram is not done yet: f draws it once it is");
            };
            let fig = crate::figure::Orbits {
                title: format!(
                    "{}: orbit diagram",
                    crate::figure::short_title(&self.case.preset.title)
                ),
                dots: dots.clone(),
            };
            ("orbits".into(), render(Kind::Svg, (800, 560), &fig))
        } else {
            if self.results.main.is_empty() {
                return self.error("nothing to draw yet");
            }
            let panel = Panel {
                title: self.case.preset.title.clone(),
                up: self.results.main.get(Direction::Up).to_vec(),
                down: self.results.main.get(Direction::Down).to_vec(),
                branches: self.branches().to_vec(),
                metric: self.setup.metric,
                ltv: self.results.ltv.get(Direction::Up).to_vec(),
                units: self.si_scales(),
                down_start: self.setup.settings.down_start,
            };
            let fig = Response {
                panels: vec![panel],
                cols: 1,
            };
            ("figure".into(), render(Kind::Svg, (800, 560), &fig))
        };
        match drawn {
            Ok(bytes) => {
                let file = files::export_figure(&self.out_dir, &self.case.name, &what, bytes);
                self.ask(file, "drew");
            }
            Err(e) => self.error(e),
        }
    }
}
