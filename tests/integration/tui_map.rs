//! The explorer's map view: keys and jobs, what it draws where (at two
//! sizes, in colour and without), and the real worker filling it.

use crate::util::common;
use crate::util::screen::last_message;
use common::template;
use hypoid::tui::app::{App, Effect, Focus, MapRow, fill_order};
use hypoid::tui::keys::Action;
use hypoid::tui::rows::{MAP_ROWS, Row};
use hypoid::tui::theme::Theme;
use hypoid::tui::ui;
use hypoid::tui::ui::map::{Class, Tint, geometry};
use hypoid::worker::{Lane, MapJob, Output, Report, Ticket, Worker};
use hypoid_core::map::{Axis, Map, read_layout};
use hypoid_core::{Direction, Impact, ParamId, Status, SweepPoint};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;

fn select(app: &mut App, row: Row) {
    while app.row() != row {
        app.update(Action::Down);
    }
}

fn map_job(effects: &[Effect]) -> Option<&MapJob> {
    effects.iter().find_map(|e| match e {
        Effect::Map(j) => Some(j),
        _ => None,
    })
}

/// The synthetic class of row `r` at grid index `i`: double-sided impacts
/// in the upper right, single in a band, none elsewhere; the down sweep
/// differs (hysteresis) in a few columns; no period in one corner.
fn class(r: usize, i: usize, n: usize) -> (Impact, Option<u32>) {
    let impact = if r >= 20 && i > n / 2 {
        Impact::Double
    } else if i > n / 3 {
        Impact::Single
    } else {
        Impact::None
    };
    let period = if r < 4 && i > 4 * n / 5 {
        None
    } else {
        Some(1)
    };
    (impact, period)
}

fn row_of(r: usize, n: usize, grid: hypoid_core::Grid) -> MapRow {
    let pt = |dir: Direction, i: usize| {
        let (mut impact, period) = class(r, i, n);
        // the down sweep is on another branch in columns n/6 .. n/6 + 3
        if dir == Direction::Down && (n / 6..n / 6 + 3).contains(&i) {
            impact = Impact::Double;
        }
        SweepPoint {
            omega: grid.omega(i),
            direction: dir,
            impact,
            period,
            status: Status::Ok,
            ..template()
        }
    };
    MapRow {
        up: (0..n).map(|i| pt(Direction::Up, i)).collect(),
        down: (0..n).rev().map(|i| pt(Direction::Down, i)).collect(),
    }
}

/// table1-heavy with the rk map shown and every row solved synthetically.
pub(crate) fn mapped() -> App {
    let mut app = App::load("table1-heavy").unwrap();
    app.restart();
    select(&mut app, Row::Param(ParamId::Rk));
    let fx = app.update(Action::Map);
    let job = map_job(&fx).expect("M asks for the map").clone();
    let grid = app.setup.settings.grid;
    for &r in &job.order {
        let row = row_of(r, grid.len(), grid);
        let changed = app.on_report(Report {
            ticket: Ticket {
                lane: Lane::Map,
                generation: job.generation,
            },
            output: Output::MapRow {
                row: r,
                up: row.up,
                down: row.down,
            },
        });
        assert!(changed.1);
    }
    app
}

