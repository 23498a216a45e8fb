//! Signals for the explorer, into the same `select!` as input: a hang-up
//! (SSH gone), a terminate, a quit or an interrupt ends it through the one
//! path that restores the terminal, with exit code 128 + the signal; Ctrl-Z
//! suspends it with the terminal restored and redraws on resume.

use crossbeam_channel::{Receiver, unbounded};
use signal_hook::consts::{SIGCONT, SIGHUP, SIGINT, SIGQUIT, SIGTERM, SIGTSTP};
use signal_hook::iterator::Signals;

/// What the explorer does about a signal.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Signal {
    /// Leave, then exit with 128 + this signal.
    End(i32),
    /// Ctrl-Z: restore the terminal and stop until continued.
    Suspend,
    /// Continued after a stop from elsewhere: take the terminal back.
    Resume,
}

/// The signals, as they arrive, from a thread of their own.
pub fn spawn() -> std::io::Result<Receiver<Signal>> {
    let mut signals = Signals::new([SIGTERM, SIGHUP, SIGQUIT, SIGINT, SIGTSTP, SIGCONT])?;
    let (tx, rx) = unbounded();
    std::thread::Builder::new()
        .name("hypoid-signals".into())
        .spawn(move || {
            for s in signals.forever() {
                let what = match s {
                    SIGTSTP => Signal::Suspend,
                    SIGCONT => Signal::Resume,
                    other => Signal::End(other),
                };
                if tx.send(what).is_err() {
                    break;
                }
            }
        })?;
    Ok(rx)
}

/// Stops the process as Ctrl-Z would have without a handler; returns once
/// it is continued.
pub fn stop_here() {
    let _ = signal_hook::low_level::emulate_default_handler(SIGTSTP);
}
