//! Which rows of which files make a whole map: the checks of `merge` and
//! `--resume`, on the layouts of the files (no numerics, no I/O).

use super::{Layout, ReadError, SHARD_LINE, Shard, Span};

/// Bytes `start..end` of file `file`: one row of the merged map.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Piece {
    pub file: usize,
    pub start: u64,
    pub end: u64,
}

/// The `#` lines but the shard line: what every shard of one map shares.
fn shared(meta: &[String]) -> Vec<&String> {
    meta.iter().filter(|l| !l.starts_with(SHARD_LINE)).collect()
}

/// The first line where two files' `#` lines differ, for the message: the
/// key that differs and both values where the lines are JSON objects
/// (`# settings: {...}`), else both lines, cut.
fn first_difference(a: &[&String], b: &[&String]) -> String {
    let n = a.len().max(b.len());
    for i in 0..n {
        let (x, y) = (a.get(i), b.get(i));
        if x != y {
            if let (Some(x), Some(y)) = (x, y)
                && let Some(d) = json_difference(x, y)
            {
                return d;
            }
            let show = |l: Option<&&String>| l.map_or("(nothing)".to_string(), |l| cut(l, 100));
            return format!("`{}` against `{}`", show(x), show(y));
        }
    }
    String::new()
}

fn cut(text: &str, n: usize) -> String {
    let mut t: String = text.chars().take(n).collect();
    if text.chars().count() > n {
        t.push('…');
    }
    t
}

/// `settings.tol.rtol: 1e-8 against 1e-9` for two `# key: {json}` lines
/// with the same key.
fn json_difference(a: &str, b: &str) -> Option<String> {
    let (ka, ja) = a.strip_prefix("# ")?.split_once(": ")?;
    let (kb, jb) = b.strip_prefix("# ")?.split_once(": ")?;
    if ka != kb {
        return None;
    }
    let (va, vb): (serde_json::Value, serde_json::Value) = (
        serde_json::from_str(ja).ok()?,
        serde_json::from_str(jb).ok()?,
    );
    let (path, x, y) = differing(ka.to_string(), &va, &vb)?;
    let show = |v: Option<&serde_json::Value>| {
        v.map_or("(nothing)".to_string(), |v| cut(&v.to_string(), 60))
    };
    Some(format!("{path} is {} against {}", show(x), show(y)))
}

type Difference<'a> = (
    String,
    Option<&'a serde_json::Value>,
    Option<&'a serde_json::Value>,
);

/// The first key path where two JSON values differ.
fn differing<'a>(
    path: String,
    a: &'a serde_json::Value,
    b: &'a serde_json::Value,
) -> Option<Difference<'a>> {
    use serde_json::Value::Object;
    match (a, b) {
        _ if a == b => None,
        (Object(x), Object(y)) => {
            let only_y = y.keys().filter(|k| !x.contains_key(*k));
            x.keys()
                .chain(only_y)
                .find_map(|k| match (x.get(k), y.get(k)) {
                    (Some(p), Some(q)) => differing(format!("{path}.{k}"), p, q),
                    (p, q) if p != q => Some((format!("{path}.{k}"), p, q)),
                    _ => None,
                })
        }
        _ => Some((path, Some(a), Some(b))),
    }
}

/// The shard a file's `# shard: K/N` line names; `None` without one.
fn shard_of(name: &str, l: &Layout) -> Result<Option<Shard>, ReadError> {
    let Some(line) = l.meta.iter().find_map(|m| m.strip_prefix(SHARD_LINE)) else {
        return Ok(None);
    };
    Shard::parse(line).map(Some).map_err(|_| {
        ReadError::new(format!(
            "{name}: its `{SHARD_LINE}{line}` line is not K/N with K < N"
        ))
    })
}

/// Every file is a shard of one count, each shard once, each holding only
/// its own rows (a file whose shard line was changed or removed is refused).
fn check_shards(names: &[String], layouts: &[Layout]) -> Result<(), ReadError> {
    if layouts.len() < 2 {
        return Ok(());
    }
    let mut seen: Vec<(Shard, &String)> = Vec::new();
    for (name, l) in names.iter().zip(layouts) {
        let Some(s) = shard_of(name, l)? else {
            return Err(ReadError::new(format!(
                "{name} has no `{SHARD_LINE}K/N` line: it is not a shard of a map (`hypoid map --shard K/N` writes one)"
            )));
        };
        if let Some((first, other)) = seen.first()
            && first.n != s.n
        {
            return Err(ReadError::new(format!(
                "{name} is shard {}/{} but {other} is one of {} shards",
                s.k, s.n, first.n
            )));
        }
        if let Some((_, other)) = seen.iter().find(|(t, _)| t.k == s.k) {
            return Err(ReadError::new(format!(
                "the rows of shard {}/{} are doubled: in {other} and in {name}",
                s.k, s.n
            )));
        }
        for span in &l.rows {
            if let Some(r) = l.axis.row_of(span.y)
                && r % s.n != s.k
            {
                return Err(ReadError::new(format!(
                    "{name}: the row {} is not one of shard {}/{}'s (rows {}, {} + {}, …): was its `{SHARD_LINE}` line changed?",
                    row_name(l, span.y),
                    s.k,
                    s.n,
                    s.k,
                    s.k,
                    s.n
                )));
            }
        }
        seen.push((s, name));
    }
    Ok(())
}

