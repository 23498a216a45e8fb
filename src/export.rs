//! Writers for sweeps and traces (CSV, JSON, aligned table) and atomic file writes.

use crate::sweep::trace::Trace;
use crate::sweep::{Direction, SweepPoint};
use serde::Serialize;
use std::io::{self, Write};
use std::path::Path;

/// Writes a file so that readers see either the old content or the whole new
/// one: a temporary file beside it, flushed to disk, then renamed over it.
pub fn atomic_write(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let name = path
        .file_name()
        .ok_or_else(|| io::Error::new(io::ErrorKind::InvalidInput, "not a file path"))?;
    let tmp = dir.join(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// One output row: a point of one sweep direction.
#[derive(Serialize)]
struct Row<'a> {
    omega: f64,
    direction: &'a str,
    f_rms: f64,
    f_mean: f64,
    f_max: f64,
    f_min: f64,
    p_rms: f64,
    p_mean: f64,
    p_max: f64,
    p_min: f64,
    impact: &'a str,
    periods: u32,
    period: Option<u32>,
    rhs_evals: u64,
    status: &'a str,
    solved_by: &'a str,
    newton_iterations: u32,
    max_multiplier: Option<f64>,
    stable: Option<bool>,
}

pub const CSV_HEADER: &str = "omega,direction,f_rms,f_mean,f_max,f_min,p_rms,p_mean,p_max,p_min,impact,periods,period,rhs_evals,status,solved_by,newton_iterations,max_multiplier,stable";

fn row(p: &SweepPoint) -> Row<'_> {
    let m = &p.metrics;
    let ok = p.status == crate::sweep::Status::Ok;
    Row {
        omega: p.omega,
        direction: p.direction.name(),
        f_rms: m.f_rms,
        f_mean: m.f_mean,
        f_max: m.f_max,
        f_min: m.f_min,
        p_rms: m.p_rms,
        p_mean: m.p_mean,
        p_max: m.p_max,
        p_min: m.p_min,
        impact: if ok { p.impact.name() } else { "" },
        periods: p.periods,
        period: p.period,
        rhs_evals: p.work.rhs_evals,
        status: p.status.name(),
        solved_by: p.solved_by.name(),
        newton_iterations: p.newton_iterations,
        max_multiplier: p.floquet.map(|f| f.max_modulus()),
        stable: p.floquet.map(|f| f.stable()),
    }
}

/// Shortest text that reads back to the same number; empty for NaN.
fn num(x: f64) -> String {
    if x.is_nan() {
        String::new()
    } else {
        format!("{x}")
    }
}

/// One CSV line (no newline) for a point.
pub fn csv_line(p: &SweepPoint) -> String {
    let r = row(p);
    let nums = [
        r.f_rms, r.f_mean, r.f_max, r.f_min, r.p_rms, r.p_mean, r.p_max, r.p_min,
    ]
    .map(num)
    .join(",");
    format!(
        "{},{},{nums},{},{},{},{},{},{},{},{},{}",
        num(r.omega),
        r.direction,
        r.impact,
        r.periods,
        r.period.map(|m| m.to_string()).unwrap_or_default(),
        r.rhs_evals,
        r.status,
        r.solved_by,
        r.newton_iterations,
        r.max_multiplier.map(num).unwrap_or_default(),
        r.stable.map(|s| s.to_string()).unwrap_or_default(),
    )
}

pub fn csv(points: &[SweepPoint]) -> String {
    let mut out = String::from(CSV_HEADER);
    out.push('\n');
    for p in points {
        out += &csv_line(p);
        out.push('\n');
    }
    out
}

pub fn json(points: &[SweepPoint]) -> String {
    // NaN metrics of failed points become null.
    let rows: Vec<_> = points.iter().map(row).collect();
    let mut s = serde_json::to_string_pretty(&rows).expect("rows serialize");
    s.push('\n');
    s
}

/// Human-readable table. With both directions the sweeps stand side by side
/// at each ω, and `<>` marks where they differ: the multi-valued region.
pub fn table(points: &[SweepPoint]) -> String {
    let up: Vec<_> = points
        .iter()
        .filter(|p| p.direction == Direction::Up)
        .collect();
    let mut down: Vec<_> = points
        .iter()
        .filter(|p| p.direction == Direction::Down)
        .collect();
    down.sort_by(|a, b| a.omega.total_cmp(&b.omega));
    let cell = |p: &SweepPoint| {
        let class = if p.status == crate::sweep::Status::Ok {
            p.impact.name()
        } else {
            p.status.name()
        };
        let per = p
            .period
            .map(|m| m.to_string())
            .unwrap_or_else(|| "-".into());
        format!(
            "{:>10.5} {:>9.5} {:>9.5} {:<7} {:>3}",
            p.metrics.f_rms, p.metrics.f_max, p.metrics.p_min, class, per
        )
    };
    let head = format!(
        "{:>10} {:>9} {:>9} {:<7} {:>3}",
        "F rms", "F max", "p min", "impact", "m"
    );
    let mut out = String::new();
    if !up.is_empty() && !down.is_empty() && up.len() == down.len() {
        out += &format!(
            "{:>7}  {:<42}  {:<42}\n",
            "", "increasing ω", "decreasing ω"
        );
        out += &format!("{:>7}  {head}  {head}\n", "ω");
        for (u, d) in up.iter().zip(&down) {
            let rel = (u.metrics.f_rms - d.metrics.f_rms).abs() / u.metrics.f_rms.abs().max(1e-12);
            let mark = if rel > 1e-3 || u.impact != d.impact {
                "<>"
            } else {
                ""
            };
            out += &format!("{:>7.4}  {}  {} {mark}\n", u.omega, cell(u), cell(d));
        }
    } else {
        out += &format!("{:>7} {:<4}  {head}\n", "ω", "dir");
        for p in points {
            out += &format!("{:>7.4} {:<4}  {}\n", p.omega, p.direction.name(), cell(p));
        }
    }
    out
}

/// A trace as CSV: t, p, v, F.
pub fn trace_csv(tr: &Trace) -> String {
    let mut out = String::from("t,p,v,f\n");
    for i in 0..tr.t.len() {
        out += &format!("{},{},{},{}\n", tr.t[i], tr.p[i], tr.v[i], tr.f[i]);
    }
    out
}

pub fn trace_json(tr: &Trace) -> String {
    let v = serde_json::json!({
        "omega": tr.omega, "d": tr.d, "t": tr.t, "p": tr.p, "v": tr.v, "f": tr.f,
    });
    let mut s = serde_json::to_string_pretty(&v).expect("trace serializes");
    s.push('\n');
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn atomic_write_replaces_whole_files_and_leaves_no_temporaries() {
        let dir = std::env::temp_dir().join(format!("hypoid-aw-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("out.csv");
        atomic_write(&f, b"old").unwrap();
        atomic_write(&f, b"new content").unwrap();
        assert_eq!(std::fs::read_to_string(&f).unwrap(), "new content");
        let names: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 1, "{names:?}");
        // a folder that does not exist: an error, and nothing written
        assert!(atomic_write(&dir.join("no/such/out.csv"), b"x").is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