#[test]
fn m_maps_the_selected_parameter_coarse_rows_first_and_only_other_changes_resolve_it() {
    let mut app = App::load("table1-heavy").unwrap();
    app.restart();
    // not a parameter: refused with a hint
    select(&mut app, Row::Step);
    assert!(map_job(&app.update(Action::Map)).is_none());
    assert!(last_message(&app).contains("select a parameter"));
    select(&mut app, Row::Param(ParamId::Rk));
    let fx = app.update(Action::Map);
    let job = map_job(&fx).unwrap().clone();
    assert_eq!(job.map.y.param, ParamId::Rk);
    assert_eq!(job.map.y.len(), MAP_ROWS);
    // around rk = 1.24, within its valid range, both ends rows
    let y = job.map.y;
    assert!(y.from > 0.0 && y.from < 1.24 && y.to > 1.24, "{y:?}");
    assert!((y.value(MAP_ROWS - 1) - y.to).abs() < 1e-12);
    // the coarse pass first: every 8th row and the last, then the rest once
    assert_eq!(&job.order[..job.coarse], &[0, 8, 16, 24, 31]);
    let mut all = job.order.clone();
    all.sort_unstable();
    assert_eq!(all, (0..MAP_ROWS).collect::<Vec<_>>());
    // the y range rows are in the panel now
    assert!(app.edit.rows.contains(&Row::MapFrom) && app.edit.rows.contains(&Row::MapTo));
    // ↑ on the chart: rk becomes the next row's value; the response is
    // solved again, the map is not
    app.update(Action::Focus);
    assert_eq!(app.edit.focus, Focus::Chart);
    let before = app.map_cursor().unwrap();
    let fx = app.update(Action::Up);
    assert!(matches!(fx.first(), Some(Effect::Sweep(_))));
    assert!(map_job(&fx).is_none());
    assert_eq!(app.map_cursor(), Some(before + 1));
    assert_eq!(app.setup.params.rk, y.value(before + 1));
    // another parameter: a new map, and the old one's rows are dropped
    app.update(Action::Focus);
    select(&mut app, Row::Param(ParamId::Zeta));
    let fx = app.update(Action::Right);
    let next = map_job(&fx).expect("ζ changes the map").clone();
    assert!(next.generation > job.generation);
    let stale = app.on_report(Report {
        ticket: Ticket {
            lane: Lane::Map,
            generation: job.generation,
        },
        output: Output::MapRow {
            row: 0,
            up: Vec::new(),
            down: Vec::new(),
        },
    });
    assert!(!stale.1);
    // the range: a new map of the new range
    select(&mut app, Row::MapTo);
    let fx = app.update(Action::Left);
    let ranged = map_job(&fx).expect("a new range is a new map");
    assert!((ranged.map.y.to - (y.to - 0.05)).abs() < 1e-9);
    // M again: the response chart, the panel as it was
    assert!(map_job(&app.update(Action::Map)).is_none());
    assert!(!app.map_shown() && !app.edit.rows.contains(&Row::MapFrom));
}

