//! Writing an output file so that nothing is lost or half-written.
//!
//! A regular file is replaced atomically: a temporary file beside it, with
//! the old file's mode, flushed to disk, then renamed over it, so a reader
//! sees the old content or the whole new one. A symbolic link's target is
//! written and the link stays. Anything else (`/dev/null`, a FIFO, a
//! terminal) is written in place: renaming over a device would replace it.
//! Temporary files a killed writer left are removed by the next write to the
//! same target. A file the user could not write with the shell's `>` is
//! refused, not replaced; and one writer at a time holds a target (see
//! [`super::lock`]). The temporary is recorded in [`super::WRITING`] for a
//! signal's handler to remove.

use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// A file that could not be written, and why.
#[derive(Debug, thiserror::Error)]
#[error("cannot write {}: {source}", path.display())]
pub struct WriteError {
    /// The path as given (a link, not its target).
    pub path: PathBuf,
    pub source: io::Error,
}

fn writing(tmp: Option<&Path>) {
    super::writing(|w| w.temporary = tmp.map(Path::to_path_buf));
}

/// `.<name>.<pid>.tmp` beside the target.
fn temporary(dir: &Path, name: &str, pid: u32) -> PathBuf {
    dir.join(format!(".{name}.{pid}.tmp"))
}

/// Removes the temporaries of writers to `name` in `dir` that are gone.
fn remove_stale(dir: &Path, name: &str) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    let prefix = format!(".{name}.");
    for e in entries.flatten() {
        let file = e.file_name();
        let Some(pid) = file.to_str().and_then(|f| {
            f.strip_prefix(&prefix)?
                .strip_suffix(".tmp")?
                .parse::<u32>()
                .ok()
        }) else {
            continue;
        };
        let alive = Path::new(&format!("/proc/{pid}")).exists();
        if !alive || pid == std::process::id() {
            let _ = fs::remove_file(e.path());
        }
    }
}

/// Refuses a regular file the user could not open for writing, as the
/// shell's `>` would (a file that does not exist yet is writable if its
/// folder is, which creating the temporary checks).
pub fn writable(path: &Path) -> io::Result<()> {
    match fs::metadata(path) {
        Ok(m) if m.is_file() => fs::OpenOptions::new().write(true).open(path).map(drop),
        _ => Ok(()),
    }
}

pub fn atomic_write(path: &Path, bytes: &[u8]) -> Result<(), WriteError> {
    atomic_write_with(path, |w| w.write_all(bytes))
}

/// The same, with the content streamed by `fill`: nothing need be held.
pub fn atomic_write_with(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> Result<(), WriteError> {
    replace(path, fill).map_err(|source| WriteError {
        path: path.to_path_buf(),
        source,
    })
}

fn replace(path: &Path, fill: impl FnOnce(&mut dyn Write) -> io::Result<()>) -> io::Result<()> {
    // a link is followed: its target is the file replaced
    let target = match fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_symlink() => fs::canonicalize(path)?,
        _ => path.to_path_buf(),
    };
    let existing = fs::metadata(&target).ok();
    if let Some(m) = &existing
        && !m.is_file()
    {
        if m.is_dir() {
            return Err(io::Error::new(io::ErrorKind::InvalidInput, "is a folder"));
        }
        // a device or a FIFO: written in place, never replaced
        let mut f = io::BufWriter::new(fs::OpenOptions::new().write(true).open(&target)?);
        return fill(&mut f).and_then(|()| f.flush());
    }
    writable(&target)?;
    // held until the rename: a second writer is refused, not interleaved
    let _lock = super::lock::lock(&target)?;
    let dir = match target.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = target
        .file_name()
        .ok_or_else(|| io::Error::new(io::ErrorKind::InvalidInput, "not a file path"))?
        .to_string_lossy()
        .into_owned();
    remove_stale(&dir, &name);
    let tmp = temporary(&dir, &name, std::process::id());
    writing(Some(&tmp));
    let result = (|| {
        let mut w = io::BufWriter::new(fs::File::create(&tmp)?);
        fill(&mut w)?;
        let f = w
            .into_inner()
            .map_err(std::io::IntoInnerError::into_error)?;
        if let Some(m) = &existing {
            f.set_permissions(m.permissions())?;
        }
        f.sync_all()?;
        fs::rename(&tmp, &target)
    })();
    writing(None);
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::os::unix::fs::PermissionsExt;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("hypoid-write-{}-{name}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn a_link_keeps_pointing_at_the_written_target_and_the_mode_stays() {
        let d = scratch("link");
        let target = d.join("data.csv");
        fs::write(&target, "old").unwrap();
        fs::set_permissions(&target, fs::Permissions::from_mode(0o640)).unwrap();
        let link = d.join("latest.csv");
        std::os::unix::fs::symlink(&target, &link).unwrap();
        atomic_write(&link, b"new").unwrap();
        assert!(
            fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert_eq!(fs::read_to_string(&target).unwrap(), "new");
        let mode = fs::metadata(&target).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, 0o640);
        fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_device_is_written_in_place_not_replaced() {
        atomic_write(Path::new("/dev/null"), b"discarded").unwrap();
        let m = fs::metadata("/dev/null").unwrap();
        assert!(!m.is_file(), "/dev/null became a regular file");
        // a full device: the error, not a replaced device
        assert!(atomic_write(Path::new("/dev/full"), b"x").is_err());
        assert!(!fs::metadata("/dev/full").unwrap().is_file());
    }

    #[test]
    fn a_killed_writers_temporary_is_removed_by_the_next_write() {
        let d = scratch("stale");
        // no process has this pid (above the kernel's pid_max)
        let stale = temporary(&d, "out.csv", 4_999_999);
        fs::write(&stale, "half").unwrap();
        atomic_write(&d.join("out.csv"), b"whole").unwrap();
        let names: Vec<_> = fs::read_dir(&d)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, ["out.csv"], "{names:?}");
        fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn atomic_write_replaces_whole_files_and_leaves_no_temporaries() {
        let dir = std::env::temp_dir().join(format!("hypoid-aw-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("out.csv");
        atomic_write(&f, b"old").unwrap();
        atomic_write(&f, b"new content").unwrap();
        assert_eq!(std::fs::read_to_string(&f).unwrap(), "new content");
        let names: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 1, "{names:?}");
        // a folder that does not exist: an error, and nothing written
        assert!(atomic_write(&dir.join("no/such/out.csv"), b"x").is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
