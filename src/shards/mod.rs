//! The shards of `hypoid basins` and `hypoid stability` (`--shard K/N`),
//! checked and joined into the file one run writes: the `#` lines every
//! shard shares, each shard of one count once, none missing, each holding
//! only its own rows. Basins' attractors are numbered by each shard on its
//! own, so they are matched across shards and numbered once ([`same`]);
//! a stability file's ids are per ω and join as they are.
//!
//! (`hypoid map`'s shards are joined by [`hypoid_core::map::plan_merge`];
//! [`kind_of`] tells the files apart by their first line.)

mod basins;
mod same;
mod stability;

use hypoid_core::export::ATTRACTOR_LINE;
use hypoid_core::input::{self, MAX_MAP_LINE};
use hypoid_core::map::{ReadError, SHARD_LINE, Shard};
use std::io::{BufRead, BufReader, Read};
use std::path::Path;

/// What a shard file is of.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Basins,
    Stability,
}

/// The kind a file's first line names (`# hypoid 0.1.0 basins`); `None`
/// for anything else (a map's).
pub fn kind_of(first: &str) -> Option<Kind> {
    let rest = first.strip_prefix("# hypoid ")?;
    match rest.split_once(' ')?.1.trim_end() {
        "basins" => Some(Kind::Basins),
        "stability" => Some(Kind::Stability),
        _ => None,
    }
}

/// The kind of the file at `path`, from its first line.
pub fn kind_of_file(path: &Path) -> Result<Option<Kind>, ReadError> {
    let (f, _) = input::open(path, input::Kind::Map)
        .map_err(|e| ReadError::new(e.to_string()).in_file(path.display()))?;
    let mut first = String::new();
    // (a map's first line is short too: a bounded read is enough)
    let _ = BufReader::new(f.take(MAX_MAP_LINE as u64)).read_line(&mut first);
    Ok(kind_of(&first))
}

/// One shard file: its `#` lines and the lines after them.
struct Part {
    name: String,
    /// The `#` lines but the shard and attractor lines: what every shard
    /// of one run shares.
    shared: Vec<String>,
    attractors: Vec<String>,
    shard: Option<Shard>,
    header: String,
    rows: Vec<String>,
}

fn read(path: &Path) -> Result<Part, ReadError> {
    let name = path.display().to_string();
    let bytes = input::read(path, input::Kind::Map)
        .map_err(|e| ReadError::new(e.to_string()).in_file(&name))?;
    let text =
        String::from_utf8(bytes).map_err(|_| ReadError::new("not UTF-8 text").in_file(&name))?;
    let mut part = Part {
        name,
        shared: Vec::new(),
        attractors: Vec::new(),
        shard: None,
        header: String::new(),
        rows: Vec::new(),
    };
    let mut lines = text.lines().enumerate();
    for (i, l) in lines.by_ref() {
        if let Some(a) = l.strip_prefix(ATTRACTOR_LINE) {
            part.attractors.push(a.to_string());
        } else if let Some(s) = l.strip_prefix(SHARD_LINE) {
            part.shard = Some(Shard::parse(s).map_err(|_| {
                ReadError::at(i + 1, format!("`{l}` is not K/N with K < N")).in_file(&part.name)
            })?);
        } else if l.starts_with('#') {
            part.shared.push(l.to_string());
        } else {
            l.clone_into(&mut part.header);
            break;
        }
    }
    if part.header.is_empty() {
        return Err(ReadError::new("no column names: the file is cut short").in_file(&part.name));
    }
    part.rows = lines.map(|(_, l)| l.to_string()).collect();
    if !text.ends_with('\n') {
        return Err(ReadError::new("its last line is cut short").in_file(&part.name));
    }
    Ok(part)
}

/// The value of the shared `# key: value` line.
fn value<'a>(part: &'a Part, key: &str) -> Result<&'a str, ReadError> {
    let prefix = format!("# {key}: ");
    part.shared
        .iter()
        .find_map(|l| l.strip_prefix(&prefix))
        .ok_or_else(|| ReadError::new(format!("no `{prefix}` line")).in_file(&part.name))
}

