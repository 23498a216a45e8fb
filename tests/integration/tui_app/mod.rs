//! App state transitions driven by key events: no terminal, no threads.

use crate::util::common;
use crate::util::screen::last_message;
mod files;
mod input;
mod through;
use common::template;
use hypoid::tui::app::{App, Effect, Focus, TraceState};
use hypoid::tui::keys::Mode;
use hypoid::tui::rows::Row;
use hypoid::worker::{Curve, Failure, Lane, Output, Report, Ticket};
use hypoid_core::names::Named;
use hypoid_core::{Direction, Impact, Metrics, Status, SweepPoint};
use hypoid_core::{Metric, ParamId};
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

pub(super) fn press(app: &mut App, code: KeyCode) -> Vec<Effect> {
    app.on_key(&KeyEvent::new(code, KeyModifiers::NONE))
}

fn typed(app: &mut App, text: &str) {
    for c in text.chars() {
        press(app, KeyCode::Char(c));
    }
}

fn app() -> App {
    let mut app = App::load("table1-heavy").unwrap();
    let first = app.restart();
    assert!(matches!(first.as_slice(), [Effect::Sweep(_)]));
    app
}

pub(super) fn select(app: &mut App, row: Row) {
    while app.row() != row {
        press(app, KeyCode::Down);
    }
}

fn point(dir: Direction, index: usize, omega: f64) -> SweepPoint {
    SweepPoint {
        index,
        omega,
        direction: dir,
        metrics: Metrics {
            f_rms: omega,
            ..Metrics::NAN
        },
        impact: Impact::Single,
        status: Status::Ok,
        ..template()
    }
}

#[test]
fn right_on_rk_raises_it_by_the_step_marks_it_changed_and_starts_a_new_generation() {
    let mut app = app();
    let generation = app.ticket(Lane::Solve).generation;
    select(&mut app, Row::Param(ParamId::Rk));
    assert!(!app.is_modified());
    let effects = press(&mut app, KeyCode::Right);
    assert!(
        (app.setup.params.rk - 1.25).abs() < 1e-12,
        "{}",
        app.setup.params.rk
    );
    assert!(Row::Param(ParamId::Rk).changed(&app.setup, &app.case.original));
    assert!(app.is_modified());
    assert_eq!(app.ticket(Lane::Solve).generation, generation + 1);
    match effects.as_slice() {
        [Effect::Sweep(job)] => {
            assert_eq!(job.generation, app.ticket(Lane::Solve).generation);
            assert_eq!(job.curves.len(), 1);
            assert_eq!(job.curves[0].0, Curve::Main);
            assert!((job.curves[0].1.rk - 1.25).abs() < 1e-12);
        }
        other => panic!("expected one sweep job, got {other:?}"),
    }
    // h (vim key) takes it back down
    press(&mut app, KeyCode::Char('h'));
    assert!((app.setup.params.rk - 1.24).abs() < 1e-12);
    assert!(!app.is_modified());
}

#[test]
fn enter_with_bad_text_keeps_the_old_value_and_says_why() {
    let mut app = app();
    select(&mut app, Row::Param(ParamId::Rk));
    let generation = app.ticket(Lane::Solve).generation;
    press(&mut app, KeyCode::Enter);
    // a letter is refused as it is typed
    typed(&mut app, "x");
    let msg = app.messages.last.clone().expect("an error message");
    assert!(msg.error && msg.text.contains("takes a number"), "{msg:?}");
    assert_eq!(
        app.edit.editor.as_ref().unwrap().text,
        "1.24",
        "nothing typed"
    );
    typed(&mut app, "1.2.3");
    let effects = press(&mut app, KeyCode::Enter);
    assert!(effects.is_empty());
    assert_eq!(app.setup.params.rk, 1.24);
    assert_eq!(app.ticket(Lane::Solve).generation, generation);
    let msg = app.messages.last.clone().expect("an error message");
    assert!(msg.error && msg.text.contains("not a number"), "{msg:?}");
    // a number the model refuses: rk must be > 0
    for _ in 0..5 {
        press(&mut app, KeyCode::Backspace);
    }
    typed(&mut app, "-2");
    press(&mut app, KeyCode::Enter);
    assert_eq!(app.setup.params.rk, 1.24);
    assert!(last_message(&app).contains("rk"));
    press(&mut app, KeyCode::Esc);
    assert!(app.edit.editor.is_none());
    // and a good one is taken, in units of π for an angle
    select(&mut app, Row::Param(ParamId::PhiK2));
    press(&mut app, KeyCode::Enter);
    typed(&mut app, "0.25π");
    let effects = press(&mut app, KeyCode::Enter);
    assert_eq!(app.setup.params.phi_k2, 0.25);
    assert_eq!(effects.len(), 1);
}

