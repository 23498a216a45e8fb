//! The box of initial states when none is given: the motions known at the
//! frequency (their p range, and the speeds a harmonic motion of that
//! range has), twice as wide, on a grid of round steps.

use crate::sweep::{Grid, Metrics};

/// Nodes across the default box, about.
const NODES: f64 = 100.0;

/// A box around the steady states whose `metrics` are known at `omega`
/// (sweep points, branch orbits); a unit box about 0 if none is.
pub fn default_box(metrics: &[Metrics], omega: f64) -> (Grid, Grid) {
    let finite = metrics
        .iter()
        .filter(|m| m.p_min.is_finite() && m.p_max.is_finite());
    let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), m| {
        (lo.min(m.p_min), hi.max(m.p_max))
    });
    let (lo, hi) = if lo <= hi { (lo, hi) } else { (-1.0, 1.0) };
    let half = ((hi - lo) / 2.0).max(0.5);
    let mid = f64::midpoint(lo, hi);
    let v = (omega * half).max(0.5);
    (
        grid(mid - 2.0 * half, mid + 2.0 * half),
        grid(-2.0 * v, 2.0 * v),
    )
}

/// From `a` to `b` in a round step (1, 2 or 5 times a power of ten), the
/// ends on multiples of it.
fn grid(a: f64, b: f64) -> Grid {
    let raw = (b - a) / NODES;
    let pow = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|k| k * pow)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * pow);
    let from = (a / step).floor() * step;
    let to = (b / step).ceil() * step;
    // (printed through the grid's decimals: 0.30000000000000004 reads 0.3)
    Grid { from, to, step }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_box_holds_every_motion_with_room_on_each_side() {
        let mut a = Metrics::NAN;
        (a.p_min, a.p_max) = (-1.2, 3.4);
        let mut b = Metrics::NAN;
        (b.p_min, b.p_max) = (0.5, 6.0);
        let (p, v) = default_box(&[a, b], 0.9);
        // p spans −1.2 … 6.0: half-width 3.6, widened to twice that
        assert!(p.from <= 2.4 - 7.2 && p.to >= 2.4 + 7.2, "{p:?}");
        assert!(
            v.from <= -2.0 * 0.9 * 3.6 && v.to >= 2.0 * 0.9 * 3.6,
            "{v:?}"
        );
        // round steps, about 100 nodes
        for g in [p, v] {
            let n = g.len();
            assert!((50..=260).contains(&n), "{g:?}: {n} nodes");
            let mant = g.step / 10f64.powf(g.step.log10().floor());
            assert!(
                [1.0, 2.0, 5.0].iter().any(|k| (mant - k).abs() < 1e-9),
                "{g:?}"
            );
        }
    }
}

/// Nodes along one axis of initial states at most.
pub const MAX_NODES: usize = 10_000;

/// `FROM:TO:STEP` of initial states (`what`: the flag, for messages), both
/// ends included, as the map's axes are written.
pub fn parse_span(what: &str, s: &str) -> Result<Grid, crate::map::BadValue> {
    let bad = |why: &str| crate::map::BadValue(format!("{what} {s}: {why}"));
    let parts: Vec<&str> = s.split(':').collect();
    let [a, b, st] = parts[..] else {
        return Err(bad("expected FROM:TO:STEP (e.g. -2:8:0.05)"));
    };
    let num = |t: &str| {
        t.trim()
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| bad(&format!("`{t}` is not a finite number")))
    };
    check_span(Grid {
        from: num(a)?,
        to: num(b)?,
        step: num(st)?,
    })
    .map_err(|why| bad(&why))
}

/// A span of initial states as given, or why it is not one: finite, its
/// step > 0, TO above FROM, at most [`MAX_NODES`] nodes.
pub fn check_span(g: Grid) -> Result<Grid, String> {
    if let Some(x) = [g.from, g.to, g.step].into_iter().find(|x| !x.is_finite()) {
        return Err(format!("`{x}` is not a finite number"));
    }
    if g.step <= 0.0 {
        return Err("the step must be > 0".into());
    }
    if g.to <= g.from {
        return Err("TO must be above FROM".into());
    }
    if (g.to - g.from) / g.step + 1.0 > MAX_NODES as f64 {
        return Err(format!("more than {MAX_NODES} nodes along the axis"));
    }
    Ok(g)
}

#[cfg(test)]
mod parse_tests {
    use super::*;

    #[test]
    fn spans_are_read_with_both_ends_and_refused_with_the_reason() {
        let g = parse_span("--p", "-2:8:0.05").unwrap();
        assert_eq!((g.from, g.to, g.step, g.len()), (-2.0, 8.0, 0.05, 201));
        for (s, why) in [
            ("1:2", "expected FROM:TO:STEP"),
            ("1:x:0.1", "`x` is not a finite number"),
            ("1:2:0", "step must be > 0"),
            ("2:1:0.1", "TO must be above FROM"),
            ("0:1:1e-6", "more than 10000 nodes"),
        ] {
            let e = parse_span("--v", s).unwrap_err().0;
            assert!(
                e.starts_with(&format!("--v {s}: ")) && e.contains(why),
                "{e}"
            );
        }
    }
}
