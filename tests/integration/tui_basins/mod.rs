//! The explorer's basin map (`B`) and basin stability strip (`K`): the
//! keys and jobs, the real worker filling them, what they draw, a newer
//! change cancelling them, and the export.

mod fixtures;
mod strip;

pub(crate) use fixtures::{synthetic, synthetic_basins, with_strip};

use crate::util::screen::{deliver, finish, last_message, render, text};
use hypoid::tui::app::{App, Effect, Focus, basin_label_at};
use hypoid::tui::keys::Action;
use hypoid::tui::rows::Row;
use hypoid::tui::theme::Theme;
use hypoid::worker::{BasinJob, Output, Report, Worker};
use hypoid_core::basin::{Attractor, BasinSettings, Basins, Progress, basins};
use hypoid_core::{Direction, Grid, Impact, ParamId};
use std::ops::ControlFlow;
use std::time::Duration;

/// fig03 with both sweeps solved by the core and the cursor at ω 0.85,
/// where a double-sided and a single-sided orbit coexist.
fn fig03_at_085() -> App {
    let mut app = App::load("fig03").unwrap();
    app.restart();
    let (up, down) = hypoid_core::collect_both(&app.setup.params, &app.setup.settings);
    let n = (up.len(), down.len());
    deliver(&mut app, up.into_iter().chain(down));
    finish(&mut app, Direction::Up, n.0, 1);
    finish(&mut app, Direction::Down, n.1, 1);
    app.update(Action::Focus);
    while app.cursor_omega() < 0.85 - 1e-9 {
        app.update(Action::Right);
    }
    app.update(Action::Focus);
    assert!((app.cursor_omega() - 0.85).abs() < 1e-12);
    app
}

fn basin_job(effects: &[Effect]) -> Option<BasinJob> {
    effects.iter().find_map(|e| match e {
        Effect::Basin(j) => Some(j.clone()),
        _ => None,
    })
}

/// Runs the job on the real worker and hands every report to the explorer
/// until the complete map arrives; the reports, in order.
fn fill(app: &mut App, job: BasinJob) -> Vec<(bool, usize)> {
    let worker = Worker::spawn();
    worker.submit(job);
    let mut seen = Vec::new();
    loop {
        let r = worker
            .reports()
            .recv_timeout(Duration::from_secs(120))
            .expect("the basin job reports");
        if let Output::Basins { basins, done, .. } = &r.output {
            seen.push((*done, basins.done));
            let done = *done;
            app.on_report(r);
            if done {
                return seen;
            }
        }
    }
}

