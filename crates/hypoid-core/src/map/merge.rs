//! Which rows of which files make a whole map: the checks of `merge` and
//! `--resume`, on the layouts of the files (no numerics, no I/O).

use super::{Layout, SHARD_LINE, Span};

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

/// The first line where two files' `#` lines differ, for the message.
fn first_difference(a: &[&String], b: &[&String]) -> String {
    let n = a.len().max(b.len());
    for i in 0..n {
        let (x, y) = (a.get(i), b.get(i));
        if x != y {
            let show = |l: Option<&&String>| {
                l.map_or("(nothing)".to_string(), |l| {
                    let mut t: String = l.chars().take(100).collect();
                    if l.chars().count() > 100 {
                        t.push('…');
                    }
                    t
                })
            };
            return format!("`{}` against `{}`", show(x), show(y));
        }
    }
    String::new()
}

fn row_name(l: &Layout, y: f64) -> String {
    format!("{} = {y}", l.axis.param.name())
}

/// The pieces of the merged map, row by row, from files that must share
/// their `#` lines (program, parameters, axes, settings) and column names,
/// hold every row of the map once, and end whole.
pub fn plan_merge(names: &[String], layouts: &[Layout]) -> Result<Vec<Piece>, String> {
    let Some(first) = layouts.first() else {
        return Err("no shard files given".into());
    };
    let base = shared(&first.meta);
    for (name, l) in names.iter().zip(layouts).skip(1) {
        let m = shared(&l.meta);
        if m != base {
            return Err(format!(
                "{name} is a part of another map than {}: {}",
                names[0],
                first_difference(&m, &base)
            ));
        }
        if l.header != first.header {
            return Err(format!("{name} has other columns than {}", names[0]));
        }
    }
    let rows = first.axis.len();
    let mut at: Vec<Option<(usize, Span)>> = vec![None; rows];
    for (f, (name, l)) in names.iter().zip(layouts).enumerate() {
        if let Some(p) = &l.partial {
            return Err(format!(
                "{name} ends in the middle of the row {} ({} lines): its run was interrupted; finish it with --resume",
                row_name(l, p.y),
                p.lines
            ));
        }
        for s in &l.rows {
            let Some(r) = l.axis.row_of(s.y) else {
                return Err(format!(
                    "{name}: the row {} is not on the map's axis {}",
                    row_name(l, s.y),
                    l.axis.spec()
                ));
            };
            if let Some((g, _)) = at[r] {
                return Err(format!(
                    "the row {} is doubled: in {} and in {name}",
                    row_name(l, s.y),
                    names[g]
                ));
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
                ks.dedup();
                ks.sort_unstable();
                ks.dedup();
                let ks: Vec<String> = ks.iter().map(|k| format!("{k}/{n}")).collect();
                format!("the rows of shard {}", ks.join(", "))
            }
            None => "a shard".into(),
        };
        return Err(format!(
            "{} of {rows} rows are in no file ({} = {}{}): is {whose} missing or unfinished?",
            missing.len(),
            first.axis.param.name(),
            some.join(", "),
            if missing.len() > 5 { ", …" } else { "" }
        ));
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
) -> Result<(usize, u64), String> {
    let want: Vec<&String> = meta.iter().collect();
    let have: Vec<&String> = l.meta.iter().collect();
    if have != want {
        return Err(format!(
            "it was written for another map: {}",
            first_difference(&have, &want)
        ));
    }
    if l.header != header {
        return Err("its columns are not this program's".into());
    }
    for (i, s) in l.rows.iter().enumerate() {
        if expected.get(i).map(|&r| l.axis.value(r)) != Some(s.y) {
            return Err(format!(
                "its row {} is not the one this run writes there",
                row_name(l, s.y)
            ));
        }
    }
    Ok((l.rows.len(), l.complete))
}
