//! One writer per target: an exclusive lock on `.<name>.lock` beside the
//! file being written, holding the writer's process id, so that a second
//! writer is refused with the id of the first instead of mixing its rows in.
//!
//! The lock is the kernel's (`flock`): it goes with its process, so a killed
//! writer's lock file blocks nobody; the next writer takes it over. A lock
//! file is removed by the writer that holds it, and a writer checks, once it
//! holds a lock, that the lock file it holds is still the one at the path.

use std::fs::{self, File, OpenOptions, TryLockError};
use std::io::{self, Read, Seek, Write};
use std::os::unix::fs::MetadataExt;
use std::path::{Path, PathBuf};

/// A held lock on a target; released (and its file removed) on drop.
#[derive(Debug)]
pub struct Lock {
    path: PathBuf,
    file: File,
}

/// `.<name>.lock` beside `target`.
pub fn lock_path(target: &Path) -> io::Result<PathBuf> {
    let name = target
        .file_name()
        .ok_or_else(|| io::Error::new(io::ErrorKind::InvalidInput, "not a file path"))?;
    let mut lock = std::ffi::OsString::from(".");
    lock.push(name);
    lock.push(".lock");
    Ok(target.with_file_name(lock))
}

fn same_file(a: &fs::Metadata, b: &fs::Metadata) -> bool {
    a.dev() == b.dev() && a.ino() == b.ino()
}

/// Takes the lock on `target` (a regular file's path, which need not exist
/// yet), or fails with `WouldBlock` and a message naming the process that
/// holds it.
pub fn lock(target: &Path) -> io::Result<Lock> {
    let path = lock_path(target)?;
    // a few tries: another writer may remove the file between our open and
    // our lock (it is done), leaving us a lock on a file no longer there
    for _ in 0..8 {
        let mut file = OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(&path)?;
        match file.try_lock() {
            Ok(()) => {}
            Err(TryLockError::WouldBlock) => {
                let mut holder = String::new();
                let _ = file.read_to_string(&mut holder);
                let holder = holder.trim();
                let who = if holder.is_empty() {
                    "another process".to_string()
                } else {
                    format!("process {holder}")
                };
                return Err(io::Error::new(
                    io::ErrorKind::WouldBlock,
                    format!(
                        "{} is being written by {who}: wait for it to end, or stop it",
                        target.display()
                    ),
                ));
            }
            Err(TryLockError::Error(e)) => return Err(e),
        }
        let still_there = fs::metadata(&path).is_ok_and(|m| {
            file.metadata()
                .is_ok_and(|mine| same_file(&m, &mine) && mine.nlink() > 0)
        });
        if !still_there {
            continue;
        }
        file.set_len(0)?;
        file.rewind()?;
        write!(file, "{} (hypoid)", std::process::id())?;
        return Ok(Lock { path, file });
    }
    Err(io::Error::other(format!(
        "cannot lock {}: its lock file keeps changing",
        target.display()
    )))
}

impl Drop for Lock {
    fn drop(&mut self) {
        // removed while held, so nobody takes a lock on a file being removed
        let _ = fs::remove_file(&self.path);
        let _ = self.file.unlock();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("hypoid-lock-{}-{name}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn a_second_writer_is_refused_naming_the_first_and_a_released_lock_leaves_nothing() {
        let d = scratch("two");
        let target = d.join("cc.csv");
        let first = lock(&target).unwrap();
        // flock is per open file: a second open in this process conflicts
        // just as another process's would
        let e = lock(&target).unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::WouldBlock);
        let pid = std::process::id().to_string();
        assert!(e.to_string().contains(&format!("process {pid}")), "{e}");
        drop(first);
        assert!(!lock_path(&target).unwrap().exists());
        drop(lock(&target).unwrap());
        fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_dead_writers_lock_file_blocks_nobody() {
        let d = scratch("stale");
        let target = d.join("map.csv");
        // what a SIGKILLed writer leaves: the file, with its pid, unlocked
        fs::write(lock_path(&target).unwrap(), "4999999 (hypoid)").unwrap();
        let l = lock(&target).unwrap();
        let text = fs::read_to_string(lock_path(&target).unwrap()).unwrap();
        assert!(text.starts_with(&std::process::id().to_string()), "{text}");
        drop(l);
        fs::remove_dir_all(&d).unwrap();
    }
}