#[test]
fn b_draws_the_two_basins_of_fig03_at_085_coarse_first_and_names_both_attractors() {
    let mut app = fig03_at_085();
    let fx = app.update(Action::Basins);
    assert!(app.basins_shown());
    let job = basin_job(&fx).expect("B asks for the basins");
    assert!((job.omega - 0.85).abs() < 1e-12);
    // the box holds both orbits the sweeps found there (p from ≈ −1 to 7)
    let (p, v) = (job.p, job.v);
    assert!(
        p.from < -1.0 && p.to > 7.0 && v.from < 0.0 && v.to > 0.0,
        "{p:?} {v:?}"
    );
    let seen = fill(&mut app, job.clone());
    // coarse first: the first snapshot has few cells done, the last all
    let cells = p.len() * v.len();
    assert!(seen.len() > 2 && seen[0].1 < cells / 4, "{seen:?}");
    assert_eq!(seen.last().unwrap().1, cells);
    let view = app.results.basins.as_ref().unwrap();
    let b = view.basins.as_ref().unwrap();
    let stable: Vec<&Attractor> = b.attractors.iter().filter(|a| a.kind.attracts()).collect();
    assert_eq!(stable.len(), 2, "{:?}", b.attractors);
    // the F RMS are the sweeps' at ω 0.85 (a second method): the up sweep
    // is on the double-sided orbit there, the down sweep on the single
    let n = app.grid_len();
    let sweep = |d| {
        app.results
            .main
            .at(d, app.chart.cursor, n)
            .unwrap()
            .metrics
            .f_rms
    };
    for (d, impact) in [
        (Direction::Up, Impact::Double),
        (Direction::Down, Impact::Single),
    ] {
        let a = stable
            .iter()
            .find(|a| a.impact == impact)
            .expect("both classes");
        assert!(
            (a.metrics.f_rms - sweep(d)).abs() < 1e-6,
            "{} vs {}",
            a.metrics.f_rms,
            sweep(d)
        );
    }
    // and a core call on another grid (the coarse one) finds them too
    let mut quiet = |_: &Basins| ControlFlow::Continue(());
    let core = basins(
        &app.setup.params,
        &BasinSettings {
            sweep: app.setup.settings.clone(),
            threads: 2,
            ..BasinSettings::default()
        },
        0.85,
        (
            Grid {
                from: -2.0,
                to: 8.0,
                step: 0.5,
            },
            Grid {
                from: -6.0,
                to: 6.0,
                step: 0.5,
            },
        ),
        &[],
        &mut Progress {
            cancel: &|| false,
            on_batch: &mut quiet,
        },
    );
    for a in &stable {
        assert!(
            core.attractors
                .iter()
                .any(|c| c.impact == a.impact && (c.metrics.f_rms - a.metrics.f_rms).abs() < 1e-6),
            "{a:?} not in {:?}",
            core.attractors
        );
    }
    // both basins are large: neither fraction is near 0 or 1
    for a in &stable {
        assert!(a.fraction > 0.02 && a.fraction < 0.98, "{}", a.fraction);
    }
    let screen = text(&render(&app, &Theme::color(), 120, 40));
    for a in &stable {
        let f = format!(
            "F {:.3} {}",
            a.metrics.f_rms,
            hypoid_core::names::Named::name(a.impact)
        );
        assert!(screen.contains(&f), "{f} not in\n{screen}");
    }
    assert!(
        screen.contains("-1 none") && screen.contains("-2 diverged"),
        "{screen}"
    );
    assert!(screen.contains("basins at ω 0.85"), "{screen}");
}

#[test]
fn the_crosshair_moves_over_the_cells_and_the_status_line_reads_its_attractor() {
    let mut app = synthetic();
    app.edit.focus = Focus::Chart;
    let omega = app.cursor_omega();
    let start = app.results.basins.as_ref().unwrap().cell;
    app.update(Action::Right);
    app.update(Action::Up);
    let v = app.results.basins.as_ref().unwrap();
    assert_eq!(v.cell, (start.0 + 1, start.1 + 1));
    let (p, vg) = v.grids.unwrap();
    let (i, j) = v.cell;
    // the synthetic map: attractor 1 where p0 > 0
    let want = if p.omega(i) > 0.0 {
        "attractor 1, F RMS 2.500000 (double)"
    } else {
        "attractor 0"
    };
    let msg = last_message(&app);
    assert!(msg.contains(want), "{msg}");
    assert!(
        msg.contains(&format!("p0 {}", hypoid::tui::rows::num(p.omega(i)))),
        "{msg}"
    );
    assert!(
        msg.contains(&format!("v0 {}", hypoid::tui::rows::num(vg.omega(j)))),
        "{msg}"
    );
    // the cursor ω did not move
    assert_eq!(app.cursor_omega(), omega);
    // nor past the grid's edge
    for _ in 0..500 {
        app.update(Action::Left);
    }
    assert_eq!(app.results.basins.as_ref().unwrap().cell.0, 0);
}

