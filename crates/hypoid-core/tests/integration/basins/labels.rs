//! What a run leaves where no attractor is reached, or when it is
//! cancelled.

use super::{fig03_box, g, grid_run, settings};
use crate::util::common::case;
use hypoid_core::SweepSettings;
use hypoid_core::basin::{BasinSettings, Basins, DIVERGED, NO_ATTRACTOR, Progress, basins};
use std::ops::ControlFlow;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

/// Labels that are not attractors are counted in no attractor's fraction:
/// the fractions add up to the share of cells that reached one.
fn fractions_leave_out_failures(b: &Basins) {
    let n = b.cells.len() as f64;
    let reached = b.cells.iter().filter(|c| c.attractor >= 0).count() as f64;
    let total: f64 = b.attractors.iter().map(|a| a.fraction).sum();
    assert!(
        (total - reached / n).abs() < 1e-12,
        "{total} against {}",
        reached / n
    );
}

#[test]
fn a_spent_budget_is_unknown_and_a_blown_up_state_diverged() {
    let params = case("fig03");
    // No periods to follow and too few evaluations to settle: nothing is
    // identified.
    let starved = BasinSettings {
        max_periods: 0,
        sweep: SweepSettings {
            max_evals: 2_000,
            ..SweepSettings::default()
        },
        ..settings(1)
    };
    let b = grid_run(
        &params,
        &starved,
        0.85,
        (g(-2.0, 8.0, 5.0), g(-6.0, 6.0, 6.0)),
        &[],
    );
    assert!(
        b.cells.iter().all(|c| c.attractor == NO_ATTRACTOR),
        "{:?}",
        b.cells
    );
    assert!(b.attractors.is_empty());
    fractions_leave_out_failures(&b);
    // Initial states beyond what the integrator accepts (|x| < 1e8) diverge;
    // a box straddling that bound has both.
    let pv = (g(-4.0, 8.0, 4.0), g(-2e8, 2e8, 1e8));
    let b = grid_run(&params, &settings(1), 0.85, pv, &[]);
    for c in &b.cells {
        if c.v0.abs() > 1.5e8 {
            assert_eq!(c.attractor, DIVERGED, "{c:?}");
        }
    }
    assert!(b.cells.iter().any(|c| c.attractor >= 0));
    fractions_leave_out_failures(&b);
}

#[test]
fn a_cancel_leaves_whole_batches() {
    let params = case("fig03");
    let batches = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let cancel = || stop.load(Ordering::Relaxed);
    let mut on = |_: &Basins| {
        if batches.fetch_add(1, Ordering::Relaxed) + 1 >= 3 {
            stop.store(true, Ordering::Relaxed);
        }
        ControlFlow::Continue(())
    };
    let mut pr = Progress {
        cancel: &cancel,
        on_batch: &mut on,
    };
    let b = basins(&params, &settings(2), 0.85, fig03_box(), &[], &mut pr);
    assert!(b.done < b.cells.len(), "{} of {}", b.done, b.cells.len());
    assert_eq!(
        batches.load(Ordering::Relaxed),
        3,
        "no batch after the cancel"
    );
    let done = b.cells.iter().filter(|c| c.is_done()).count();
    assert_eq!(
        done, b.done,
        "every cell of a whole batch, none of the next"
    );
    for c in b.cells.iter().filter(|c| !c.is_done()) {
        assert_eq!(c.attractor, NO_ATTRACTOR);
    }
}
