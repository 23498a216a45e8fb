//! Writing files so that nothing is lost, clobbered or half-written: the
//! shell's, not the core's (which writes text only, as trippy-core keeps no
//! file formats). A whole file is replaced atomically ([`atomic_write`]), a
//! long one grows under `.partial` ([`PartialFile`]), one writer at a time
//! holds a target ([`lock`]).
//!
//! [`WRITING`] is the one piece of process-wide state: what a write in
//! progress has on disk, for a signal's handler ([`on_signal`]) to clean up
//! or name. A process writes one file at a time.

mod lock;
mod partial;
mod write;

pub use lock::{Lock, lock, lock_path};
pub use partial::{PartialFile, partial_paths};
pub use write::{WriteError, atomic_write, atomic_write_with, writable};

use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// What the write in progress has on disk.
#[derive(Debug, Default)]
struct Writing {
    /// The temporary of an atomic write, removed on a signal.
    temporary: Option<PathBuf>,
    /// The `.partial` of a map, kept and named on a signal.
    partial: Option<PathBuf>,
}

static WRITING: Mutex<Writing> = Mutex::new(Writing {
    temporary: None,
    partial: None,
});

fn writing(f: impl FnOnce(&mut Writing)) {
    f(&mut WRITING
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner));
}

/// Records (or, with `None`, clears) the `.partial` being written.
pub fn writing_partial(partial: Option<&Path>) {
    writing(|w| w.partial = partial.map(Path::to_path_buf));
}

/// What a handler of SIGTERM or SIGINT calls before the process exits:
/// removes the temporary of a write in progress, and returns the
/// `.partial` being written, if any, which is kept for `--resume`.
pub fn on_signal() -> Option<PathBuf> {
    let mut w = WRITING
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    if let Some(tmp) = w.temporary.take() {
        let _ = std::fs::remove_file(tmp);
    }
    w.partial.clone()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_signal_removes_the_temporary_and_keeps_and_names_the_partial() {
        let d = std::env::temp_dir().join(format!("hypoid-files-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        let (tmp, partial) = (d.join(".out.csv.1.tmp"), d.join("map.csv.partial"));
        std::fs::write(&tmp, "half").unwrap();
        std::fs::write(&partial, "rows").unwrap();
        writing(|w| w.temporary = Some(tmp.clone()));
        writing_partial(Some(&partial));
        assert_eq!(on_signal().as_deref(), Some(partial.as_path()));
        assert!(
            !tmp.exists(),
            "the temporary of a write in progress is removed"
        );
        assert!(partial.exists(), "the rows done are kept for --resume");
        writing_partial(None);
        assert_eq!(on_signal(), None);
        std::fs::remove_dir_all(&d).unwrap();
    }
}