#[test]
fn e_in_map_view_writes_the_map_csv_hypoid_map_writes() {
    let mut app = App::load("table1-heavy").unwrap();
    app.restart();
    let dir = std::env::temp_dir().join(format!("hypoid-tui-map-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    app.out_dir = dir.clone();
    select(&mut app, Row::Param(ParamId::Rk));
    app.update(Action::Map);
    app.update(Action::Export);
    assert!(
        app.messages.last.as_ref().unwrap().error,
        "not done yet: refused"
    );
    let mut app = mapped();
    app.out_dir = dir.clone();
    app.update(Action::Export);
    app.update(Action::Confirm);
    let msg = app.messages.last.clone().unwrap();
    assert!(!msg.error, "{}", msg.text);
    let path = dir.join("table1-heavy-map-rk.csv");
    assert!(
        msg.text.contains(&path.display().to_string()),
        "{}",
        msg.text
    );
    let l = read_layout(std::fs::read(&path).unwrap().as_slice()).unwrap();
    assert_eq!(l.rows.len(), MAP_ROWS);
    assert_eq!(l.axis.param, ParamId::Rk);
    assert!(l.partial.is_none());
    std::fs::remove_dir_all(&dir).unwrap();
}

fn render(app: &App, theme: &Theme, w: u16, h: u16) -> Buffer {
    let mut t = Terminal::new(TestBackend::new(w, h)).unwrap();
    t.draw(|f| ui::draw(f, app, theme)).unwrap();
    t.backend().buffer().clone()
}

/// The map block's inside, found by its title.
fn map_inner(buf: &Buffer) -> Rect {
    let a = buf.area;
    for y in 0..a.height {
        let line: String = (0..a.width).map(|x| buf[(x, y)].symbol()).collect();
        if let Some(at) = line.find(" rk×ω map") {
            let x0 = line[..at].chars().count() as u16 - 1;
            let x1 = (x0 + 1..a.width)
                .find(|&x| buf[(x, y)].symbol() == "┐")
                .unwrap();
            let y1 = (y + 1..a.height)
                .find(|&r| buf[(x0, r)].symbol() == "└")
                .unwrap();
            return Rect::new(x0 + 1, y + 1, x1 - x0 - 1, y1 - y - 1);
        }
    }
    panic!("no map drawn");
}

#[test]
fn every_cell_shows_the_class_of_the_data_it_maps_to_at_two_sizes_with_and_without_colour() {
    let app = mapped();
    let view = app.results.map_view.as_ref().unwrap();
    let grid = app.setup.settings.grid;
    let n = grid.len();
    for (w, h) in [(80, 24), (160, 48)] {
        for theme in [Theme::color(), Theme::mono()] {
            let buf = render(&app, &theme, w, h);
            let inner = map_inner(&buf);
            let geo = geometry(inner, view, theme.mono);
            let (mut checked, mut hyst) = (0, 0);
            for cx in 0..geo.plot.width {
                let i = ((geo.omega_at(cx) - grid.from) / grid.step).round() as usize;
                for cy in 0..geo.plot.height {
                    let cell = &buf[(geo.plot.x + cx, geo.plot.y + cy)];
                    let sym = cell.symbol().chars().next().unwrap();
                    if "─│┼●◆•".contains(sym) {
                        continue; // crosshair, boundary curves
                    }
                    let r = view.map.y.nearest_row(geo.y_at_sub(cy * geo.sub));
                    let (impact, period) = class(r, i.min(n - 1), n);
                    let want = match period {
                        None => Class::NoPeriod,
                        Some(_) => Class::Impact(impact),
                    };
                    let h_here = (n / 6..n / 6 + 3).contains(&i);
                    if theme.mono {
                        assert_eq!(sym, want.glyph(h_here), "{w}×{h} at ({cx}, {cy})");
                    } else if h_here || sym == '×' {
                        assert_eq!(sym, '×', "{w}×{h} at ({cx}, {cy})");
                        assert_eq!(cell.bg, want.color(true));
                    } else {
                        assert_eq!(sym, '▀', "{w}×{h} at ({cx}, {cy})");
                        assert_eq!(cell.fg, want.color(true), "{w}×{h} at ({cx}, {cy})");
                        let r2 = view.map.y.nearest_row(geo.y_at_sub(cy * 2 + 1));
                        let (i2, p2) = class(r2, i.min(n - 1), n);
                        let below = p2.map_or(Class::NoPeriod, |_| Class::Impact(i2));
                        assert_eq!(cell.bg, below.color(true), "{w}×{h} at ({cx}, {cy})");
                    }
                    hyst += usize::from(h_here);
                    checked += 1;
                }
            }
            assert!(checked > geo.plot.width as usize * geo.plot.height as usize * 3 / 4);
            assert!(hyst > 0, "the hysteresis columns are drawn");
            // the tick labels sit at the rows and columns of their values
            let bottom = geo.plot.y + geo.plot.height;
            let line: String = (geo.plot.x..geo.plot.x + geo.plot.width)
                .map(|x| buf[(x, bottom)].symbol().to_string())
                .collect();
            let mut labels = 0;
            for (at, word) in words(&line) {
                let v: f64 = word.parse().unwrap();
                let centre = at + (word.len() as u16 - 1) / 2;
                assert_eq!(centre, geo.column(v), "ω label {word} at {w}×{h}");
                labels += 1;
            }
            assert!(labels >= 2, "{line}");
            for cy in 0..geo.plot.height {
                let text: String = (inner.x..geo.plot.x)
                    .map(|x| buf[(x, geo.plot.y + cy)].symbol().to_string())
                    .collect();
                if let Ok(v) = text.trim().parse::<f64>() {
                    assert_eq!(cy, geo.row(v), "y label {v} at {w}×{h}");
                }
            }
            if theme.mono {
                let all: String = buf
                    .content
                    .iter()
                    .map(ratatui::buffer::Cell::symbol)
                    .collect();
                assert!(all.contains("CAPS :=up≠down"), "legend");
                assert!(
                    buf.content
                        .iter()
                        .all(|c| c.fg == ratatui::style::Color::Reset)
                );
            }
        }
    }
}

/// The words of a line and their starting columns.
fn words(line: &str) -> Vec<(u16, &str)> {
    let mut out = Vec::new();
    let mut start = None;
    let chars: Vec<(usize, char)> = line.char_indices().collect();
    for (k, &(b, c)) in chars.iter().enumerate() {
        match (c == ' ', start) {
            (false, None) => start = Some((k, b)),
            (true, Some((k0, b0))) => {
                out.push((k0 as u16, &line[b0..b]));
                start = None;
            }
            _ => {}
        }
    }
    if let Some((k0, b0)) = start {
        out.push((k0 as u16, &line[b0..]));
    }
    out
}

#[test]
fn the_worker_fills_the_map_in_the_order_asked_with_the_rows_of_the_core() {
    let (order, coarse) = fill_order(4);
    let preset = hypoid_core::Preset::load("fig03").unwrap().1;
    let map = Map {
        title: "t".into(),
        params: preset.params.clone(),
        settings: hypoid_core::SweepSettings {
            grid: hypoid_core::Grid {
                from: 0.6,
                to: 1.0,
                step: 0.1,
            },
            ..Default::default()
        },
        y: Axis::parse("rk=0.5:2:0.5").unwrap(),
        units: None,
    };
    let worker = Worker::spawn();
    worker.submit(MapJob {
        generation: 7,
        map: map.clone(),
        order: order.clone(),
        coarse,
    });
    let mut rows = Vec::new();
    let mut done = false;
    loop {
        match worker
            .reports()
            .recv_timeout(std::time::Duration::from_secs(60))
        {
            Ok(Report {
                ticket:
                    Ticket {
                        lane: Lane::Map,
                        generation: 7,
                    },
                output: Output::MapRow { row, up, down },
            }) => {
                // the second path: the core's own sweep of that row
                assert_eq!(Some(up), map.solve(row, Direction::Up, &|| false));
                assert_eq!(Some(down), map.solve(row, Direction::Down, &|| false));
                rows.push(row);
            }
            Ok(Report {
                ticket:
                    Ticket {
                        lane: Lane::Map,
                        generation: 7,
                    },
                output: Output::MapDone { .. },
            }) => done = true,
            Ok(Report {
                ticket:
                    Ticket {
                        lane: Lane::Map,
                        generation: 7,
                    },
                output: Output::MapBoundaries { result },
            }) => {
                assert!(result.is_ok(), "{result:?}");
                break;
            }
            Ok(_) => {}
            Err(e) => panic!("no report: {e}"),
        }
    }
    assert!(done);
    assert_eq!(rows, order);
}

/// A large panel gets a map of as many rows as it shows half-block cells
/// (within 32 and 128), so every cell is a row of its own; a small one the
/// 32 rows at least.
#[test]
fn a_large_panel_gets_as_many_rows_as_it_has_half_cells() {
    for (w, h) in [(80, 24), (200, 60)] {
        let mut app = App::load("table1-heavy").unwrap();
        app.restart();
        let mut t = Terminal::new(TestBackend::new(w, h)).unwrap();
        t.draw(|f| ui::draw(f, &app, &Theme::color())).unwrap();
        let (plot, _) = app.hits.chart.get().expect("the chart was drawn");
        select(&mut app, Row::Param(ParamId::Rk));
        let job = map_job(&app.update(Action::Map)).unwrap().clone();
        let want = (2 * plot.height as usize).clamp(MAP_ROWS, 128);
        assert_eq!(job.map.y.len(), want, "{w}×{h}");
        assert_eq!(job.order.len(), want, "every row solved once");
        if h == 60 {
            assert!(want > MAP_ROWS, "{w}×{h}: {want}");
        }
        // the range's ends stay rows, and a restore keeps the row count
        assert!((job.map.y.value(want - 1) - job.map.y.to).abs() < 1e-12);
        select(&mut app, Row::MapFrom);
        app.update(Action::Right);
        app.update(Action::Restore);
        assert_eq!(app.setup.map.unwrap().rows, want);
    }
}
