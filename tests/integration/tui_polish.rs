//! The explorer's rough edges (issue 18), on the chart: the x axis spans
//! the data with its labels on their values, pins keep their units,
//! background jobs show, the cursor hides no data, zoom says what it shows,
//! no two series share a style. At the suite's four sizes. The keys and the
//! rest are in `tui_polish_keys.rs`.

use crate::util::screen;
use crate::util::screen::last_message;
use hypoid::tui::app::{App, Continuation, Orbits, TraceState};
use hypoid::tui::keys::Action;
use hypoid::tui::rows::Row;
use hypoid::tui::theme::{SERIES, Theme};
use hypoid::worker::{Curve, Lane, Output, Report, Ticket};
use hypoid_core::{Direction, Impact, ParamId};
use ratatui::buffer::Buffer;
use ratatui::style::Color;
use screen::{point, render, text};

const SIZES: [(u16, u16); 4] = [(60, 18), (80, 24), (120, 40), (200, 60)];

fn rows(buf: &Buffer) -> Vec<Vec<String>> {
    (0..buf.area.height)
        .map(|y| {
            (0..buf.area.width)
                .map(|x| buf[(x, y)].symbol().to_string())
                .collect()
        })
        .collect()
}

/// Both sweeps of `curve` solved with F rms = `f(ω)`.
fn fill(app: &mut App, curve: Curve, f: impl Fn(f64) -> f64) {
    let grid = app.setup.settings.grid;
    let n = grid.len();
    for dir in [Direction::Up, Direction::Down] {
        for k in 0..n {
            let i = if dir == Direction::Up { k } else { n - 1 - k };
            let w = grid.omega(i);
            app.on_report(Report {
                ticket: app.ticket(Lane::Solve),
                output: Output::Point {
                    curve,
                    point: point(dir, k, w, f(w), Impact::None),
                    spectra: None,
                },
            });
        }
        app.on_report(Report {
            ticket: app.ticket(Lane::Solve),
            output: Output::Finished {
                curve,
                direction: dir,
                points: n,
                elapsed_ms: 1,
            },
        });
    }
}

/// The chart's label row and where the cursor's value is drawn, in columns
/// (continuous): the cursor is a column of one braille dot column, ⡇ (the
/// left dots: a quarter into the cell) or ⢸ (the right: three quarters).
fn cursor_and_labels(buf: &Buffer) -> (f64, String) {
    let r = rows(buf);
    let w = buf.area.width as usize;
    let mut best = (0, 0, 0.0);
    for x in 30..w {
        for (glyph, at) in [("⡇", 0.25), ("⢸", 0.75)] {
            let n = r.iter().filter(|row| row[x] == glyph).count();
            if n > best.0 {
                best = (n, x, at);
            }
        }
    }
    // the label row: below the axis line with the cursor's mark ┴ on it
    let axis = r
        .iter()
        .position(|row| row[best.1] == "┴")
        .expect("the cursor's mark");
    // (the chart's block only: between the last two borders)
    let row = r[axis + 1].concat();
    let labels = row.trim_end_matches('│').rsplit('│').next().unwrap();
    let left = row.chars().count() - row.trim_end_matches('│').chars().count();
    let from = row.chars().count() - left - labels.chars().count();
    (best.1 as f64 + best.2 - from as f64, labels.to_string())
}

#[test]
fn the_x_axis_spans_the_grid_and_its_labels_sit_within_half_a_column() {
    for (w, h) in SIZES {
        for target in [0.25, 0.5, 1.0, 1.5, 2.0] {
            let mut app = App::load("table1-heavy").unwrap();
            app.update(Action::Focus);
            let grid = app.setup.settings.grid;
            app.chart.cursor = ((target - grid.from) / grid.step).round() as usize;
            let buf = render(&app, &Theme::color(), w, h);
            // the data from the first grid point to the last, nothing more
            let (_, (lo, hi)) = app.hits.chart.get().unwrap();
            assert_eq!((lo, hi), (grid.from, grid.to), "{w}×{h}");
            let (at, labels) = cursor_and_labels(&buf);
            // the right end is labelled
            let last: f64 = labels.split_whitespace().last().unwrap().parse().unwrap();
            assert_eq!(last, grid.to, "{w}×{h}: {labels}");
            let texts = [format!("{target:.2}"), format!("{target:.1}")];
            let texts = texts.iter().filter(|t| t.parse::<f64>() == Ok(target));
            let Some((start, text)) = texts.into_iter().find_map(|t| {
                let i = labels.find(&format!(" {t}"))?;
                Some((labels[..=i].chars().count(), t))
            }) else {
                continue; // not a tick at this width
            };
            let centre = start as f64 + text.len() as f64 / 2.0;
            assert!(
                (centre - at).abs() <= 0.5,
                "{w}×{h}: {text} centred at {centre}, drawn at {at}\n{labels}"
            );
        }
    }
}

