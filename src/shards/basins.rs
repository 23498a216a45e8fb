//! Basins' shards joined: the v rows interleaved back into grid order, the
//! attractors matched across shards and numbered once (those that attract
//! first, in the order the shards found them, then the listed unstable
//! orbits, as one run numbers them), each cell's label renumbered and the
//! fractions counted over the whole grid.

use super::same::{Identity, same};
use super::{Part, grid_of, lines};
use hypoid_core::export::ATTRACTOR_LINE;
use hypoid_core::map::ReadError;
use serde_json::Value;

/// An attractor of the merged file: its line's JSON (from the first shard
/// that found it) and identity.
struct Merged {
    value: Value,
    id: Identity,
    cells: usize,
}

/// Each shard's attractor lines parsed: (JSON, identity) in their id order.
fn attractors_of(part: &Part) -> Result<Vec<(Value, Identity)>, ReadError> {
    let mut out = Vec::new();
    for (i, a) in part.attractors.iter().enumerate() {
        let bad = || ReadError::new(format!("its attractor line {i} is not an attractor's JSON"));
        let v: Value = serde_json::from_str(a).map_err(|_| bad().in_file(&part.name))?;
        let id = Identity::of(&v).ok_or_else(|| bad().in_file(&part.name))?;
        if v.get("id").and_then(Value::as_u64) != Some(i as u64) {
            return Err(
                ReadError::new(format!("its attractor line {i} has another id"))
                    .in_file(&part.name),
            );
        }
        out.push((v, id));
    }
    Ok(out)
}

/// The merged basins file from the checked parts, shard `k` at index `k`.
pub fn join(parts: &[Part], n: usize) -> Result<String, ReadError> {
    let (p, v) = (grid_of(&parts[0], "p")?, grid_of(&parts[0], "v")?);
    let (np, nv) = (p.len(), v.len());
    // each shard's ids → merged ids, the attracting attractors first
    let mut merged: Vec<Merged> = Vec::new();
    let found: Vec<Vec<(Value, Identity)>> =
        parts.iter().map(attractors_of).collect::<Result<_, _>>()?;
    let mut ids: Vec<Vec<usize>> = found.iter().map(|l| vec![usize::MAX; l.len()]).collect();
    for attracting in [true, false] {
        for (k, list) in found.iter().enumerate() {
            for (i, (value, id)) in list.iter().enumerate() {
                if id.attracts() != attracting {
                    continue;
                }
                ids[k][i] = match merged.iter().position(|m| same(&m.id, id)) {
                    Some(j) => j,
                    None => {
                        merged.push(Merged {
                            value: value.clone(),
                            id: id.clone(),
                            cells: 0,
                        });
                        merged.len() - 1
                    }
                };
            }
        }
    }
    // the cells, row by row of the whole grid
    let mut cells = Vec::with_capacity(np * nv);
    for (k, part) in parts.iter().enumerate() {
        let rows = (k..nv).step_by(n).count();
        if part.rows.len() != rows * np {
            return Err(ReadError::new(format!(
                "{} holds {} cells, but shard {k}/{n} of a {np} × {nv} grid has {}: it is cut short or not of this grid",
                part.name,
                part.rows.len(),
                rows * np
            )));
        }
    }
    for r in 0..nv {
        let (part, j) = (&parts[r % n], r / n);
        for (i, line) in part.rows[j * np..(j + 1) * np].iter().enumerate() {
            cells.push(relabel(part, line, (r, i), &v, &ids[r % n], &mut merged)?);
        }
    }
    let total = cells.len().max(1) as f64;
    let mut out = lines(&parts[0].shared);
    for (j, m) in merged.iter_mut().enumerate() {
        let f = m.cells as f64 / total;
        if let Value::Object(o) = &mut m.value {
            o.insert("id".into(), j.into());
            o.insert("fraction".into(), f.into());
            o.insert("fraction_se".into(), (f * (1.0 - f) / total).sqrt().into());
        }
        out += &format!("{ATTRACTOR_LINE}{}\n", m.value);
    }
    out += &lines(std::slice::from_ref(&parts[0].header));
    out += &lines(&cells);
    Ok(out)
}

/// A cell's line with the merged id, checked to lie on row `r` of `v`.
fn relabel(
    part: &Part,
    line: &str,
    (r, i): (usize, usize),
    v: &hypoid_core::Grid,
    ids: &[usize],
    merged: &mut [Merged],
) -> Result<String, ReadError> {
    let bad =
        |why: String| ReadError::new(format!("cell {i} of row {r}: {why}")).in_file(&part.name);
    let fields: Vec<&str> = line.split(',').collect();
    let [p0, v0, label, _, _, _, periods] = fields[..] else {
        return Err(bad(format!(
            "`{line}` is not p0,v0,attractor,period,impact,f_rms,periods"
        )));
    };
    let at = v0
        .parse::<f64>()
        .map_err(|_| bad(format!("v0 `{v0}` is not a number")))?;
    if (at - v.omega(r)).abs() > 1e-9 * v.omega(r).abs().max(1.0) {
        return Err(bad(format!(
            "v0 = {at}, but row {r} of the grid is v = {}: was its shard line changed?",
            v.omega(r)
        )));
    }
    let label: i64 = label
        .parse()
        .map_err(|_| bad(format!("attractor `{label}` is not a whole number")))?;
    let Ok(local) = usize::try_from(label) else {
        // −1 (none within the budget), −2 (diverged): the same in every shard
        return Ok(line.to_string());
    };
    let j = *ids
        .get(local)
        .filter(|j| **j != usize::MAX)
        .ok_or_else(|| {
            bad(format!(
                "attractor {local} is not one of the file's attractors"
            ))
        })?;
    merged[j].cells += 1;
    // the attractor's columns as the merged file lists it (the shards'
    // refinements of one orbit may differ in the last digits)
    let a = &merged[j].value;
    let cell = |k: &str| match a.get(k) {
        Some(Value::String(s)) => s.clone(),
        Some(Value::Null) | None => String::new(),
        Some(x) => x.to_string(),
    };
    Ok(format!(
        "{p0},{v0},{j},{},{},{},{periods}",
        cell("period"),
        cell("impact"),
        cell("f_rms")
    ))
}
