//! A map's rows over threads, handed to the writer in order.
//!
//! Each task is one sweep of one row; threads take tasks in order and the
//! writer takes whole rows in order, so the output does not depend on the
//! number of threads. Threads stay at most a few rows ahead of the writer:
//! a map of any size is held a few rows at a time, never whole.
//! (Hand-written over rayon: its ordered collection holds every result
//! until the last, and the window is the point here.)

use super::Map;
use crate::sweep::{Direction, SweepPoint};
use std::collections::BTreeMap;
use std::ops::ControlFlow;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Condvar, Mutex, mpsc};

/// Rows each thread may be ahead of the writer.
const AHEAD: usize = 2;

/// A whole row: its up and its down sweep.
type Row = (Vec<SweepPoint>, Vec<SweepPoint>);

/// Solves `rows` of `map` on `threads` threads, named `{name}-{i}`, and
/// hands each whole row to `write` in the order given; `write` may stop the
/// run, and `cancel` too (asked every period).
pub fn solve_rows(
    map: &Map,
    rows: &[usize],
    threads: usize,
    name: &str,
    cancel: &(dyn Fn() -> bool + Sync),
    write: &mut dyn FnMut(usize, Row) -> ControlFlow<()>,
) {
    let tasks = rows.len() * 2;
    let threads = threads.clamp(1, tasks.max(1));
    let next = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let written = (Mutex::new(0usize), Condvar::new());
    let window = AHEAD * threads;
    let (tx, rx) = mpsc::channel::<(usize, Option<Vec<SweepPoint>>)>();
    std::thread::scope(|s| {
        for i in 0..threads {
            let tx = tx.clone();
            let (next, stop, written) = (&next, &stop, &written);
            let stopped = move || stop.load(Ordering::Relaxed) || cancel();
            let named = std::thread::Builder::new().name(format!("{name}-{i}"));
            let spawned = named.spawn_scoped(s, move || {
                loop {
                    let t = next.fetch_add(1, Ordering::SeqCst);
                    if t >= tasks {
                        break;
                    }
                    let pos = t / 2;
                    {
                        let (lock, wake) = written;
                        let mut w = lock
                            .lock()
                            .unwrap_or_else(std::sync::PoisonError::into_inner);
                        while pos >= *w + window && !stopped() {
                            w = wake
                                .wait(w)
                                .unwrap_or_else(std::sync::PoisonError::into_inner);
                        }
                    }
                    if stopped() {
                        break;
                    }
                    let dir = if t % 2 == 0 {
                        Direction::Up
                    } else {
                        Direction::Down
                    };
                    let pts = map.solve(rows[pos], dir, &stopped);
                    if tx.send((t, pts)).is_err() {
                        break;
                    }
                }
            });
            if spawned.is_err() {
                // no thread to be had: those that started do the work
                break;
            }
        }
        drop(tx);
        let mut pending: BTreeMap<usize, [Option<Vec<SweepPoint>>; 2]> = BTreeMap::new();
        let mut done = 0;
        'receive: for (t, pts) in rx {
            let Some(pts) = pts else { continue };
            pending.entry(t / 2).or_default()[t % 2] = Some(pts);
            while matches!(pending.get(&done), Some([Some(_), Some(_)])) {
                let Some([Some(up), Some(down)]) = pending.remove(&done) else {
                    break;
                };
                let flow = write(rows[done], (up, down));
                done += 1;
                let (lock, wake) = &written;
                *lock
                    .lock()
                    .unwrap_or_else(std::sync::PoisonError::into_inner) = done;
                if flow.is_break() {
                    stop.store(true, Ordering::SeqCst);
                    wake.notify_all();
                    break 'receive;
                }
                wake.notify_all();
            }
        }
        stop.store(true, Ordering::SeqCst);
        written.1.notify_all();
    });
}
