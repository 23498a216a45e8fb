//! Faults on purpose, for the end-to-end tests in a pseudo-terminal:
//! `HYPOID_FAULT=ui` panics the UI thread at the first key, and
//! `HYPOID_FAULT=worker` panics the solver of every sweep. Only those tests
//! set it; any other value is ignored.

use crate::worker::Worker;
use std::sync::Arc;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fault {
    Ui,
    Worker,
}

pub fn from_env() -> Option<Fault> {
    match std::env::var("HYPOID_FAULT").ok()?.as_str() {
        "ui" => Some(Fault::Ui),
        "worker" => Some(Fault::Worker),
        _ => None,
    }
}

/// The worker, with a solver that panics under `Fault::Worker`.
pub fn worker(fault: Option<Fault>) -> Worker {
    if fault != Some(Fault::Worker) {
        return Worker::spawn();
    }
    Worker::with_solver(Arc::new(|_, _, _, _, _| {
        panic!("injected fault (HYPOID_FAULT=worker)")
    }))
}

/// Called on each key: panics under `Fault::Ui`.
pub fn on_key(fault: Option<Fault>) {
    assert!(fault != Some(Fault::Ui), "injected fault (HYPOID_FAULT=ui)");
}