#[test]
fn a_newer_change_cancels_the_running_map_and_esc_leaves() {
    let mut app = fig03_at_085();
    let first = basin_job(&app.update(Action::Basins)).unwrap();
    let old = app.ticket(hypoid::worker::Lane::Basin);
    // ζ one step up: the basins are solved again, on the same box
    while app.row() != Row::Param(ParamId::Zeta) {
        app.update(Action::Down);
    }
    let fx = app.update(Action::Right);
    let second = basin_job(&fx).expect("a change re-solves the basins");
    assert!(second.generation > first.generation);
    assert_eq!((second.p, second.v), (first.p, first.v));
    assert!(second.params.zeta > first.params.zeta);
    // a report of the old job changes nothing now
    let stale = Report {
        ticket: old,
        output: Output::BasinsFailed(hypoid::worker::Failure::Panicked {
            what: "basins",
            message: "stale".into(),
        }),
    };
    assert!(!app.on_report(stale).1);
    // on the worker: the first job, replaced at once, never completes
    let worker = Worker::spawn();
    worker.submit(first.clone());
    worker.submit(second.clone());
    loop {
        let r = worker
            .reports()
            .recv_timeout(Duration::from_secs(120))
            .unwrap();
        let Output::Basins { done, .. } = r.output else {
            continue;
        };
        assert_ne!(
            (r.ticket.generation, done),
            (first.generation, true),
            "the stale job ran to its end"
        );
        if done && r.ticket.generation == second.generation {
            break;
        }
    }
    app.update(Action::Close);
    assert!(!app.basins_shown());
    assert!(
        basin_job(&app.update(Action::Right)).is_none(),
        "no basins once left"
    );
}

