//! The basin stability strip (`K`): waiting for the sweeps, the real
//! worker filling it with attractors matched by branch, and a newer change
//! solving it again on the same box.

use crate::util::screen::{deliver, finish, render, text};
use hypoid::tui::app::App;
use hypoid::tui::app::Effect;
use hypoid::tui::keys::Action;
use hypoid::tui::rows::Row;
use hypoid::tui::theme::Theme;
use hypoid::worker::{Output, Report, StabilityJob, Worker};
use hypoid_core::{Direction, Grid, Impact, ParamId};
use std::time::Duration;

#[test]
fn k_shows_basin_stability_under_the_chart_matched_by_branch() {
    let mut app = App::load("fig03").unwrap();
    // a narrow grid about the coexistence, so the job is short
    app.setup.settings.grid = Grid {
        from: 0.8,
        to: 0.9,
        step: 0.05,
    };
    app.restart();
    let fx = app.update(Action::Stability);
    assert!(app.stability_shown());
    assert!(
        fx.iter().all(|e| !matches!(e, Effect::Stability(_))),
        "it waits for the sweeps"
    );
    let (up, down) = hypoid_core::collect_both(&app.setup.params, &app.setup.settings);
    let n = (up.len(), down.len());
    deliver(&mut app, up.into_iter().chain(down));
    finish(&mut app, Direction::Up, n.0, 1);
    let (fx, _) = app.on_report(Report {
        ticket: app.ticket(hypoid::worker::Lane::Solve),
        output: Output::Finished {
            curve: hypoid::worker::Curve::Main,
            direction: Direction::Down,
            points: n.1,
            elapsed_ms: 1,
        },
    });
    let job: StabilityJob = fx
        .iter()
        .find_map(|e| match e {
            Effect::Stability(j) => Some(j.clone()),
            _ => None,
        })
        .expect("once both sweeps are done");
    assert_eq!(job.omegas.len(), 3);
    let worker = Worker::spawn();
    worker.submit(job);
    loop {
        let r = worker
            .reports()
            .recv_timeout(Duration::from_secs(300))
            .unwrap();
        let end = matches!(r.output, Output::StabilityDone { .. });
        app.on_report(r);
        if end {
            break;
        }
    }
    let v = app.results.stability.as_ref().unwrap();
    assert_eq!(v.done, Some(Ok(())));
    let at = v.at[1].as_ref().expect("ω 0.85 solved");
    // the two coexisting orbits, each on a traced branch (one branch may
    // hold both, through its folds), their shares summing to what settled
    let double = at
        .iter()
        .find(|a| a.impact == Impact::Double)
        .expect("double");
    let single = at
        .iter()
        .find(|a| a.impact == Impact::Single)
        .expect("single");
    assert!(double.branch.is_some() && single.branch.is_some(), "{at:?}");
    let total: f64 = at.iter().map(|a| a.fraction).sum();
    assert!(total <= 1.0 + 1e-12 && total > 0.9, "{total}");
    // drawn under the chart, the cursor's column read out
    app.chart.cursor = 1;
    let screen = text(&render(&app, &Theme::color(), 120, 40));
    assert!(screen.contains("basin stability"), "{screen}");
    for a in [double, single] {
        let share = format!("{:.0}±", 100.0 * a.fraction);
        assert!(screen.contains(&share), "{share} not in\n{screen}");
        let name = format!(
            "branch {} {}",
            a.branch.unwrap(),
            hypoid_core::names::Named::name(a.impact)
        );
        assert!(screen.contains(&name), "{name} not in\n{screen}");
    }
}

#[test]
fn a_newer_change_resolves_the_stability_strip_on_the_same_box() {
    let mut app = crate::util::screen::solved_app();
    let first = stability_job(&app.update(Action::Stability)).expect("sweeps are complete");
    while app.row() != Row::Param(ParamId::Zeta) {
        app.update(Action::Down);
    }
    let second = stability_job(&app.update(Action::Right)).expect("a change re-solves it");
    assert!(second.generation > first.generation);
    assert_eq!((second.p, second.v), (first.p, first.v));
    assert_eq!(second.omegas.len(), app.grid_len());
    // coarse first: every 8th ω before the others
    let grid = app.setup.settings.grid;
    assert_eq!(
        second.omegas[..3],
        [grid.omega(0), grid.omega(8), grid.omega(16)]
    );
    app.update(Action::Stability);
    assert!(!app.stability_shown());
    assert!(stability_job(&app.update(Action::Right)).is_none());
}

fn stability_job(effects: &[Effect]) -> Option<StabilityJob> {
    effects.iter().find_map(|e| match e {
        Effect::Stability(j) => Some(j.clone()),
        _ => None,
    })
}
