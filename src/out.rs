//! Writing to standard output and standard error without panicking: a
//! closed pipe (`| head`) ends the output quietly, a full disk is an error
//! with a message, and a message that cannot be written is dropped (there is
//! nowhere left to report it).

use crate::error::CliError;
use std::io::{ErrorKind, Write};
use std::path::PathBuf;

/// Writes the output to `-o FILE` (`-` is standard output) or to standard
/// output; a file only ever whole.
pub fn emit(output: &Option<PathBuf>, text: &str) -> Result<(), CliError> {
    emit_with(output, |w| w.write_all(text.as_bytes()))
}

/// Writes `text` to standard output. `Ok` also when the reader has gone.
pub fn stdout(text: &str) -> Result<(), CliError> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() != ErrorKind::BrokenPipe => Err(CliError::Other(format!(
            "cannot write to standard output: {e}"
        ))),
        _ => Ok(()),
    }
}

/// One line to standard error, if it can be written.
pub fn stderr(line: &str) {
    let mut err = std::io::stderr().lock();
    let _ = writeln!(err, "{line}");
}

/// Streams the output to `-o FILE` (`-` is standard output) or to standard
/// output; a file only ever whole (see [`crate::files::atomic_write_with`]).
pub fn emit_with(
    output: &Option<PathBuf>,
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), CliError> {
    match output.as_ref().filter(|p| p.as_os_str() != "-") {
        Some(path) => Ok(crate::files::atomic_write_with(path, fill)?),
        None => {
            let mut out = std::io::stdout().lock();
            match fill(&mut out).and_then(|()| out.flush()) {
                Err(e) if e.kind() != ErrorKind::BrokenPipe => Err(CliError::Other(format!(
                    "cannot write to standard output: {e}"
                ))),
                _ => Ok(()),
            }
        }
    }
}