#[test]
fn e_exports_the_cells_as_csv_with_what_made_them_and_never_clobbers() {
    let dir = std::env::temp_dir().join(format!("hypoid-basins-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut app = synthetic();
    app.out_dir = dir.clone();
    app.update(Action::Export);
    assert_eq!(app.prompt().unwrap().text, "fig03-basins-0.85.csv");
    app.update(Action::Confirm);
    let path = dir.join("fig03-basins-0.85.csv");
    let text = std::fs::read_to_string(&path).unwrap();
    let (meta, rows): (Vec<&str>, Vec<&str>) = text.lines().partition(|l| l.starts_with('#'));
    assert!(meta.contains(&"# preset: fig03"), "{text}");
    assert!(
        meta.iter()
            .any(|l| l.starts_with("# extra: ") && l.contains("0.85")),
        "{text}"
    );
    assert_eq!(rows[0], "p0,v0,attractor,period,impact,f_rms,periods");
    let v = app.results.basins.as_ref().unwrap();
    let b = v.basins.as_ref().unwrap();
    assert_eq!(rows.len() - 1, b.cells.len());
    // every row is its cell: v outer, p inner, with the label the map has
    for (row, c) in rows[1..].iter().zip(&b.cells) {
        let f: Vec<&str> = row.split(',').collect();
        assert_eq!(f[0].parse::<f64>().unwrap(), c.p0, "{row}");
        assert_eq!(f[1].parse::<f64>().unwrap(), c.v0, "{row}");
        assert_eq!(f[2].parse::<i32>().unwrap(), c.attractor, "{row}");
    }
    // again: the file is there, so it asks; n keeps it
    std::fs::write(&path, "kept").unwrap();
    app.update(Action::Export);
    app.update(Action::Confirm);
    app.update(Action::Type('n'));
    assert_eq!(std::fs::read_to_string(&path).unwrap(), "kept");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn f_draws_the_basin_map_as_the_figure_command_draws_it() {
    let dir = std::env::temp_dir().join(format!("hypoid-basin-fig-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut app = synthetic();
    app.out_dir = dir.clone();
    app.update(Action::Figure);
    assert_eq!(app.prompt().unwrap().text, "fig03-basins-0.85.svg");
    app.update(Action::Confirm);
    let svg = std::fs::read_to_string(dir.join("fig03-basins-0.85.svg")).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let text: Vec<&str> = doc.descendants().filter_map(|n| n.text()).collect();
    // the legend names each attractor by its F RMS and impact class, as
    // `figure --basins` does: the basins, not the response under them
    for want in ["single-sided, F RMS 0.900", "double-sided, F RMS 2.500"] {
        assert!(
            text.iter().any(|t| t.contains(want)),
            "{want} not in {text:?}"
        );
    }
    assert!(
        text.iter().any(|t| t.contains("basins at ω 0.85")),
        "{text:?}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn cells_not_done_show_their_nearest_done_coarser_node() {
    let mut b = synthetic_basins();
    let np = b.p.len();
    // only the stride-4 nodes done
    for (k, c) in b.cells.iter_mut().enumerate() {
        let (i, j) = (k % np, k / np);
        if i % 4 != 0 || j % 4 != 0 {
            c.periods = u32::MAX;
        }
    }
    assert!(!b.cells[1].is_done());
    // (1, 1) is nearest (0, 0); (3, 3) nearest (4, 4)
    assert_eq!(basin_label_at(&b, 1, 1), Some(b.cells[0].attractor));
    assert_eq!(
        basin_label_at(&b, 3, 3),
        Some(b.cells[4 * np + 4].attractor)
    );
    for c in &mut b.cells {
        c.periods = u32::MAX;
    }
    assert_eq!(basin_label_at(&b, 3, 3), None, "blank while none is done");
}

#[test]
fn the_grid_fits_the_chart_in_a_short_decimal_step() {
    for (a, b, n) in [
        (-10.0, 10.0, 88),
        (-2.37, 8.1, 40),
        (-0.3, 0.3, 17),
        (0.0, 1.0, 2),
    ] {
        let g = hypoid::tui::app::fitted(a, b, n);
        // it covers the box, with no more nodes than cells, and not far fewer
        assert!(g.from <= a && g.to >= b, "{g:?} over {a}..{b}");
        assert!(
            g.len() <= n && 5 * g.len() >= 3 * n,
            "{} nodes for {n}",
            g.len()
        );
        // its step is one of a few mantissas, so the values print short
        let digits = hypoid::tui::rows::num(g.step)
            .trim_start_matches(['0', '.'])
            .len();
        assert!(digits <= 3, "{g:?}");
    }
}

#[test]
fn the_config_file_rebinds_the_basin_keys_by_name() {
    use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
    let keys = [("basins", "X"), ("stability", "J")]
        .map(|(a, k)| (a.to_string(), k.to_string()))
        .into();
    let mut app = fig03_at_085();
    app.keys = hypoid::tui::keymap::Keymap::with(&keys).unwrap();
    let press = |app: &mut App, c| app.on_key(&KeyEvent::new(KeyCode::Char(c), KeyModifiers::NONE));
    assert!(basin_job(&press(&mut app, 'B')).is_none() && !app.basins_shown());
    assert!(basin_job(&press(&mut app, 'X')).is_some() && app.basins_shown());
    press(&mut app, 'J');
    assert!(app.stability_shown());
    // and the help names them by their new keys
    app.update(Action::Help);
    let screen = text(&render(&app, &Theme::color(), 120, 40));
    assert!(
        screen.contains("X         basin map at the cursor ω"),
        "{screen}"
    );
}

#[test]
fn b_before_the_sweeps_reach_the_cursor_waits_for_both_then_asks() {
    let mut app = App::load("fig03").unwrap();
    app.restart();
    app.update(Action::Focus);
    while app.cursor_omega() < 0.85 - 1e-9 {
        app.update(Action::Right);
    }
    assert!(basin_job(&app.update(Action::Basins)).is_none());
    let screen = text(&render(&app, &Theme::color(), 120, 40));
    assert!(screen.contains("waiting for the sweeps"), "{screen}");
    let (up, down) = hypoid_core::collect_both(&app.setup.params, &app.setup.settings);
    let i = app.chart.cursor;
    // the up sweep past the cursor: still waiting for the down sweep
    let mut asked = Vec::new();
    for p in up {
        let (fx, _) = app.on_report(point_report(&app, p));
        asked.extend(basin_job(&fx));
    }
    assert!(asked.is_empty());
    let n = down.len();
    for (k, p) in down.into_iter().enumerate() {
        let (fx, _) = app.on_report(point_report(&app, p));
        if let Some(job) = basin_job(&fx) {
            // asked once the down sweep reaches the cursor
            assert_eq!(n - 1 - k, i);
            asked.push(job);
        }
    }
    assert_eq!(asked.len(), 1, "asked once");
}

fn point_report(app: &App, point: hypoid_core::SweepPoint) -> Report {
    Report {
        ticket: app.ticket(hypoid::worker::Lane::Solve),
        output: Output::Point {
            curve: hypoid::worker::Curve::Main,
            point,
            spectra: None,
        },
    }
}
