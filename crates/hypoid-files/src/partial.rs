//! A long output written piece by piece under `<name>.partial` beside its
//! target, and renamed over the target once whole: the target is never
//! half-written, and a run that is killed leaves its whole pieces in the
//! `.partial` file for `--resume` to keep. Each piece is one `write` of its
//! whole text, so a kill leaves at most the last piece cut short, which the
//! reader of the file recognizes and cuts off. The writer holds the
//! target's lock (see [`super::lock`]) from before it reads the `.partial`
//! until the rename, so two runs never write one file.

use super::lock::Lock;
use std::fs::{self, File, OpenOptions};
use std::io::{self, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

pub struct PartialFile {
    target: PathBuf,
    partial: PathBuf,
    file: File,
    _lock: Lock,
}

/// The file written (a link's target) and its `.partial` beside it.
pub fn partial_paths(target: &Path) -> io::Result<(PathBuf, PathBuf)> {
    let target = match fs::symlink_metadata(target) {
        Ok(m) if m.file_type().is_symlink() => fs::canonicalize(target)?,
        _ => target.to_path_buf(),
    };
    let name = target
        .file_name()
        .ok_or_else(|| io::Error::new(io::ErrorKind::InvalidInput, "not a file path"))?;
    let mut partial = name.to_os_string();
    partial.push(".partial");
    Ok((target.clone(), target.with_file_name(partial)))
}

impl PartialFile {
    /// Takes the target's lock and checks that the user could write both
    /// the target and its `.partial`: what a run does before it reads or
    /// writes either.
    pub fn lock(target: &Path) -> io::Result<Lock> {
        let (target, partial) = partial_paths(target)?;
        super::write::writable(&target)?;
        super::write::writable(&partial)?;
        super::lock::lock(&target)
    }

    /// Starts afresh: an earlier `.partial` is emptied.
    pub fn create(target: &Path, lock: Lock) -> io::Result<PartialFile> {
        let (target, partial) = partial_paths(target)?;
        let file = File::create(&partial)?;
        Ok(PartialFile {
            target,
            partial,
            file,
            _lock: lock,
        })
    }

    /// Continues an earlier `.partial`, cut to its first `keep` bytes.
    pub fn resume(target: &Path, keep: u64, lock: Lock) -> io::Result<PartialFile> {
        let (target, partial) = partial_paths(target)?;
        let mut file = OpenOptions::new().write(true).open(&partial)?;
        file.set_len(keep)?;
        file.seek(SeekFrom::End(0))?;
        Ok(PartialFile {
            target,
            partial,
            file,
            _lock: lock,
        })
    }

    /// The `.partial` file being written.
    pub fn partial(&self) -> &Path {
        &self.partial
    }

    /// Appends one whole piece.
    pub fn append(&mut self, text: &str) -> io::Result<()> {
        self.file.write_all(text.as_bytes())
    }

    /// Flushes to disk and renames over the target, keeping the target's mode.
    pub fn finish(self) -> io::Result<PathBuf> {
        if let Ok(m) = fs::metadata(&self.target) {
            if !m.is_file() {
                return Err(io::Error::new(
                    io::ErrorKind::InvalidInput,
                    "the target is no longer a regular file",
                ));
            }
            self.file.set_permissions(m.permissions())?;
        }
        self.file.sync_all()?;
        fs::rename(&self.partial, &self.target)?;
        Ok(self.target)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_target_appears_only_whole_and_a_resumed_file_is_cut_to_what_it_keeps() {
        let d = std::env::temp_dir().join(format!("hypoid-partial-{}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        fs::create_dir_all(&d).unwrap();
        let target = d.join("map.csv");
        fs::write(&target, "old map").unwrap();
        let mut p = PartialFile::create(&target, PartialFile::lock(&target).unwrap()).unwrap();
        p.append("row 1\n").unwrap();
        p.append("row 2, cut sh").unwrap();
        drop(p);
        // killed here: the old map is untouched, the rows are in .partial
        assert_eq!(fs::read_to_string(&target).unwrap(), "old map");
        let partial = d.join("map.csv.partial");
        assert_eq!(
            fs::read_to_string(&partial).unwrap(),
            "row 1\nrow 2, cut sh"
        );
        let mut p = PartialFile::resume(&target, 6, PartialFile::lock(&target).unwrap()).unwrap();
        p.append("row 2\n").unwrap();
        p.finish().unwrap();
        assert_eq!(fs::read_to_string(&target).unwrap(), "row 1\nrow 2\n");
        assert!(!partial.exists());
        fs::remove_dir_all(&d).unwrap();
    }
}