fn row_name(l: &Layout, y: f64) -> String {
    format!("{} = {y}", l.axis.param.name())
}

/// The pieces of the merged map, row by row, from files that must share
/// their `#` lines (program, parameters, axes, settings) and column names,
/// hold every row of the map once, and end whole.
pub fn plan_merge(names: &[String], layouts: &[Layout]) -> Result<Vec<Piece>, ReadError> {
    let Some(first) = layouts.first() else {
        return Err(ReadError::new("no shard files given"));
    };
    let base = shared(&first.meta);
    for (name, l) in names.iter().zip(layouts).skip(1) {
        let m = shared(&l.meta);
        if m != base {
            return Err(ReadError::new(format!(
                "{name} is a part of another map than {}: {}",
                names[0],
                first_difference(&m, &base)
            )));
        }
        if l.header != first.header {
            return Err(ReadError::new(format!(
                "{name} has other columns than {}",
                names[0]
            )));
        }
    }
    check_shards(names, layouts)?;
    let rows = first.axis.len();
    let mut at: Vec<Option<(usize, Span)>> = vec![None; rows];
    for (f, (name, l)) in names.iter().zip(layouts).enumerate() {
        if let Some(p) = &l.partial {
            return Err(ReadError::new(format!(
                "{name} ends in the middle of the row {} ({} lines): its run was interrupted; finish it with --resume",
                row_name(l, p.y),
                p.lines
            )));
        }
        for s in &l.rows {
            let Some(r) = l.axis.row_of(s.y) else {
                return Err(ReadError::new(format!(
                    "{name}: the row {} is not on the map's axis {}",
                    row_name(l, s.y),
                    l.axis.spec()
                )));
            };
            if let Some((g, _)) = at[r] {
                return Err(ReadError::new(format!(
                    "the row {} is doubled: in {} and in {name}",
                    row_name(l, s.y),
                    names[g]
                )));
            }
            at[r] = Some((f, *s));
        }
    }
    let missing: Vec<usize> = (0..rows).filter(|&r| at[r].is_none()).collect();
    if !missing.is_empty() {
        let some: Vec<String> = missing
            .iter()
            .take(5)
            .map(|&r| first.axis.value(r).to_string())
            .collect();
        // the shards they belong to, where the files say how many there are
        let n = first.meta.iter().find_map(|l| {
            let (_, n) = l.strip_prefix(SHARD_LINE)?.split_once('/')?;
            n.parse::<usize>().ok().filter(|&n| n > 0)
        });
        let whose = match n {
            Some(n) => {
                let mut ks: Vec<usize> = missing.iter().map(|r| r % n).collect();
                ks.sort_unstable();
                ks.dedup();
                let list: Vec<String> = ks.iter().map(|k| format!("{k}/{n}")).collect();
                match list.len() {
                    1 => format!("is shard {}", list[0]),
                    _ => format!("are shards {}", list.join(", ")),
                }
            }
            None => "is a shard".into(),
        };
        return Err(ReadError::new(format!(
            "{} of {rows} rows are in no file ({} = {}{}): {whose} missing or unfinished?",
            missing.len(),
            first.axis.param.name(),
            some.join(", "),
            if missing.len() > 5 { ", …" } else { "" }
        )));
    }
    Ok(at
        .into_iter()
        .flatten()
        .map(|(file, s)| Piece {
            file,
            start: s.start,
            end: s.end,
        })
        .collect())
}

/// How much of an interrupted file `--resume` keeps: the number of rows of
/// `expected` (this run's rows, in order) it holds whole, and the byte
/// length to cut it to. Refused when the file is a part of another map.
pub fn resume_point(
    l: &Layout,
    meta: &[String],
    header: &str,
    expected: &[usize],
) -> Result<(usize, u64), ReadError> {
    let want: Vec<&String> = meta.iter().collect();
    let have: Vec<&String> = l.meta.iter().collect();
    if have != want {
        return Err(ReadError::new(format!(
            "it was written for another map: {}",
            first_difference(&have, &want)
        )));
    }
    if l.header != header {
        return Err(ReadError::new("its columns are not this program's"));
    }
    for (i, s) in l.rows.iter().enumerate() {
        if expected.get(i).map(|&r| l.axis.value(r)) != Some(s.y) {
            return Err(ReadError::new(format!(
                "its row {} is not the one this run writes there",
                row_name(l, s.y)
            )));
        }
    }
    Ok((l.rows.len(), l.complete))
}
