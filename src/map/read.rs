//! Reading a map file (a shard, a partial map, a finished one) with the one
//! input reader: a regular file only, each line bounded, each row checked
//! against the map's columns and axes; errors at `FILE:LINE`.

use hypoid_core::input::{self, Kind};
use hypoid_core::map::{Layout, ReadError, read_layout};
use std::fs::File;
use std::io::{BufReader, Read};
use std::path::Path;

/// Opens a map file for reading; the message names it.
pub fn open(path: &Path) -> Result<(File, u64), ReadError> {
    input::open(path, Kind::Map).map_err(|e| ReadError::new(e.to_string()).in_file(path.display()))
}

/// The layout of the map file at `path` and its length in bytes.
pub fn layout(path: &Path) -> Result<(Layout, u64), ReadError> {
    let (f, len) = open(path)?;
    let l = read_layout(BufReader::new(f)).map_err(|e| e.in_file(path.display()))?;
    Ok((l, len))
}

/// Whether the file at `path` holds no more than a beginning of `head`:
/// a run killed before its column names were written.
pub fn is_start_of(path: &Path, head: &str) -> bool {
    let Ok((f, len)) = open(path) else {
        return false;
    };
    let mut bytes = Vec::new();
    len <= head.len() as u64
        && f.take(head.len() as u64).read_to_end(&mut bytes).is_ok()
        && head.as_bytes().starts_with(&bytes)
}