/// `FROM:TO:STEP` before the ` (N nodes)` of a line's value.
fn grid_of(part: &Part, key: &str) -> Result<hypoid_core::Grid, ReadError> {
    let v = value(part, key)?;
    let spec = v.split_once(' ').map_or(v, |(s, _)| s);
    let bad = || ReadError::new(format!("`# {key}: {v}` is not FROM:TO:STEP")).in_file(&part.name);
    let n: Vec<f64> = spec
        .split(':')
        .map(|t| t.parse::<f64>().ok().filter(|x| x.is_finite()))
        .collect::<Option<_>>()
        .ok_or_else(bad)?;
    match n[..] {
        [from, to, step] if step > 0.0 && to >= from => Ok(hypoid_core::Grid { from, to, step }),
        _ => Err(bad()),
    }
}

/// The parts in shard order, checked to be every shard of one run once.
fn check(mut parts: Vec<Part>) -> Result<(Vec<Part>, usize), ReadError> {
    let first = &parts[0];
    for p in &parts[1..] {
        if let Some((a, b)) = first
            .shared
            .iter()
            .chain([&first.header])
            .zip(p.shared.iter().chain([&p.header]))
            .find(|(a, b)| a != b)
            .or_else(|| {
                (first.shared.len() != p.shared.len()).then_some((&first.header, &p.header))
            })
        {
            return Err(ReadError::new(format!(
                "{} and {} are not shards of one run: `{}` against `{}`",
                first.name,
                p.name,
                cut(a),
                cut(b)
            )));
        }
    }
    let mut n = None;
    for p in &parts {
        let Some(s) = p.shard else {
            return Err(ReadError::new(format!(
                "{} has no `{SHARD_LINE}K/N` line: it is not a shard (`--shard K/N` writes one)",
                p.name
            )));
        };
        match n {
            Some(n) if n != s.n => {
                return Err(ReadError::new(format!(
                    "{} is shard {}/{} but {} is one of {n} shards",
                    p.name, s.k, s.n, parts[0].name
                )));
            }
            _ => n = Some(s.n),
        }
    }
    let n = n.unwrap_or(1);
    parts.sort_by_key(|p| p.shard.map_or(0, |s| s.k));
    for w in parts.windows(2) {
        if w[0].shard == w[1].shard {
            let s = w[0].shard.unwrap_or(Shard::WHOLE);
            return Err(ReadError::new(format!(
                "the rows of shard {}/{} are doubled: in {} and in {}",
                s.k, s.n, w[0].name, w[1].name
            )));
        }
    }
    let missing: Vec<String> = (0..n)
        .filter(|k| !parts.iter().any(|p| p.shard.is_some_and(|s| s.k == *k)))
        .map(|k| format!("{k}/{n}"))
        .collect();
    if !missing.is_empty() {
        return Err(ReadError::new(format!(
            "shard(s) {} missing: give every shard of the run",
            missing.join(", ")
        )));
    }
    Ok((parts, n))
}

fn cut(line: &str) -> String {
    let mut t: String = line.chars().take(100).collect();
    if line.chars().count() > 100 {
        t.push('…');
    }
    t
}

/// The file one run writes, from the shard files at `paths` (one whole
/// file alone is written as it is).
pub fn merge(paths: &[&Path], kind: Kind) -> Result<String, ReadError> {
    let mut parts = Vec::new();
    for p in paths {
        let part = read(p)?;
        let first = part.shared.first().map(String::as_str).unwrap_or_default();
        if kind_of(first) != Some(kind) {
            return Err(ReadError::new(format!(
                "{} is not a {} file as {} is",
                part.name,
                name(kind),
                paths[0].display()
            )));
        }
        parts.push(part);
    }
    if parts.len() == 1 && parts[0].shard.is_none() {
        let p = &parts[0];
        let mut out = lines(&p.shared);
        out += &lines(
            &p.attractors
                .iter()
                .map(|a| format!("{ATTRACTOR_LINE}{a}"))
                .collect::<Vec<_>>(),
        );
        out += &lines(std::slice::from_ref(&p.header));
        out += &lines(&p.rows);
        return Ok(out);
    }
    let (parts, n) = check(parts)?;
    match kind {
        Kind::Basins => basins::join(&parts, n),
        Kind::Stability => stability::join(&parts, n),
    }
}

fn name(kind: Kind) -> &'static str {
    match kind {
        Kind::Basins => "basins",
        Kind::Stability => "stability",
    }
}

/// Lines with their line ends.
fn lines(ls: &[String]) -> String {
    ls.iter().map(|l| format!("{l}\n")).collect()
}
