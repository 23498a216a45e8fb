//! Number and command formatting shared by the claims and the report, so
//! that every figure writes its numbers and its commands the same way.

use super::events::FoldPair;
use super::measure::Band;
use super::solve::Case;
use hypoid_core::{Impact, export};

/// A frequency on the grid (0.01 steps print as such).
pub fn w(omega: f64) -> String {
    format!("{omega:.2}")
}

/// A frequency located by continuation (between grid points).
pub fn w4(omega: f64) -> String {
    format!("{omega:.4}")
}

/// A dynamic mesh force.
pub fn f(force: f64) -> String {
    format!("{force:.3}")
}

/// A ratio as a signed percentage: `+25 %`.
pub fn pct(ratio: f64) -> String {
    format!("{:+.0} %", 100.0 * (ratio - 1.0))
}

/// A relative difference as a percentage: `12.0 %` (`3.2e-7` when tiny).
pub fn rel(r: f64) -> String {
    if r == 0.0 {
        "0".into()
    } else if r < 1e-3 {
        format!("{r:.1e}")
    } else {
        format!("{:.1} %", 100.0 * r)
    }
}

/// An impact class as the paper names it.
pub fn class(c: Impact) -> &'static str {
    match c {
        Impact::None => "no impact",
        Impact::Single => "single-sided impact",
        Impact::Double => "double-sided impact",
    }
}

/// `0.65–0.77`, or `0.65` for one point.
pub fn span(from: f64, to: f64) -> String {
    if from == to {
        w(from)
    } else {
        format!("{}–{}", w(from), w(to))
    }
}

/// A band of the sweeps: `0.65–0.77 softening`.
pub fn band(b: &Band) -> String {
    let periods = if b.periods_differ {
        ", other period"
    } else {
        ""
    };
    format!("{} {}{periods}", span(b.from, b.to), b.lean.word())
}

/// A fold pair: `0.6549–0.7730 (0.1181)`.
pub fn pair(p: &FoldPair) -> String {
    let period = if p.period > 1 {
        format!(", period {}", p.period)
    } else {
        String::new()
    };
    format!("{}–{} ({}{period})", w4(p.lo), w4(p.hi), w4(p.width()))
}

/// Items joined by `, `, at most `most` of them, then how many more.
pub fn list(items: Vec<String>, most: usize, empty: &str) -> String {
    if items.is_empty() {
        return empty.into();
    }
    let more = items.len().saturating_sub(most);
    let mut s = items.into_iter().take(most).collect::<Vec<_>>().join(", ");
    if more > 0 {
        s += &format!(" and {more} more");
    }
    s
}

/// The command that prints a preset's two sweeps side by side.
pub fn sweep_cmd(preset: &str) -> String {
    format!("hypoid sweep --preset {preset} -f table")
}

/// The sweeps of a preset with its variations k1a = k2a set to `k`.
pub fn sweep_at_cmd(preset: &str, k: f64) -> String {
    format!("hypoid sweep --preset {preset} --set k1a={k} --set k2a={k} -f table")
}

/// The command that prints the branches and events a panel's figure draws.
pub fn continue_cmd(preset: &str) -> String {
    format!("hypoid continue --preset {preset} --ends-only -f table")
}

/// The command for a preset's LTV counterpart.
pub fn ltv_cmd(preset: &str) -> String {
    format!("hypoid sweep --preset {preset} --set model=ltv --direction up -f table")
}

/// The command for a time history.
pub fn trace_cmd(preset: &str, omega: f64) -> String {
    format!("hypoid trace --preset {preset} --omega {omega}")
}

/// Where the decreasing sweep started, and what the other start changes:
/// each panel's decreasing sweep again, chained to the increasing one's end,
/// compared point by point as the bands are (unsettled points unknown).
pub fn down_start(cases: &[Case]) -> String {
    let base = "the decreasing sweep starts from rest at the top of the range";
    let other = "chained to the increasing sweep's end (`--down-start up-end`)";
    let differing: Vec<String> = cases
        .iter()
        .filter_map(|c| {
            let at: Vec<f64> = c
                .panel
                .down
                .iter()
                .zip(&c.chained_down)
                .filter(|(a, b)| export::differ(a, b) == Some(true))
                .map(|(a, _)| a.omega)
                .collect();
            let (lo, hi) = at
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &x| {
                    (l.min(x), h.max(x))
                });
            (!at.is_empty()).then(|| {
                let n = at.len();
                let span = if n == 1 {
                    format!("ω {}", w(lo))
                } else {
                    format!("ω {}–{}", w(lo), w(hi))
                };
                format!("{} at {n} point{} ({span})", letter(c.name), plural(n))
            })
        })
        .collect();
    if differing.is_empty() {
        format!("{base}; {other} it gives the same response at every settled point")
    } else {
        format!("{base}; {other} it differs: {}", differing.join(", "))
    }
}

fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}

/// The panel letter of a preset (`fig05c` → `(c)`), or the name itself.
pub fn letter(preset: &str) -> String {
    match preset.get(5..) {
        Some(l) if !l.is_empty() => format!("({l})"),
        _ => preset.to_string(),
    }
}