#[test]
fn r_restores_the_preset_value() {
    let mut app = app();
    select(&mut app, Row::Param(ParamId::Zeta));
    press(&mut app, KeyCode::Right);
    press(&mut app, KeyCode::Right);
    assert!((app.setup.params.zeta - 0.07).abs() < 1e-12);
    let effects = press(&mut app, KeyCode::Char('r'));
    assert_eq!(app.setup.params.zeta, 0.05);
    assert!(!app.is_modified());
    assert_eq!(effects.len(), 1, "restoring resweeps");
}

#[test]
fn brackets_change_the_step() {
    let mut app = app();
    select(&mut app, Row::Param(ParamId::Tp));
    assert_eq!(app.step(), 0.1);
    press(&mut app, KeyCode::Char(']'));
    assert_eq!(app.step(), 1.0);
    press(&mut app, KeyCode::Right);
    assert!((app.setup.params.tp - 3.01).abs() < 1e-12);
    press(&mut app, KeyCode::Char('['));
    press(&mut app, KeyCode::Char('['));
    assert_eq!(app.step(), 0.01);
    press(&mut app, KeyCode::Left);
    assert!((app.setup.params.tp - 3.0).abs() < 1e-12);
}

#[test]
fn an_invalid_step_is_refused_and_the_old_value_stays() {
    let mut app = app();
    select(&mut app, Row::Param(ParamId::K1a));
    press(&mut app, KeyCode::Char(']'));
    press(&mut app, KeyCode::Char(']'));
    // 0.05 + 1 breaks |k1a| < 1
    let effects = press(&mut app, KeyCode::Right);
    assert!(effects.is_empty());
    assert_eq!(app.setup.params.k1a, 0.05);
    assert!(app.messages.last.as_ref().unwrap().error);
}

#[test]
fn the_plotted_metric_changes_without_a_new_sweep() {
    let mut app = app();
    let generation = app.ticket(Lane::Solve).generation;
    select(&mut app, Row::Metric);
    let effects = press(&mut app, KeyCode::Right);
    assert!(effects.is_empty());
    assert_eq!(app.ticket(Lane::Solve).generation, generation);
    assert_eq!(app.setup.metric, Metric::FMean);
}

#[test]
fn picking_a_preset_loads_it_and_starts_its_sweep_with_the_ltv_curve() {
    let mut app = app();
    press(&mut app, KeyCode::Char('p'));
    let picker = app.picker().expect("picker open");
    assert!(picker.entries.len() >= 49);
    assert!(picker.entries.iter().all(|e| e.title.is_ok()));
    while app.picker().unwrap().entries[app.picker().unwrap().selected].name != "fig12d" {
        press(&mut app, KeyCode::Char('j'));
    }
    let generation = app.ticket(Lane::Solve).generation;
    let effects = press(&mut app, KeyCode::Enter);
    assert!(app.picker().is_none());
    assert_eq!(app.case.name, "fig12d");
    assert!(app.chart.show_ltv, "fig12d compares with LTV");
    assert_eq!(app.ticket(Lane::Solve).generation, generation + 1);
    match effects.as_slice() {
        [Effect::Sweep(job)] => {
            let curves: Vec<_> = job.curves.iter().map(|c| c.0).collect();
            assert_eq!(curves, [Curve::Main, Curve::Ltv]);
            assert_eq!(job.curves[1].1.model.name(), "ltv");
        }
        other => panic!("{other:?}"),
    }
    // L hides it again; the main curve is still running, so it is resubmitted alone
    let effects = press(&mut app, KeyCode::Char('L'));
    assert!(!app.chart.show_ltv);
    match effects.as_slice() {
        [Effect::Sweep(job)] => assert_eq!(job.curves.len(), 1),
        other => panic!("{other:?}"),
    }
}