#[test]
fn a_pin_keeps_its_own_units_and_one_without_a_gear_says_so() {
    // fig03 has no gear section; automotive-heavy has one
    let mut app = App::load("automotive-heavy").unwrap();
    app.restart();
    fill(&mut app, Curve::Main, |_| 0.78);
    app.update(Action::Pin);
    app.load_preset("fig03");
    fill(&mut app, Curve::Main, |_| 0.5);
    app.update(Action::Pin);
    app.load_preset("automotive-light");
    fill(&mut app, Curve::Main, |_| 0.6);
    assert!(app.chart.si);
    let heavy = hypoid_core::Preset::load("automotive-heavy").unwrap().1;
    let heavy_n = 0.78 * heavy.gear.unwrap().scales().force;
    for (w, h) in SIZES {
        let screen = text(&render(&app, &Theme::color(), w, h));
        let readout = format!("1:{heavy_n:.0} N");
        if w >= 120 {
            assert!(screen.contains(&readout), "{w}×{h}: {readout}\n{screen}");
            assert!(screen.contains("2:model units only"), "{w}×{h}\n{screen}");
        }
    }
    // the list says which pin has no SI
    app.update(Action::PinList);
    let screen = text(&render(&app, &Theme::color(), 120, 40));
    assert!(
        screen.contains("no gear section: model units only"),
        "{screen}"
    );
    app.update(Action::Close);
    // in the model's units both are shown as pinned
    app.update(Action::Units);
    let screen = text(&render(&app, &Theme::color(), 120, 40));
    assert!(
        screen.contains("1:0.7800") && screen.contains("2:0.5000"),
        "{screen}"
    );
}

#[test]
fn every_background_job_shows_in_the_status_line_while_it_runs() {
    let status = |app: &App, w, h| {
        let r = rows(&render(app, &Theme::color(), w, h));
        r[h as usize - 2].concat()
    };
    let mut app = App::load("fig05d").unwrap();
    app.restart();
    fill(&mut app, Curve::Main, |_| 1.0);
    // (the trace the sweeps asked for is a job too; here it is done)
    assert_eq!(app.background()[0].what, "trace");
    app.results.trace = TraceState::Empty;
    assert!(!app.is_busy());
    app.update(Action::Continuation);
    assert!(status(&app, 200, 60).contains("branches 0s…"));
    app.update(Action::Orbits);
    assert!(status(&app, 200, 60).contains("orbits"));
    assert!(app.is_busy());
    let (_, changed) = app.on_report(Report {
        ticket: app.ticket(Lane::Solve),
        output: Output::Continuation {
            result: Ok(Vec::new()),
            elapsed_ms: 5,
        },
    });
    assert!(changed && !status(&app, 200, 60).contains("branches"));
    app.on_report(Report {
        ticket: app.ticket(Lane::Solve),
        output: Output::Strobe {
            result: Ok(Vec::new()),
        },
    });
    assert!(!matches!(app.results.orbits, Orbits::Pending) && !app.is_busy());
    app.update(Action::Orbits);
    // the map: its rows as they come, then the boundary curves
    while app.row() != Row::Param(ParamId::Rk) {
        app.update(Action::Down);
    }
    app.update(Action::Map);
    let v = app.results.map_view.as_ref().unwrap();
    let (n, generation) = (v.rows.len(), app.ticket(Lane::Map).generation);
    for (w, h) in SIZES {
        let s = status(&app, w, h);
        assert!(s.contains(&format!("map rows 0/{n}…")), "{w}×{h}: {s}");
    }
    app.on_report(Report {
        ticket: Ticket {
            lane: Lane::Map,
            generation,
        },
        output: Output::MapDone {
            coarse_ms: 1,
            done_ms: 2,
        },
    });
    assert!(status(&app, 120, 40).contains("fold/PD/grazing curves 0s…"));
    app.on_report(Report {
        ticket: Ticket {
            lane: Lane::Map,
            generation,
        },
        output: Output::MapBoundaries {
            result: Ok(Vec::new()),
        },
    });
    assert!(!status(&app, 120, 40).contains("curves"));
    assert!(app.background().is_empty());
    assert_eq!(
        app.results.continuation,
        Continuation::Ready {
            branches: Vec::new(),
            elapsed_ms: 5
        }
    );
}

