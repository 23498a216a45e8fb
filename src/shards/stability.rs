//! Stability's shards joined: each shard holds the frequencies K, K+N, …
//! of one grid, every one computed as one run computes it (the same box,
//! samples and branches), so the joined file is the rows put back in ω
//! order, byte for byte the file of one run.

use super::{Part, grid_of, lines};
use hypoid_core::map::ReadError;

/// The merged stability file from the checked parts, shard `k` at index `k`.
pub fn join(parts: &[Part], n: usize) -> Result<String, ReadError> {
    let grid = grid_of(&parts[0], "omega")?;
    let len = grid.len();
    let mut rows: Vec<(usize, &String)> = Vec::new();
    for (k, part) in parts.iter().enumerate() {
        for (r, line) in part.rows.iter().enumerate() {
            let bad = |why: String| ReadError::at(r + 1, why).in_file(&part.name);
            let first = line.split(',').next().unwrap_or_default();
            let w: f64 = first
                .parse()
                .map_err(|_| bad(format!("omega `{first}` is not a number")))?;
            let i = ((w - grid.from) / grid.step).round();
            let fits = i >= 0.0
                && (i as usize) < len
                && (grid.omega(i as usize) - w).abs() <= 1e-9 * w.abs().max(1.0);
            if !fits {
                return Err(bad(format!("ω = {w} is not a frequency of the grid")));
            }
            let i = i as usize;
            if i % n != k {
                return Err(bad(format!(
                    "ω = {w} is not one of shard {k}/{n}'s frequencies: was its shard line changed?"
                )));
            }
            rows.push((i, line));
        }
    }
    // (stable: the rows of one ω keep their order)
    rows.sort_by_key(|(i, _)| *i);
    let mut out = lines(&parts[0].shared);
    out += &lines(std::slice::from_ref(&parts[0].header));
    for (_, l) in rows {
        out += l;
        out.push('\n');
    }
    Ok(out)
}