#[test]
fn stale_points_are_dropped_and_current_ones_kept() {
    let mut app = app();
    let old = app.ticket(Lane::Solve).generation;
    select(&mut app, Row::Param(ParamId::Eta));
    press(&mut app, KeyCode::Right);
    let (_, changed) = app.on_report(Report {
        ticket: Ticket {
            lane: Lane::Solve,
            generation: old,
        },
        output: Output::Point {
            curve: Curve::Main,
            point: point(Direction::Up, 0, 0.2),
            spectra: None,
        },
    });
    assert!(!changed);
    assert!(app.results.main.is_empty());
    let (_, changed) = app.on_report(Report {
        ticket: app.ticket(Lane::Solve),
        output: Output::Point {
            curve: Curve::Main,
            point: point(Direction::Up, 0, 0.2),
            spectra: None,
        },
    });
    assert!(changed);
    assert_eq!(app.results.main.up.len(), 1);
    assert_eq!(app.progress(Curve::Main, Direction::Up).done, 1);
}

#[test]
fn the_cursor_moves_in_chart_focus_and_asks_for_a_trace_on_its_branch() {
    let mut app = app();
    press(&mut app, KeyCode::Tab);
    assert_eq!(app.edit.focus, Focus::Chart);
    let start = app.chart.cursor;
    let omega = app.setup.settings.grid.omega(start + 1);
    // the point one to the right arrives: nothing to trace yet at the cursor
    for i in 0..=start + 1 {
        let w = app.setup.settings.grid.omega(i);
        let (effects, _) = app.on_report(Report {
            ticket: app.ticket(Lane::Solve),
            output: Output::Point {
                curve: Curve::Main,
                point: point(Direction::Up, i, w),
                spectra: None,
            },
        });
        // the trace is asked for once, when the cursor's point arrives
        assert_eq!(effects.len(), usize::from(i == start), "i = {i}");
    }
    let effects = press(&mut app, KeyCode::Right);
    assert_eq!(app.chart.cursor, start + 1);
    match effects.as_slice() {
        [Effect::Trace(job)] => {
            assert_eq!(job.omega, omega);
            assert_eq!(job.direction, Direction::Up);
            assert_eq!(job.generation, app.ticket(Lane::Trace).generation);
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(app.results.trace, TraceState::Pending { .. }));
    // in chart focus ← / → no longer change parameters
    assert!(!app.is_modified());
}

#[test]
fn help_opens_and_closes_and_q_quits() {
    let mut app = app();
    press(&mut app, KeyCode::Char('?'));
    assert_eq!(app.mode(), Mode::Help);
    // keys other than the close keys do nothing while help is open
    press(&mut app, KeyCode::Right);
    assert!(!app.is_modified());
    press(&mut app, KeyCode::Esc);
    assert_eq!(app.mode(), Mode::Normal);
    assert!(!app.quit);
    app.on_key(&KeyEvent::new(KeyCode::Char('c'), KeyModifiers::CONTROL));
    assert!(app.quit);
}

#[test]
fn a_parameter_the_model_ignores_changes_without_a_new_sweep() {
    let mut app = app();
    select(&mut app, Row::Model);
    // full → asymmetry_only → backlash_only, which ignores rk
    press(&mut app, KeyCode::Right);
    press(&mut app, KeyCode::Right);
    assert_eq!(app.setup.params.model.name(), "backlash_only");
    select(&mut app, Row::Param(ParamId::Rk));
    assert!(Row::Param(ParamId::Rk).ignored(&app.setup));
    let generation = app.ticket(Lane::Solve).generation;
    let effects = press(&mut app, KeyCode::Right);
    assert!((app.setup.params.rk - 1.25).abs() < 1e-12);
    assert!(effects.is_empty(), "{effects:?}");
    assert_eq!(app.ticket(Lane::Solve).generation, generation);
    let msg = app.messages.last.as_ref().unwrap();
    assert!(msg.text.contains("ignores"), "{}", msg.text);
    // a parameter it reads still re-solves
    select(&mut app, Row::Param(ParamId::Zeta));
    assert!(!Row::Param(ParamId::Zeta).ignored(&app.setup));
    assert!(matches!(
        press(&mut app, KeyCode::Right).as_slice(),
        [Effect::Sweep(_)]
    ));
}

#[test]
fn c_continues_every_branch_and_keeps_it_current() {
    let mut app = app();
    let effects = press(&mut app, KeyCode::Char('C'));
    let job = match effects.as_slice() {
        [Effect::Continuation(job)] => job.clone(),
        other => panic!("expected a continuation job, got {other:?}"),
    };
    assert_eq!(job.generation, app.ticket(Lane::Solve).generation);
    // a change re-sweeps and re-continues, in one generation
    select(&mut app, Row::Param(ParamId::Zeta));
    let effects = press(&mut app, KeyCode::Right);
    assert!(matches!(
        effects.as_slice(),
        [Effect::Sweep(s), Effect::Continuation(c)] if s.generation == c.generation
    ));
    // an old result is dropped, the current one shown
    let stale = Report {
        ticket: Ticket {
            lane: Lane::Solve,
            generation: job.generation,
        },
        output: Output::Continuation {
            result: Ok(vec![]),
            elapsed_ms: 1,
        },
    };
    assert!(!app.on_report(stale).1);
    let fresh = Report {
        ticket: app.ticket(Lane::Solve),
        output: Output::Continuation {
            result: Err(Failure::Panicked {
                what: "continuation",
                message: "boom".into(),
            }),
            elapsed_ms: 1,
        },
    };
    assert!(app.on_report(fresh).1);
    assert!(app.branches().is_empty());
    // C again hides them and asks for nothing
    assert!(press(&mut app, KeyCode::Char('C')).is_empty());
    assert_eq!(
        app.results.continuation,
        hypoid::tui::app::Continuation::Hidden
    );
}

#[test]
fn o_shows_the_orbit_diagram_once_both_sweeps_are_done() {
    let mut app = app();
    assert!(
        press(&mut app, KeyCode::Char('O')).is_empty(),
        "nothing solved yet"
    );
    assert!(app.orbits_shown());
    let g = app.ticket(Lane::Solve).generation;
    let n = app.grid_len();
    let mut asked = Vec::new();
    for dir in [Direction::Up, Direction::Down] {
        for k in 0..n {
            let w = app.setup.settings.grid.omega(dir.grid_index(k, n).unwrap());
            app.on_report(Report {
                ticket: Ticket {
                    lane: Lane::Solve,
                    generation: g,
                },
                output: Output::Point {
                    curve: Curve::Main,
                    point: point(dir, k, w),
                    spectra: None,
                },
            });
        }
        let (effects, _) = app.on_report(Report {
            ticket: Ticket {
                lane: Lane::Solve,
                generation: g,
            },
            output: Output::Finished {
                curve: Curve::Main,
                direction: dir,
                points: n,
                elapsed_ms: 1,
            },
        });
        asked.push(effects);
    }
    assert!(
        asked[0].is_empty(),
        "asked before the second sweep was done"
    );
    match asked[1].as_slice() {
        [Effect::Strobe(job)] => {
            assert_eq!(job.generation, g);
            assert_eq!(job.points.len(), 2 * n);
        }
        other => panic!("expected the orbit diagram's job, got {other:?}"),
    }
    assert!(
        app.on_report(Report {
            ticket: Ticket {
                lane: Lane::Solve,
                generation: g
            },
            output: Output::Strobe {
                result: Ok(vec![(Direction::Up, 1.0, vec![2.0, 3.0])])
            }
        })
        .1
    );
    assert!(matches!(
        app.results.orbits,
        hypoid::tui::app::Orbits::Ready(_)
    ));
    press(&mut app, KeyCode::Char('O'));
    assert!(!app.orbits_shown());
}