#[test]
fn a_sharp_ltv_peak_at_the_cursor_is_drawn_over_it() {
    for (w, h) in SIZES {
        let mut app = App::load("fig12c").unwrap();
        app.chart.show_ltv = true;
        app.restart();
        fill(&mut app, Curve::Main, |w| 1.0 + 0.5 * w);
        // one point high at the cursor's ω: the LTV peak of Fig. 12(c)
        let at = app.cursor_omega();
        fill(&mut app, Curve::Ltv, |w| {
            if (w - at).abs() < 1e-9 { 10.0 } else { 1.0 }
        });
        let buf = render(&app, &Theme::color(), w, h);
        let top_of = |c: Color| {
            (0..h).find(|&y| {
                (0..w).any(|x| {
                    let cell = &buf[(x, y)];
                    cell.fg == c
                        && cell
                            .symbol()
                            .chars()
                            .all(|s| ('\u{2801}'..='\u{28ff}').contains(&s))
                })
            })
        };
        let ltv = top_of(Color::Yellow).expect("the LTV curve");
        // (both sweeps alike: the down one is drawn over the up one)
        let up = top_of(Color::LightMagenta).expect("the sweeps");
        assert!(
            ltv + 2 < up,
            "{w}×{h}: the peak's top at row {ltv}, the sweep's at {up}\n{}",
            text(&buf)
        );
    }
}

fn message_window(app: &App) -> (f64, f64) {
    let m = last_message(app);
    let nums: Vec<f64> = m
        .split(|c: char| !(c.is_ascii_digit() || c == '.'))
        .filter_map(|t| t.parse().ok())
        .collect();
    (nums[0], nums[1])
}

#[test]
fn zoom_and_pan_say_the_window_drawn_and_the_cursor_stays_in_it() {
    let mut app = App::load("fig03").unwrap();
    app.update(Action::Focus);
    let steps = [
        Action::ZoomIn,
        Action::PanRight,
        Action::ZoomIn,
        Action::PanRight,
        Action::PanRight,
        Action::PanRight,
        Action::PanRight,
        Action::PanLeft,
        Action::ZoomOut,
        Action::PanLeft,
    ];
    for (w, h) in SIZES {
        for a in steps {
            app.update(a);
            render(&app, &Theme::color(), w, h);
            let (_, (lo, hi)) = app.hits.chart.get().unwrap();
            let (a_lo, a_hi) = message_window(&app);
            assert!(
                (a_lo - lo).abs() < 5e-4 && (a_hi - hi).abs() < 5e-4,
                "{w}×{h} after {a:?}: said {a_lo} to {a_hi}, drawn {lo} to {hi}"
            );
            let c = app.cursor_omega();
            assert!(
                lo - 1e-9 <= c && c <= hi + 1e-9,
                "{a:?}: cursor {c} outside {lo}..{hi}"
            );
        }
        app.update(Action::ZoomReset);
    }
}

#[test]
fn no_two_series_share_a_style_in_any_theme() {
    let caps = hypoid::tui::term::Caps {
        unicode: true,
        colors256: true,
    };
    let ascii = |t: Theme| Theme::for_terminal(caps, true, t.mono);
    for theme in [
        Theme::color(),
        Theme::mono(),
        ascii(Theme::color()),
        ascii(Theme::mono()),
    ] {
        for (i, a) in SERIES.iter().enumerate() {
            for b in &SERIES[i + 1..] {
                // without colour the sign alone tells them apart
                let look = |s| (theme.sign(s), (!theme.mono).then(|| theme.series(s).fg));
                assert_ne!(look(*a), look(*b), "{a:?} and {b:?} (mono {})", theme.mono);
                if theme.mono {
                    assert_ne!(theme.stroke(*a, 4), theme.stroke(*b, 4), "{a:?} {b:?}");
                }
            }
        }
    }
    let app = screen::solved_app();
    let screen = text(&render(&app, &Theme::mono(), 120, 40));
    assert!(
        screen.contains("━up") && screen.contains("╌down"),
        "{screen}"
    );
    // ASCII spells the arrows and ± out: → is not the pan key >
    let screen = text(&render(&app, &ascii(Theme::color()), 120, 40));
    let hints = screen.lines().last().unwrap();
    assert!(hints.contains("-> l change"), "{hints}");
    assert!(screen.contains("-+/-d"), "{screen}");
    assert!(screen.is_ascii());
}
