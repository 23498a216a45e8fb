//! Where a map's rows go as they are solved: standard output, a device, or
//! a regular file by way of its `.partial` (see [`PartialFile`]), which
//! [`crate::files`] records for a signal's note.

use crate::error::CliError;
use crate::files::{PartialFile, partial_paths, writing_partial as writing};
use crate::map::read;
use hypoid_core::map::{Layout, ReadError, resume_point};
use std::fs::{self, File};
use std::io::{ErrorKind, Write};
use std::path::{Path, PathBuf};

pub enum Sink {
    Stdout,
    /// A character device or a FIFO, written in place.
    Device(File),
    File(PartialFile),
}

/// What is kept of an interrupted run, and how to go on.
fn resumable(partial: &Path) -> String {
    format!(
        "the rows done are kept in {}: the same command with --resume continues it",
        partial.display()
    )
}

/// For a handler of SIGTERM or SIGINT: the note to print when a map is
/// being written to `partial`.
pub fn interrupted_note(partial: &Path) -> String {
    format!("hypoid map: stopped; {}", resumable(partial))
}

/// Whether the reader is still there.
#[derive(Debug, PartialEq, Eq)]
pub enum Flow {
    Go,
    /// Standard output's reader has gone (`| head`): stop quietly.
    Gone,
}

fn other(what: &Path, e: &std::io::Error) -> CliError {
    CliError::Other(format!("cannot write {}: {e}", what.display()))
}

/// Where `-o` points: `None` and `-` are standard output.
pub enum Target<'a> {
    Stdout,
    Device(&'a Path),
    Regular(&'a Path),
}

pub fn target(output: Option<&Path>) -> Result<Target<'_>, CliError> {
    let Some(path) = output.filter(|p| p.as_os_str() != "-") else {
        return Ok(Target::Stdout);
    };
    match fs::metadata(path) {
        Ok(m) if m.is_dir() => Err(CliError::Input(format!(
            "-o {}: is a folder",
            path.display()
        ))),
        Ok(m) if !m.is_file() => Ok(Target::Device(path)),
        _ => Ok(Target::Regular(path)),
    }
}

impl Sink {
    pub fn put(&mut self, text: &str) -> Result<Flow, CliError> {
        match self {
            Sink::Stdout => {
                let mut out = std::io::stdout().lock();
                match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
                    Err(e) if e.kind() == ErrorKind::BrokenPipe => Ok(Flow::Gone),
                    Err(e) => Err(CliError::Other(format!(
                        "cannot write to standard output: {e}"
                    ))),
                    Ok(()) => Ok(Flow::Go),
                }
            }
            Sink::Device(f) => f
                .write_all(text.as_bytes())
                .map(|()| Flow::Go)
                .map_err(|e| CliError::Other(format!("cannot write the output device: {e}"))),
            Sink::File(p) => p.append(text).map(|()| Flow::Go).map_err(|e| {
                CliError::Other(format!(
                    "cannot write the map: {e}; {}",
                    resumable(p.partial())
                ))
            }),
        }
    }

    /// Renames a file's `.partial` over it; the path written, if a file.
    pub fn finish(self) -> Result<Option<PathBuf>, CliError> {
        match self {
            Sink::File(p) => {
                let partial = p.partial().to_path_buf();
                let done = p.finish().map(Some).map_err(|e| {
                    CliError::Other(format!(
                        "cannot finish the map: {e}; {}",
                        resumable(&partial)
                    ))
                });
                writing(None);
                done
            }
            Sink::Device(mut f) => f
                .flush()
                .map(|()| None)
                .map_err(|e| CliError::Other(format!("cannot write the output device: {e}"))),
            Sink::Stdout => Ok(None),
        }
    }
}

/// A map file's layout; `None` where nothing is there.
fn layout_of(path: &Path) -> Option<Result<(Layout, u64), ReadError>> {
    fs::symlink_metadata(path).ok()?;
    Some(read::layout(path))
}

/// What a run to a regular file starts from.
pub enum Start {
    /// The target already holds this whole map: nothing to do.
    Whole,
    /// A sink, the rows already in it, and whether the head is written.
    From(Sink, usize, bool),
}

/// Opens a regular file's `.partial`: afresh, or with `resume`, keeping
/// the whole rows an earlier run of this very map left.
pub fn open_file(
    path: &Path,
    resume: bool,
    head: &str,
    meta: &[String],
    header: &str,
    rows: &[usize],
) -> Result<Start, CliError> {
    let (target, partial) = partial_paths(path).map_err(|e| other(path, &e))?;
    // before anything is read: a second run of the same -o is refused
    let lock = PartialFile::lock(&target).map_err(|e| other(path, &e))?;
    let show = |p: &Path| p.display().to_string();
    if resume {
        if let Some(Ok((l, len))) = layout_of(&target)
            && l.partial.is_none()
            && l.complete == len
            && resume_point(&l, meta, header, rows) == Ok((rows.len(), len))
        {
            return Ok(Start::Whole);
        }
        match layout_of(&partial) {
            // killed before the column names were written: nothing to keep
            Some(Err(_)) if read::is_start_of(&partial, head) => {}
            Some(Err(e)) => {
                return Err(CliError::Input(format!(
                    "--resume: {e}: not a map this run can continue; remove it, or drop --resume to start over"
                )));
            }
            Some(Ok((l, _))) => {
                let (done, keep) = resume_point(&l, meta, header, rows).map_err(|e| {
                    CliError::Input(format!(
                        "--resume: {} cannot be continued: {e}; remove it, or drop --resume to start over",
                        show(&partial)
                    ))
                })?;
                crate::out::stderr(&format!(
                    "resuming {}: {done} of {} rows were done",
                    show(&partial),
                    rows.len()
                ));
                let f =
                    PartialFile::resume(&target, keep, lock).map_err(|e| other(&partial, &e))?;
                writing(Some(f.partial()));
                return Ok(Start::From(Sink::File(f), done, true));
            }
            None => crate::out::stderr(&format!(
                "--resume: no earlier run ({} does not exist): starting",
                show(&partial)
            )),
        }
    } else if partial.exists() {
        crate::out::stderr(&format!(
            "warning: starting over in {}, which an unfinished run left (--resume continues one)",
            show(&partial)
        ));
    }
    let f = PartialFile::create(&target, lock).map_err(|e| other(&partial, &e))?;
    writing(Some(f.partial()));
    Ok(Start::From(Sink::File(f), 0, false))
}
