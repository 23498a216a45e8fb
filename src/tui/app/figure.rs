//! `f`: the chart as an SVG figure, as `hypoid figure` draws it: the
//! response with the branches shown, the orbit diagram, or the map.

use super::App;
use crate::figure::{Kind, Panel, Response, render};
use crate::tui::files;
use hypoid_core::Direction;

impl App {
    pub(super) fn figure(&mut self) {
        let (what, drawn) = if let Some(v) = &self.map_view {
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
            let super::Orbits::Ready(dots) = &self.orbits else {
                return self.error("the orbit diagram is not done yet: f draws it once it is");
            };
            let fig = crate::figure::Orbits {
                title: format!(
                    "{}: orbit diagram",
                    crate::figure::short_title(&self.preset.title)
                ),
                dots: dots.clone(),
            };
            ("orbits".into(), render(Kind::Svg, (800, 560), &fig))
        } else {
            if self.main.is_empty() {
                return self.error("nothing to draw yet");
            }
            let panel = Panel {
                title: self.preset.title.clone(),
                up: self.main.get(Direction::Up).to_vec(),
                down: self.main.get(Direction::Down).to_vec(),
                branches: self.branches().to_vec(),
                metric: self.setup.metric,
                ltv: self.ltv.get(Direction::Up).to_vec(),
                units: self
                    .setup
                    .gear
                    .as_ref()
                    .filter(|_| self.si)
                    .map(|g| g.scales()),
            };
            let fig = Response {
                panels: vec![panel],
                cols: 1,
            };
            ("figure".into(), render(Kind::Svg, (800, 560), &fig))
        };
        match drawn {
            Ok(bytes) => {
                let file = files::export_figure(&self.out_dir, &self.preset_name, &what, bytes);
                self.ask(file, "drew");
            }
            Err(e) => self.error(e),
        }
    }
}
