//! One newest-wins job slot with cancellation by generation, the only way
//! the worker's threads receive work (as gitui's async jobs do).
//!
//! A submitted job replaces the one still waiting, and its generation makes
//! every older job stale: a job that is running asks [`Lane::is_current`]
//! (the core asks its cancel check every period) and stops.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Condvar, Mutex};

/// The generation that closes a lane: nothing is current any more.
const CLOSED: u64 = u64::MAX;

pub struct Lane<J> {
    waiting: Mutex<Option<(u64, J)>>,
    ready: Condvar,
    generation: AtomicU64,
}

impl<J> Default for Lane<J> {
    fn default() -> Self {
        Lane {
            waiting: Mutex::new(None),
            ready: Condvar::new(),
            generation: AtomicU64::new(0),
        }
    }
}

impl<J> Lane<J> {
    /// Makes `job` the newest; an older job still waiting is dropped.
    pub fn submit(&self, generation: u64, job: J) {
        // (stored first: a running job sees it is stale at its next check)
        self.generation.store(generation, Ordering::SeqCst);
        *self.lock() = Some((generation, job));
        self.ready.notify_one();
    }

    /// Whether `generation` is still the newest.
    pub fn is_current(&self, generation: u64) -> bool {
        self.generation.load(Ordering::SeqCst) == generation
    }

    /// Stops what runs and wakes the thread waiting, to end.
    pub fn close(&self) {
        self.generation.store(CLOSED, Ordering::SeqCst);
        self.lock().take();
        self.ready.notify_all();
    }

    /// Waits for the next job; `None` once the lane is closed.
    pub fn take(&self) -> Option<(u64, J)> {
        let mut slot = self.lock();
        loop {
            if self.generation.load(Ordering::SeqCst) == CLOSED {
                return None;
            }
            if let Some(job) = slot.take() {
                return Some(job);
            }
            slot = self
                .ready
                .wait(slot)
                .unwrap_or_else(std::sync::PoisonError::into_inner);
        }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Option<(u64, J)>> {
        // A job that panicked does so outside the lock: the slot is sound.
        self.waiting
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Arc;

    #[test]
    fn the_newest_job_wins_and_older_ones_turn_stale() {
        let lane = Lane::default();
        lane.submit(1, "a");
        lane.submit(2, "b");
        assert!(!lane.is_current(1) && lane.is_current(2));
        assert_eq!(lane.take(), Some((2, "b")));
    }

    #[test]
    fn closing_wakes_a_waiting_thread() {
        let lane: Arc<Lane<u32>> = Arc::default();
        let l = lane.clone();
        let t = std::thread::spawn(move || l.take());
        std::thread::sleep(std::time::Duration::from_millis(20));
        lane.close();
        assert_eq!(t.join().unwrap(), None);
        assert!(!lane.is_current(0));
    }
}
