//! The background solver: generations, cancellation, order, panics, traces.

use crossbeam_channel::RecvTimeoutError;
use hypoid::worker::{Curve, Failure, Lane, Output, Report, SweepJob, Ticket, TraceJob, Worker};
use hypoid_core::Params;
use hypoid_core::{Direction, Grid, Status, SweepSettings};
use std::collections::HashMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

fn settings(from: f64, to: f64, step: f64) -> SweepSettings {
    SweepSettings {
        grid: Grid { from, to, step },
        ..SweepSettings::default()
    }
}

fn job(generation: u64, settings: SweepSettings, params: Params) -> SweepJob {
    SweepJob {
        generation,
        settings,
        curves: vec![(Curve::Main, params)],
        sampled: false,
    }
}

/// Reports until both directions of `generation` finished or failed.
fn until_done(worker: &Worker, generation: u64) -> Vec<Report> {
    let mut out = Vec::new();
    let mut ended = 0;
    let deadline = Instant::now() + Duration::from_secs(60);
    while ended < 2 {
        let left = deadline.saturating_duration_since(Instant::now());
        let r = match worker.reports().recv_timeout(left) {
            Ok(r) => r,
            Err(RecvTimeoutError::Timeout) => panic!("no end of generation {generation}"),
            Err(e) => panic!("{e}"),
        };
        if let Report {
            ticket:
                Ticket {
                    lane: Lane::Solve,
                    generation: g,
                },
            output: Output::Finished { .. } | Output::Failed { .. },
        } = &r
            && *g == generation
        {
            ended += 1;
        }
        out.push(r);
    }
    out
}

#[test]
fn points_arrive_in_sweep_order_for_each_direction() {
    let worker = Worker::spawn();
    worker.submit(job(1, settings(0.5, 1.5, 0.1), Params::default()));
    let reports = until_done(&worker, 1);
    let mut seen: HashMap<Direction, Vec<(usize, f64)>> = HashMap::new();
    for r in &reports {
        if let Report {
            ticket:
                Ticket {
                    lane: Lane::Solve,
                    generation,
                },
            output: Output::Point { point, .. },
        } = r
        {
            assert_eq!(*generation, 1);
            seen.entry(point.direction)
                .or_default()
                .push((point.index, point.omega));
        }
    }
    for (dir, pts) in seen {
        assert_eq!(pts.len(), 11, "{dir:?}");
        assert!(
            pts.iter().enumerate().all(|(i, p)| p.0 == i),
            "{dir:?}: {pts:?}"
        );
        let rising = pts.windows(2).all(|w| w[1].1 > w[0].1);
        assert_eq!(rising, dir == Direction::Up, "{dir:?}: {pts:?}");
    }
    let finished: Vec<_> = reports
        .iter()
        .filter_map(|r| match r {
            Report {
                output: Output::Finished { points, .. },
                ..
            } => Some(*points),
            _ => None,
        })
        .collect();
    assert_eq!(finished, [11, 11]);
}

#[test]
fn a_new_generation_stops_the_old_job_within_a_point() {
    // The real solver, watched: how many points of the long job are still
    // handed over after the switch to a new generation has begun.
    let switched = Arc::new(AtomicBool::new(false));
    let late = Arc::new(AtomicUsize::new(0));
    let (sw, lt) = (switched.clone(), late.clone());
    let worker = Worker::with_solver(Arc::new(move |params, settings, dir, cancel, on_point| {
        let long_job = settings.grid.step < 0.001;
        hypoid_core::run_sampled(params, settings, dir, cancel, &mut |pt, steady| {
            let flow = on_point(pt, steady);
            if long_job && sw.load(Ordering::SeqCst) && flow.is_continue() {
                lt.fetch_add(1, Ordering::SeqCst);
            }
            flow
        })
    }));
    // a long sweep: thousands of points
    worker.submit(job(1, settings(0.2, 2.0, 0.0005), Params::default()));
    let mut old_points = 0;
    while old_points < 4 {
        if let Report {
            ticket:
                Ticket {
                    lane: Lane::Solve,
                    generation: 1,
                },
            output: Output::Point { .. },
        } = worker.reports().recv().unwrap()
        {
            old_points += 1;
        }
    }
    switched.store(true, Ordering::SeqCst);
    worker.submit(job(2, settings(0.9, 1.1, 0.1), Params::default()));
    let reports = until_done(&worker, 2);
    // at most the point each thread was handing over at that instant
    let late = late.load(Ordering::SeqCst);
    assert!(late <= 2, "{late} points of the old job after the switch");
    assert!(
        !reports.iter().any(|r| matches!(
            r,
            Report {
                ticket: Ticket {
                    lane: Lane::Solve,
                    generation: 1
                },
                output: Output::Finished { .. }
            }
        )),
        "the old job ran to its end"
    );
    let new_points = reports
        .iter()
        .filter(|r| {
            matches!(
                r,
                Report {
                    ticket: Ticket {
                        lane: Lane::Solve,
                        generation: 2
                    },
                    output: Output::Point { .. }
                }
            )
        })
        .count();
    assert_eq!(new_points, 6);
}

