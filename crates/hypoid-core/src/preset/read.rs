//! Reading a preset file: only a regular file of a sane size, as UTF-8
//! (a byte-order mark is skipped), with the position of the first byte that
//! is not.

use super::locate::line_col;
use super::{PresetError, Problem};
use std::io::Read;
use std::path::Path;

/// Largest preset file read: a case is a few hundred bytes.
pub const MAX_PRESET_BYTES: u64 = 1 << 20;

fn problem(origin: &str, (line, col): (usize, usize), message: String) -> PresetError {
    PresetError {
        origin: origin.to_string(),
        problems: vec![Problem { line, col, message }],
    }
}

/// The text of the preset file at `path`; `origin` names it in errors.
pub fn read_text(path: &Path, origin: &str) -> Result<String, PresetError> {
    let whole = |m: String| problem(origin, (0, 0), m);
    let meta = std::fs::metadata(path).map_err(|e| whole(format!("cannot read: {e}")))?;
    if !meta.is_file() {
        return Err(whole("not a regular file (a preset is a RON file)".into()));
    }
    if meta.len() > MAX_PRESET_BYTES {
        return Err(whole(format!(
            "{} bytes, more than the limit of {MAX_PRESET_BYTES} for a preset",
            meta.len()
        )));
    }
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(MAX_PRESET_BYTES + 1).read_to_end(&mut bytes))
        .map_err(|e| whole(format!("cannot read: {e}")))?;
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
