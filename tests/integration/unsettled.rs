//! Unsettled points (transients over their budget) read as no steady
//! state: no up ≠ down reading uses them, the explorer's chart marks them
//! with a hollow ring and the figures with an open circle, each legend
//! naming it.

use crate::util::common::template;
use crate::util::screen::{deliver, point, render, text};
use hypoid::figure::{Kind as Format, Panel, Response, render as paint};
use hypoid::tui::app::App;
use hypoid::tui::theme::Theme;
use hypoid_core::map::differ;
use hypoid_core::{Direction, Impact, Kind, Metric, SweepPoint};

fn unsettled(p: SweepPoint) -> SweepPoint {
    SweepPoint {
        kind: Kind::Unsettled,
        ..p
    }
}

#[test]
fn an_unsettled_pair_has_no_hysteresis_where_its_values_gave_one() {
    let up = SweepPoint {
        direction: Direction::Up,
        ..template()
    };
    let down = SweepPoint {
        direction: Direction::Down,
        metrics: hypoid_core::Metrics {
            f_rms: 2.0 * up.metrics.f_rms,
            ..up.metrics
        },
        ..template()
    };
    assert_eq!(up.kind, Kind::Periodic, "the template is a periodic orbit");
    assert_eq!(differ(&up, &down), Some(true));
    assert_eq!(differ(&unsettled(up), &unsettled(down)), None);
    assert_eq!(differ(&unsettled(up), &down), None);
    assert_eq!(differ(&up, &unsettled(down)), None);
}

/// A sweep of `n` points on ω 0.5..1.5, point `k` of it unsettled if asked.
fn sweep(dir: Direction, n: usize, odd: Option<usize>) -> Vec<SweepPoint> {
    (0..n)
        .map(|i| {
            let w = 0.5 + i as f64 / (n - 1) as f64;
            let p = point(dir, i, w, 1.0 + w, Impact::Single);
            if Some(i) == odd { unsettled(p) } else { p }
        })
        .collect()
}

/// Open circles of radius `r` (fill none) in the SVG, and its texts.
fn rings(svg: &str, r: &str) -> (usize, String) {
    let doc = roxmltree::Document::parse(svg).unwrap();
    let circles = doc
        .descendants()
        .filter(|n| n.has_tag_name("circle"))
        .filter(|n| n.attribute("r") == Some(r) && n.attribute("fill") == Some("none"))
        .count();
    let texts: String = doc
        .descendants()
        .filter_map(|n| n.text())
        .collect::<Vec<_>>()
        .join("|");
    (circles, texts)
}

fn figure(odd: Option<usize>) -> String {
    let panel = Panel {
        title: "t".into(),
        up: sweep(Direction::Up, 11, odd),
        down: sweep(Direction::Down, 11, None),
        branches: Vec::new(),
        metric: Metric::FRms,
        ltv: Vec::new(),
        units: None,
        down_start: hypoid_core::DownStart::Rest,
    };
    let r = Response {
        panels: vec![panel],
        cols: 1,
    };
    String::from_utf8(paint(Format::Svg, (640, 480), &r).unwrap()).unwrap()
}

#[test]
fn a_figure_rings_an_unsettled_point_and_its_legend_says_so() {
    // the ring is 4.5 px (r = 5 in the SVG); the impact circles are 2
    let (none, texts) = rings(&figure(None), "5");
    assert_eq!(none, 0);
    assert!(!texts.contains("unsettled"), "{texts}");
    let (one, texts) = rings(&figure(Some(4)), "5");
    // the point's ring and the legend's swatch
    assert_eq!(one, 2);
    assert!(texts.contains("unsettled (transient)"), "{texts}");
}

/// The explorer with both sweeps solved synthetically, the up sweep's
/// point at grid index `odd` unsettled.
fn explorer(odd: usize) -> (App, f64) {
    let mut app = App::load("table1-heavy").unwrap();
    app.restart();
    let grid = app.setup.settings.grid;
    let n = grid.len();
    for dir in [Direction::Up, Direction::Down] {
        for k in 0..n {
            let i = if dir == Direction::Up { k } else { n - 1 - k };
            let w = grid.omega(i);
            let p = point(dir, k, w, 1.0 + (w - grid.from), Impact::None);
            let p = if dir == Direction::Up && i == odd {
                unsettled(p)
            } else {
                p
            };
            deliver(&mut app, [p]);
        }
    }
    (app, grid.omega(odd))
}

#[test]
fn the_explorer_draws_an_unsettled_point_hollow_at_its_omega() {
    let (app, w) = explorer(100);
    let buf = render(&app, &Theme::color(), 80, 24);
    let screen = text(&buf);
    let (r, (lo, hi)) = app.hits.chart.get().expect("a chart was drawn");
    let col = f64::from(r.x) + (w - lo) / (hi - lo) * f64::from(r.width - 1);
    let marks: Vec<(u16, u16)> = (r.top()..r.bottom())
        .flat_map(|y| (r.left()..r.right()).map(move |x| (x, y)))
        .filter(|&(x, y)| buf[(x, y)].symbol() == "◌")
        // (not the legend box's own sign)
        .filter(|&(_, y)| {
            !screen
                .lines()
                .nth(usize::from(y))
                .unwrap()
                .contains("unsettled")
        })
        .collect();
    assert_eq!(marks.len(), 1, "{screen}");
    assert!(
        (f64::from(marks[0].0) - col).abs() <= 1.0,
        "{marks:?} against {col}\n{screen}"
    );
    assert!(screen.contains("unsettled (transient)"), "{screen}");
    // the readout at that ω says so too
    let (mut app, _) = explorer(100);
    app.chart.cursor = 100;
    let screen = text(&render(&app, &Theme::color(), 80, 24));
    let readout = screen.lines().find(|l| l.contains("↑")).unwrap();
    assert!(readout.contains('◌'), "{readout}\n{screen}");
}

#[test]
fn without_unsettled_points_the_explorer_draws_no_hollow_mark() {
    let (app, _) = explorer(usize::MAX);
    let screen = text(&render(&app, &Theme::color(), 80, 24));
    assert!(
        !screen.contains('◌') && !screen.contains("unsettled"),
        "{screen}"
    );
}
