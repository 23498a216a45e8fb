//! The one way an input file is opened: a regular file only, never a
//! device, FIFO or folder (which could block, or never end), with a size
//! bound that fits its kind, and messages that name the kind.
//!
//! The file is opened without blocking (a FIFO swapped in after the check
//! would otherwise hang the open) and checked again on the open handle.

use std::fmt;
use std::fs::{File, OpenOptions};
use std::io::Read;
use std::os::unix::fs::OpenOptionsExt;
use std::path::Path;

/// What a file is read as: its name in messages and its size bound.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Preset,
    MeshTable,
    Config,
    /// A map, a shard of one, or a partial map (read a line at a time).
    Map,
}

/// Largest line of a map read: a row's line is a few hundred bytes.
pub const MAX_MAP_LINE: usize = 1 << 16;

impl Kind {
    /// `a preset (a RON file)`: what the file should have been.
    pub fn what(self) -> &'static str {
        match self {
            Kind::Preset => "a preset (a RON file)",
            Kind::MeshTable => "a mesh table (a CSV file)",
            Kind::Config => "a config file (a RON file)",
            Kind::Map => "a map (a CSV file of `hypoid map`)",
        }
    }

    /// The kind's name alone, for sentences.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Preset => "preset",
            Kind::MeshTable => "mesh table",
            Kind::Config => "config file",
            Kind::Map => "map",
        }
    }

    /// Largest file read whole. A map is read a line at a time, each line
    /// bounded by [`MAX_MAP_LINE`], so its size is not bounded here.
    pub const fn limit(self) -> Option<u64> {
        match self {
            // a case is a few hundred bytes
            Kind::Preset | Kind::Config => Some(1 << 20),
            // a mesh period sampled finely: thousands of rows of 9 numbers
            Kind::MeshTable => Some(16 << 20),
            Kind::Map => None,
        }
    }
}

/// Why a file was not read; the message names the kind.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InputError(pub String);

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for InputError {}

fn refuse_kind(kind: Kind, m: &std::fs::Metadata) -> Result<(), InputError> {
    if m.is_file() {
        return Ok(());
    }
    let found = if m.is_dir() {
        "a folder"
    } else {
        "not a regular file (a device, FIFO or socket)"
    };
    Err(InputError(format!("{found}, not {}", kind.what())))
}

fn refuse_size(kind: Kind, len: u64) -> Result<(), InputError> {
    match kind.limit() {
        Some(limit) if len > limit => Err(InputError(format!(
            "{len} bytes, more than the limit of {limit} for a {}",
            kind.name()
        ))),
        _ => Ok(()),
    }
}

/// Opens `path` for reading as a `kind`: refused unless it is a regular
/// file within the kind's size bound. Returns the file and its length.
pub fn open(path: &Path, kind: Kind) -> Result<(File, u64), InputError> {
    let cannot = |e: std::io::Error| InputError(format!("cannot read: {e}"));
    // (stat first: opening a FIFO, even without blocking, is not needed)
    refuse_kind(kind, &std::fs::metadata(path).map_err(cannot)?)?;
    let file = OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NONBLOCK)
        .open(path)
        .map_err(cannot)?;
    let m = file.metadata().map_err(cannot)?;
    refuse_kind(kind, &m)?;
    refuse_size(kind, m.len())?;
    Ok((file, m.len()))
}

/// The whole of `path` as a `kind`, at most its size bound even if it grows
/// while read.
pub fn read(path: &Path, kind: Kind) -> Result<Vec<u8>, InputError> {
    let (file, len) = open(path, kind)?;
    let bound = kind.limit().unwrap_or(u64::MAX);
    let mut bytes = Vec::with_capacity(len.min(bound) as usize);
    file.take(bound.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|e| InputError(format!("cannot read: {e}")))?;
    refuse_size(kind, bytes.len() as u64)?;
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> std::path::PathBuf {
        let d = std::env::temp_dir().join(format!("hypoid-input-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn devices_fifos_and_folders_are_refused_at_once_naming_the_kind() {
        let d = scratch("kinds");
        let fifo = d.join("shard.csv");
        let made = std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap();
        assert!(made.success());
        let link = d.join("z.csv.partial");
        std::os::unix::fs::symlink("/dev/zero", &link).unwrap();
        for (path, kind) in [
            (Path::new("/dev/zero"), Kind::Map),
            (fifo.as_path(), Kind::Map),
            (link.as_path(), Kind::Map),
            (d.as_path(), Kind::MeshTable),
            (Path::new("/dev/zero"), Kind::Config),
        ] {
            let e = open(path, kind).unwrap_err().to_string();
            assert!(e.contains(kind.what()), "{}: {e}", path.display());
        }
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_file_over_its_kinds_bound_is_refused_and_one_within_it_read_whole() {
        let d = scratch("size");
        let f = d.join("big.ron");
        let limit = Kind::Config.limit().unwrap();
        std::fs::write(&f, vec![b' '; limit as usize + 1]).unwrap();
        let e = read(&f, Kind::Config).unwrap_err().to_string();
        assert!(
            e.contains("config file") && e.contains(&limit.to_string()),
            "{e}"
        );
        // the same bytes are within a mesh table's bound
        assert_eq!(read(&f, Kind::MeshTable).unwrap().len() as u64, limit + 1);
        std::fs::remove_dir_all(&d).unwrap();
    }
}