#[test]
fn a_panicking_solver_is_reported_and_the_worker_keeps_working() {
    let worker = Worker::with_solver(Arc::new(|params, settings, dir, cancel, on_point| {
        assert!(params.tp >= 0.0, "synthetic failure");
        hypoid_core::run_sampled(params, settings, dir, cancel, on_point)
    }));
    let bad = Params {
        tp: -1.0,
        ..Params::default()
    };
    worker.submit(job(2, settings(0.5, 0.7, 0.1), bad));
    let reports = until_done(&worker, 2);
    let failures: Vec<_> = reports
        .iter()
        .filter_map(|r| match r {
            Report {
                output: Output::Failed { message, .. },
                ..
            } => Some(message.clone()),
            _ => None,
        })
        .collect();
    assert_eq!(failures.len(), 2, "{reports:?}");
    assert!(
        failures.iter().all(|m| m.contains("synthetic failure")),
        "{failures:?}"
    );
    worker.submit(job(3, settings(0.5, 0.7, 0.1), Params::default()));
    let reports = until_done(&worker, 3);
    assert_eq!(
        reports
            .iter()
            .filter(|r| matches!(
                r,
                Report {
                    ticket: Ticket {
                        lane: Lane::Solve,
                        generation: 3
                    },
                    output: Output::Finished { .. }
                }
            ))
            .count(),
        2
    );
}

#[test]
fn a_trace_starts_on_the_branch_of_the_chosen_point() {
    let worker = Worker::spawn();
    let s = settings(0.9, 1.0, 0.1);
    worker.submit(job(1, s.clone(), Params::default()));
    let reports = until_done(&worker, 1);
    let point = reports
        .iter()
        .find_map(|r| match r {
            Report {
                output: Output::Point { point, .. },
                ..
            } if point.direction == Direction::Down => Some(*point),
            _ => None,
        })
        .unwrap();
    worker.submit(TraceJob {
        generation: 7,
        params: Params::default(),
        settings: s,
        omega: point.omega,
        direction: Direction::Down,
        start: point.end,
        periods: 3,
        per_period: 50,
    });
    let r = worker
        .reports()
        .recv_timeout(Duration::from_secs(30))
        .unwrap();
    match r {
        Report {
            ticket:
                Ticket {
                    lane: Lane::Trace,
                    generation: 7,
                },
            output:
                Output::Trace {
                    direction: Direction::Down,
                    result: Ok(tr),
                    ..
                },
        } => {
            assert!(tr.t.len() >= 150, "{}", tr.t.len());
            let p_min = tr.p.iter().copied().fold(f64::INFINITY, f64::min);
            let p_max = tr.p.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            // the same steady state the sweep measured, up to the sampling
            // of the extrema (50 samples a period)
            let tol = 0.01 * (point.metrics.p_max - point.metrics.p_min);
            assert!(
                (p_min - point.metrics.p_min).abs() < tol
                    && (p_max - point.metrics.p_max).abs() < tol,
                "trace p in [{p_min}, {p_max}], sweep [{}, {}]",
                point.metrics.p_min,
                point.metrics.p_max
            );
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_newer_trace_stops_a_running_one_mid_run() {
    let worker = Worker::spawn();
    let params = Params::default();
    let s = settings(0.5, 0.6, 0.1);
    let start = hypoid_core::static_state(&params, &hypoid_core::Gear::new(&params, 0.5));
    let trace = |generation, periods| TraceJob {
        generation,
        params: params.clone(),
        settings: s.clone(),
        omega: 0.5,
        direction: Direction::Up,
        start,
        periods,
        per_period: 4,
    };
    // minutes of work if it ran to the end
    worker.submit(trace(1, 50_000_000));
    std::thread::sleep(Duration::from_millis(50));
    worker.submit(trace(2, 2));
    let deadline = Instant::now() + Duration::from_secs(60);
    loop {
        let left = deadline.saturating_duration_since(Instant::now());
        match worker.reports().recv_timeout(left) {
            Ok(Report {
                ticket:
                    Ticket {
                        lane: Lane::Trace,
                        generation: 1,
                    },
                output: Output::Trace { .. },
            }) => panic!("the stale trace reported"),
            Ok(Report {
                ticket:
                    Ticket {
                        lane: Lane::Trace,
                        generation: 2,
                    },
                output: Output::Trace { result, .. },
            }) => {
                // 4 samples a period over 2 periods, both ends included
                assert_eq!(result.unwrap().t.len(), 2 * 4 + 1);
                break;
            }
            Ok(_) => {}
            Err(e) => panic!("the newer trace never came: {e}"),
        }
    }
}

#[test]
fn a_failure_reads_as_the_message_the_explorer_shows() {
    // the texts of the status line and the panels: "<job> panicked: <why>",
    // "trace <status>" with the status as `--json` spells it (snake_case)
    let panicked = Failure::Panicked {
        what: "orbit diagram",
        message: "index out of bounds".into(),
    };
    assert_eq!(
        panicked.to_string(),
        "orbit diagram panicked: index out of bounds"
    );
    assert_eq!(
        Failure::Trace(Status::StepCollapse).to_string(),
        "trace step_collapse"
    );
}
