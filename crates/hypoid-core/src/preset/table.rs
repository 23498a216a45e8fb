//! A mesh table: the mesh parameters sampled over one mesh cycle (a loaded
//! tooth contact analysis' output, say), turned into the Fourier series the
//! model takes. Columns `lambda_p`, `lambda_g`, `k1`, `k2` are in any unit
//! (each is divided by its mean, as λ̃ = λ/λm and k̃ = k/km); `e` is in units
//! of b. Rows are equally spaced over one cycle, the cycle's end left out
//! (a last row equal to the first, to 1e-9, is the cycle's end: dropped). Other columns (an angle, say)
//! are ignored; a column is given once. Every error names its place in the
//! table as `table:line:col`: the cell, or the header of the column whose
//! series is refused (by the parameters' own bounds).

use crate::harmonics::MAX_HARMONIC;
use crate::model::Params;
use crate::param::ParamId;

/// (amplitude field, phase field) of j = 1 for each column.
pub const COLUMNS: [(&str, &str, &str); 5] = [
    ("lambda_p", "lambda_pa", "phi_p"),
    ("lambda_g", "lambda_ga", "phi_g"),
    ("e", "ea", "phi_e"),
    ("k1", "k1a", "phi_k1"),
    ("k2", "k2a", "phi_k2"),
];

/// The mean and the harmonics j = 1 … J of equally spaced samples of one
/// period, as (amplitude, phase in units of π) of a·cos(jθ + φ): a direct
/// DFT (at most a few thousand samples and 16 harmonics).
pub fn fourier(x: &[f64]) -> (f64, Vec<(f64, f64)>) {
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let top = (n.saturating_sub(1) / 2).min(MAX_HARMONIC);
    let mut out = Vec::with_capacity(top);
    for j in 1..=top {
        let (mut re, mut im) = (0.0, 0.0);
        for (k, v) in x.iter().enumerate() {
            let th = 2.0 * std::f64::consts::PI * (j * k) as f64 / n as f64;
            re += v * th.cos();
            im += v * th.sin();
        }
        // x = Σ a cos(jθ + φ) gives Σ x e^{ijθ} = (n/2) a e^{−iφ}
        let amp = 2.0 * re.hypot(im) / n as f64;
        let phase = (-im).atan2(re) / std::f64::consts::PI;
        out.push((amp, phase));
    }
    // trailing harmonics that are rounding noise say nothing
    let scale = x.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1e-300);
    while out.last().is_some_and(|(a, _)| *a < 1e-12 * scale) {
        out.pop();
    }
    (mean, out)
}

/// A place in the table, as `name:line:col` (1-based, in characters).
fn at(name: &str, text: &str, byte: usize) -> String {
    let (line, col) = super::locate::line_col(text, byte);
    format!("{name}:{line}:{col}")
}

/// Why a table was refused, and where: `table:line:col` of the cell or of
/// the header of the column refused.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{place}: {why}")]
pub struct TableError {
    pub place: String,
    pub why: String,
}

/// The table `name` refused at byte `byte` of its `text`.
fn refused(name: &str, text: &str, byte: usize, why: impl Into<String>) -> TableError {
    TableError {
        place: at(name, text, byte),
        why: why.into(),
    }
}

/// Byte offsets of the fields of the record that starts at `start`: after
/// its leading blanks, as the user sees where a value begins (quotes as
/// CSV reads them, a doubled quote inside a quoted field kept in it).
fn field_starts(text: &str, start: usize) -> Vec<usize> {
    let b = text.as_bytes();
    let blanks = |i: usize| {
        i + b[i..]
            .iter()
            .take_while(|c| matches!(c, b' ' | b'\t'))
            .count()
    };
    let mut starts = vec![blanks(start)];
    let (mut i, mut quoted) = (start, false);
    while i < b.len() {
        match b[i] {
            b'"' if quoted && b.get(i + 1) == Some(&b'"') => i += 1,
            b'"' => quoted = !quoted,
            b',' if !quoted => starts.push(blanks(i + 1)),
            b'\n' | b'\r' if !quoted => break,
            _ => {}
        }
        i += 1;
    }
    starts
}

