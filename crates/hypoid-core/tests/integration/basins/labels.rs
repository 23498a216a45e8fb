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

/// A cancelled run holds whole batches (1, 1, 2, 4, … trajectories, so
/// `done` is 0 or a power of two below 2048), every one of them labelled
/// and none of the next.
fn whole_batches(b: &Basins) {
    assert!(b.done < b.cells.len(), "{} of {}", b.done, b.cells.len());
    assert!(b.done == 0 || b.done.is_power_of_two(), "done {}", b.done);
    let done = b.cells.iter().filter(|c| c.is_done()).count();
    assert_eq!(
        done, b.done,
        "every cell of a whole batch, none of the next"
    );
    for c in b.cells.iter().filter(|c| !c.is_done()) {
        assert_eq!(c.attractor, NO_ATTRACTOR);
    }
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
    assert_eq!(
        batches.load(Ordering::Relaxed),
        3,
        "no batch after the cancel"
    );
    whole_batches(&b);
}

/// A cancel in the middle of a batch (after so many periods followed)
/// drops the whole batch.
#[test]
fn a_cancel_within_a_batch_drops_it() {
    let params = case("fig03");
    for calls in [50, 400, 1500] {
        let asked = AtomicUsize::new(0);
        let cancel = || asked.fetch_add(1, Ordering::Relaxed) >= calls;
        let mut reports = 0;
        let mut on = |b: &Basins| {
            reports += 1;
            assert!(b.done.is_power_of_two(), "a report after {} cells", b.done);
            ControlFlow::Continue(())
        };
        let mut pr = Progress {
            cancel: &cancel,
            on_batch: &mut on,
        };
        let b = basins(&params, &settings(2), 0.85, fig03_box(), &[], &mut pr);
        whole_batches(&b);
        assert_eq!(
            reports,
            b.done.max(1).ilog2() as usize + usize::from(b.done > 0)
        );
    }
}
