//! `T`: the branch through the orbit at the cursor, in ω or in the
//! selected parameter, checked against the sweeps the explorer solved.

use super::{press, select};
use crate::util::screen::{deliver, finish};
use hypoid::tui::app::{App, Effect};
use hypoid::tui::rows::Row;
use hypoid::worker::{ContinuationJob, Curve, Lane, Output, Report, Worker};
use hypoid_core::{
    Branch, ContParam, ContinuationSettings, Direction, ParamId, Status, collect_both,
    stable_orbits_at,
};
use ratatui::crossterm::event::KeyCode;

/// fig03 with both sweeps solved for real, the cursor at ω = 0.8 (inside
/// its hysteresis region).
fn solved_fig03() -> App {
    let mut app = App::load("fig03").unwrap();
    app.restart();
    let (up, down) = collect_both(&app.setup.params, &app.setup.settings);
    for (dir, points) in [(Direction::Up, up), (Direction::Down, down)] {
        let n = points.len();
        deliver(&mut app, points);
        finish(&mut app, dir, n, 1);
    }
    let grid = app.setup.settings.grid;
    app.chart.cursor = (0..grid.len())
        .min_by(|&a, &b| {
            (grid.omega(a) - 0.8)
                .abs()
                .total_cmp(&(grid.omega(b) - 0.8).abs())
        })
        .unwrap();
    app
}

/// The job `T` asks for, run by the explorer's worker, and its report.
fn run(app: &App, job: ContinuationJob) -> Report {
    let worker = Worker::spawn();
    let generation = job.generation;
    worker.submit(job);
    loop {
        let r = worker.reports().recv().unwrap();
        if r.ticket.generation == generation && matches!(r.output, Output::Continuation { .. }) {
            assert_eq!(r.ticket, app.ticket(Lane::Solve));
            return r;
        }
    }
}

fn the_job(effects: &[Effect]) -> ContinuationJob {
    match effects {
        [Effect::Continuation(job)] => job.clone(),
        other => panic!("expected one continuation job, got {other:?}"),
    }
}

fn branches_of(r: &Report) -> Vec<Branch> {
    match &r.output {
        Output::Continuation { result, .. } => result.clone().unwrap(),
        _ => unreachable!(),
    }
}

#[test]
fn t_continues_in_omega_the_branch_through_the_cursors_orbit() {
    let mut app = solved_fig03();
    let w = app.cursor_omega();
    let job = the_job(&press(&mut app, KeyCode::Char('T')));
    let t = job.through.expect("the branch through one orbit");
    assert_eq!(t.param, ContParam::Omega);
    assert!((t.seed.mu - w).abs() < 1e-12, "{} against {w}", t.seed.mu);
    let report = run(&app, job);
    let bs = branches_of(&report);
    assert_eq!(bs.len(), 1);
    // the up sweep's orbit at the cursor lies on it: corrected on its
    // stable part at that ω, the same F RMS
    let p = app
        .sweeps(Curve::Main)
        .up
        .iter()
        .find(|p| (p.omega - w).abs() < 1e-12 && p.status == Status::Ok)
        .unwrap();
    let on = stable_orbits_at(
        &bs[0],
        &app.setup.params,
        1.0,
        w,
        &ContinuationSettings::default(),
    );
    assert!(
        on.iter()
            .any(|q| (q.metrics.f_rms - p.metrics.f_rms).abs() <= 1e-6 * p.metrics.f_rms),
        "{} against {:?}",
        p.metrics.f_rms,
        on.iter().map(|q| q.metrics.f_rms).collect::<Vec<_>>()
    );
    // it spans more than the cursor: traced both ways
    let (lo, hi) = bs[0]
        .points
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), q| (l.min(q.mu), h.max(q.mu)));
    assert!(lo < w && w < hi, "{lo} to {hi}");
    // drawn over the chart as the C overlay's branches are
    assert!(app.on_report(report).1);
    assert_eq!(app.branches().len(), 1);
}

#[test]
fn t_on_a_parameters_row_continues_in_that_parameter_at_the_cursor() {
    let mut app = solved_fig03();
    let w = app.cursor_omega();
    select(&mut app, Row::Param(ParamId::Rk));
    let rk = app.setup.params.rk;
    let job = the_job(&press(&mut app, KeyCode::Char('T')));
    let t = job.through.expect("the branch through one orbit");
    assert_eq!(t.param, ContParam::Param(ParamId::Rk));
    assert_eq!(t.seed.mu, rk);
    assert!((t.omega - w).abs() < 1e-12);
    assert!(t.from < rk && rk < t.to, "{} to {}", t.from, t.to);
    let report = run(&app, job);
    let bs = branches_of(&report);
    // the sweep's orbit at (ω, rk) is the branch's point at rk: the same
    // F RMS from a different method (marching against Newton)
    let p = app
        .sweeps(Curve::Main)
        .up
        .iter()
        .find(|p| (p.omega - w).abs() < 1e-12)
        .unwrap();
    let at = bs[0]
        .points
        .iter()
        .find(|q| (q.mu - rk).abs() < 1e-12)
        .expect("the start among the points");
    assert!((at.metrics.f_rms - p.metrics.f_rms).abs() <= 1e-6 * p.metrics.f_rms);
    assert!(bs[0].points.len() > 2);
    // told, not drawn on the ω chart
    assert!(app.on_report(report).1);
    assert!(app.branches().is_empty());
    let said = &app.messages.last.as_ref().unwrap().text;
    assert!(said.starts_with("branch in rk: "), "{said}");
}