/// A cell as the user wrote it, control characters escaped (a NUL shows as
/// `\u{0}`, not as nothing).
fn shown(cell: &str) -> String {
    cell.chars()
        .map(|c| {
            if c.is_control() {
                c.escape_default().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

/// The columns the table gives, each with the byte offset of its header;
/// `name` names the table in errors. A column given twice is refused at
/// the second.
pub fn columns(text: &str, name: &str) -> Result<Vec<(&'static str, usize)>, TableError> {
    let mut r = csv::Reader::from_reader(text.as_bytes());
    let head = r
        .headers()
        .map_err(|e| refused(name, text, 0, e.to_string()))?
        .clone();
    let starts = field_starts(text, 0);
    let mut out: Vec<(&'static str, usize)> = Vec::new();
    for (i, h) in head.iter().enumerate() {
        let Some(&(col, _, _)) = COLUMNS.iter().find(|c| h.trim() == c.0) else {
            continue;
        };
        let here = starts.get(i).copied().unwrap_or(0);
        if let Some((_, first)) = out.iter().find(|(c, _)| *c == col) {
            let (_, first_col) = super::locate::line_col(text, *first);
            return Err(refused(
                name,
                text,
                here,
                format!("column {col} is given twice (first at column {first_col}): give it once"),
            ));
        }
        out.push((col, here));
    }
    Ok(out)
}

/// Sets the series of every column the table `text` gives in `params`;
/// `name` names the table in errors, with the line and column of the cell
/// or the column's header.
pub fn apply(params: &mut Params, text: &str, name: &str) -> Result<(), TableError> {
    let given = columns(text, name)?;
    if given.is_empty() {
        return Err(refused(
            name,
            text,
            0,
            "no column named lambda_p, lambda_g, e, k1 or k2",
        ));
    }
    let mut r = csv::Reader::from_reader(text.as_bytes());
    // (read once already by `columns`)
    let head = r
        .headers()
        .map_err(|e| refused(name, text, 0, e.to_string()))?
        .clone();
    // (column of COLUMNS, field index in a record, header offset)
    let index: Vec<(usize, usize, usize)> = given
        .iter()
        .map(|&(col, byte)| {
            let c = COLUMNS.iter().position(|x| x.0 == col).unwrap_or(0);
            let i = head.iter().position(|h| h.trim() == col).unwrap_or(0);
            (c, i, byte)
        })
        .collect();
    let mut samples: Vec<Vec<f64>> = vec![Vec::new(); COLUMNS.len()];
    for rec in r.records() {
        let rec = rec.map_err(|e| {
            let byte = e.position().map_or(0, |p| p.byte() as usize);
            refused(name, text, byte.min(text.len()), e.to_string())
        })?;
        let start = rec.position().map_or(0, |p| p.byte() as usize);
        let starts = field_starts(text, start.min(text.len()));
        for &(c, i, _) in &index {
            let cell = rec.get(i).unwrap_or("");
            let Some(v) = cell.trim().parse::<f64>().ok().filter(|v| v.is_finite()) else {
                let byte = starts.get(i).copied().unwrap_or(start);
                return Err(refused(
                    name,
                    text,
                    byte,
                    format!(
                        "column {}: `{}` is not a finite number",
                        COLUMNS[c].0,
                        shown(cell)
                    ),
                ));
            };
            samples[c].push(v);
        }
    }
    for &(c, _, byte) in &index {
        let here = |why: String| refused(name, text, byte, why);
        let mut x = std::mem::take(&mut samples[c]);
        // a closed cycle (its end equal to its start, to rounding) counts
        // the point once
        let scale = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if x.len() > 2 && (x[0] - x[x.len() - 1]).abs() <= 1e-9 * scale {
            x.pop();
        }
        let col = COLUMNS[c].0;
        if x.len() < 3 {
            return Err(here(format!(
                "column {col}: {} samples; one cycle needs at least 3",
                x.len()
            )));
        }
        let (mean, mut h) = fourier(&x);
        if col != "e" {
            // (a stiffness or a radius: divided by its mean, which is one)
            if mean.is_nan() || mean <= 1e-300 {
                return Err(here(format!(
                    "column {col}: its mean is {}; a stiffness or a radius has a mean > 0",
                    crate::violation::short(mean)
                )));
            }
            for (a, _) in &mut h {
                *a /= mean;
            }
        }
        let (a1, p1) = h.first().copied().unwrap_or((0.0, 0.0));
        let higher = h.get(1..).unwrap_or(&[]).to_vec();
        // what the column makes of the parameters, checked on their own
        // bounds before they are taken
        let mut probe = Params::default();
        set_series(&mut probe, c, (a1, p1), &higher);
        if let Err(v) = probe.validate() {
            let why = crate::violation::Violation::joined(&v);
            return Err(here(format!("column {col} gives {why}")));
        }
        set_series(params, c, (a1, p1), &higher);
    }
    Ok(())
}

/// Sets column `c`'s series: j = 1 as its amplitude and phase fields, the
/// higher ones as its harmonics.
fn set_series(params: &mut Params, c: usize, (a1, p1): (f64, f64), higher: &[(f64, f64)]) {
    let (col, amp_field, phase_field) = COLUMNS[c];
    for (field, v) in [(amp_field, a1), (phase_field, p1)] {
        // (every field of COLUMNS is a parameter: tested below)
        if let Some(id) = ParamId::parse(field) {
            params.set(id, v);
        }
    }
    let hs = &mut params.harmonics;
    *match col {
        "lambda_p" => &mut hs.lambda_p,
        "lambda_g" => &mut hs.lambda_g,
        "e" => &mut hs.e,
        "k1" => &mut hs.k1,
        _ => &mut hs.k2,
    } = higher.to_vec();
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A column sets the j = 1 amplitude and phase of a series of the
    /// model (docs/MODEL.md): each is a parameter.
    #[test]
    fn every_column_names_two_parameters() {
        for (col, amp, phase) in COLUMNS {
            assert!(ParamId::parse(amp).is_some(), "{col}: {amp}");
            assert!(ParamId::parse(phase).is_some(), "{col}: {phase}");
        }
    }

    /// A refusal says where, then why, as the strings before it did.
    #[test]
    fn a_refused_table_names_the_cell() {
        let text = "k1,k2\n1,2\n1,x\n1,2\n";
        let e = apply(&mut Params::default(), text, "t.csv").unwrap_err();
        assert_eq!(e.place, "t.csv:3:3");
        assert_eq!(
            e.to_string(),
            "t.csv:3:3: column k2: `x` is not a finite number"
        );
    }

    #[test]
    fn a_direct_dft_recovers_known_harmonics() {
        let n = 64;
        let x: Vec<f64> = (0..n)
            .map(|k| {
                let th = 2.0 * std::f64::consts::PI * f64::from(k) / f64::from(n);
                3.0 + 0.5 * (th - 0.57 * std::f64::consts::PI).cos()
                    + 0.2 * (3.0 * th + 0.3 * std::f64::consts::PI).cos()
            })
            .collect();
        let (mean, h) = fourier(&x);
        assert!((mean - 3.0).abs() < 1e-12);
        assert_eq!(h.len(), 3, "{h:?}");
        assert!((h[0].0 - 0.5).abs() < 1e-12 && (h[0].1 + 0.57).abs() < 1e-12);
        assert!(h[1].0 < 1e-12);
        assert!((h[2].0 - 0.2).abs() < 1e-12 && (h[2].1 - 0.3).abs() < 1e-12);
    }
}
