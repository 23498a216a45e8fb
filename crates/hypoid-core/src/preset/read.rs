//! Reading a preset (or a file it names): only a regular file of a sane
//! size (see [`crate::input`]), as UTF-8
//! (a byte-order mark is skipped), with the position of the first byte that
//! is not.

use super::locate::line_col;
use super::{PresetError, Problem};
use crate::input::{self, Kind};
use std::path::Path;

/// Largest preset file read: a case is a few hundred bytes.
pub const MAX_PRESET_BYTES: u64 = match Kind::Preset.limit() {
    Some(l) => l,
    None => u64::MAX,
};

fn problem(origin: &str, (line, col): (usize, usize), message: String) -> PresetError {
    PresetError {
        origin: origin.to_string(),
        problems: vec![Problem { line, col, message }],
    }
}

/// The text of the file at `path`, read as a `kind` (a preset, a mesh table,
/// a config file: see [`crate::input`]); `origin` names it in errors.
pub fn read_text(path: &Path, origin: &str, kind: Kind) -> Result<String, PresetError> {
    let bytes = input::read(path, kind).map_err(|e| problem(origin, (0, 0), e.0))?;
    decode(&bytes, origin)
}

/// Preset bytes as text: a byte-order mark skipped, the first byte that is
/// not UTF-8 reported at its line:col.
pub fn decode(bytes: &[u8], origin: &str) -> Result<String, PresetError> {
    let body = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    match std::str::from_utf8(body) {
        Ok(t) => Ok(lone_cr_as_lf(t)),
        Err(e) => {
            let good = std::str::from_utf8(&body[..e.valid_up_to()]).unwrap_or("");
            let at = line_col(good, good.len());
            Err(problem(origin, at, "not UTF-8 text from here on".into()))
        }
    }
}

/// Old Mac line ends (a CR alone) as LF, byte for byte, so that RON's
/// positions and ours count lines as an editor does.
fn lone_cr_as_lf(t: &str) -> String {
    let mut out = String::with_capacity(t.len());
    let mut chars = t.chars().peekable();
    while let Some(c) = chars.next() {
        out.push(if c == '\r' && chars.peek() != Some(&'\n') {
            '\n'
        } else {
            c
        });
    }
    out
}
