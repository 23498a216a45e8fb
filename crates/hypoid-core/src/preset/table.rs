//! A mesh table: the mesh parameters sampled over one mesh cycle (a loaded
//! tooth contact analysis' output, say), turned into the Fourier series the
//! model takes. Columns `lambda_p`, `lambda_g`, `k1`, `k2` are in any unit
//! (each is divided by its mean, as λ̃ = λ/λm and k̃ = k/km); `e` is in units
//! of b. Rows are equally spaced over one cycle, the cycle's end left out
//! (a last row equal to the first, to 1e-9, is the cycle's end: dropped). Other columns (an angle, say)
//! are ignored.

use crate::harmonics::MAX_HARMONIC;
use crate::model::Params;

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

/// The columns the table gives.
pub fn columns(text: &str) -> Result<Vec<&'static str>, String> {
    let mut r = csv::Reader::from_reader(text.as_bytes());
    let head = r.headers().map_err(|e| format!("line 1: {e}"))?.clone();
    Ok(COLUMNS
        .iter()
        .map(|c| c.0)
        .filter(|c| head.iter().any(|h| h.trim() == *c))
        .collect())
}

/// Sets the series of every column the table `text` gives in `params`;
/// `name` names the table in errors, with the line.
pub fn apply(params: &mut Params, text: &str, name: &str) -> Result<(), String> {
    let mut r = csv::Reader::from_reader(text.as_bytes());
    let head = r
        .headers()
        .map_err(|e| format!("{name}: line 1: {e}"))?
        .clone();
    let index: Vec<(usize, usize)> = COLUMNS
        .iter()
        .enumerate()
        .filter_map(|(c, (col, _, _))| head.iter().position(|h| h.trim() == *col).map(|i| (c, i)))
        .collect();
    if index.is_empty() {
        return Err(format!(
            "{name}: no column named lambda_p, lambda_g, e, k1 or k2"
        ));
    }
    let mut samples: Vec<Vec<f64>> = vec![Vec::new(); COLUMNS.len()];
    for (row, rec) in r.records().enumerate() {
        let line = row + 2;
        let rec = rec.map_err(|e| format!("{name}: line {line}: {e}"))?;
        for &(c, i) in &index {
            let cell = rec.get(i).unwrap_or("").trim();
            let v = cell
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    format!(
                        "{name}: line {line}: {} `{cell}` is not a finite number",
                        COLUMNS[c].0
                    )
                })?;
            samples[c].push(v);
        }
    }
    for &(c, _) in &index {
        let mut x = std::mem::take(&mut samples[c]);
        // a closed cycle (its end equal to its start, to rounding) counts
        // the point once
        let scale = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if x.len() > 2 && (x[0] - x[x.len() - 1]).abs() <= 1e-9 * scale {
            x.pop();
        }
        if x.len() < 3 {
            return Err(format!(
                "{name}: {}: {} samples; one cycle needs at least 3",
                COLUMNS[c].0,
                x.len()
            ));
        }
        let (col, amp_field, phase_field) = COLUMNS[c];
        let (mean, mut h) = fourier(&x);
        if col != "e" {
            if mean.abs() < 1e-300 {
                return Err(format!(
                    "{name}: {col}: its mean is 0; it cannot be normalized"
                ));
            }
            h.iter_mut().for_each(|(a, _)| *a /= mean);
        }
        let (a1, p1) = h.first().copied().unwrap_or((0.0, 0.0));
        params.set_text(amp_field, &a1.to_string())?;
        params.set_text(phase_field, &p1.to_string())?;
        let higher = h.get(1..).unwrap_or(&[]).to_vec();
        let hs = &mut params.harmonics;
        *match col {
            "lambda_p" => &mut hs.lambda_p,
            "lambda_g" => &mut hs.lambda_g,
            "e" => &mut hs.e,
            "k1" => &mut hs.k1,
            _ => &mut hs.k2,
        } = higher;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_direct_dft_recovers_known_harmonics() {
        let n = 64;
        let x: Vec<f64> = (0..n)
            .map(|k| {
                let th = 2.0 * std::f64::consts::PI * k as f64 / n as f64;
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
