//! The report's readings against values worked out by hand: the jump
//! region's union and span of synthetic fold pairs, the point-by-point
//! spread of known differences, and unsettled points left out of bands and
//! jumps.

use super::claims::region::Region;
use super::events::FoldPair;
use super::measure::{Spread, bands, biggest_jump, spread, unknown};
use hypoid_core::{Direction, Grid, Kind, Params, SweepPoint, SweepSettings, collect};

fn pair(lo: f64, hi: f64) -> FoldPair {
    FoldPair { lo, hi, period: 1 }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-12
}

#[test]
fn overlapping_fold_pairs_union_to_their_span_and_their_sum_counts_the_overlap_twice() {
    // [0.60, 0.80] and [0.75, 0.95] overlap over 0.05
    let r = Region::of(&[pair(0.75, 0.95), pair(0.60, 0.80)]);
    assert!(close(r.union, 0.35), "{r:?}");
    assert!(close(r.span, 0.35), "{r:?}");
    assert!(close(r.sum, 0.35 + 0.05), "{r:?}");
    // apart: the union is the sum, the span takes the gap in too
    let r = Region::of(&[pair(0.6, 0.7), pair(0.8, 0.9)]);
    assert!(
        close(r.union, 0.2) && close(r.sum, 0.2) && close(r.span, 0.3),
        "{r:?}"
    );
    // one inside the other: the outer alone
    let r = Region::of(&[pair(0.6, 0.9), pair(0.7, 0.8)]);
    assert!(
        close(r.union, 0.3) && close(r.span, 0.3) && close(r.sum, 0.4),
        "{r:?}"
    );
    let r = Region::of(&[]);
    assert_eq!((r.union, r.span, r.sum), (0.0, 0.0, 0.0));
}

/// A solved point to copy: a real steady state, so every field is valid.
fn template() -> SweepPoint {
    let settings = SweepSettings {
        grid: Grid {
            from: 1.0,
            to: 1.0,
            step: 0.1,
        },
        ..SweepSettings::default()
    };
    let p = collect(&Params::default(), &settings, Direction::Up)[0];
    assert_eq!(p.kind, Kind::Periodic);
    p
}

fn point(t: SweepPoint, omega: f64, f_rms: f64, kind: Kind) -> SweepPoint {
    let mut p = t;
    p.omega = omega;
    p.metrics.f_rms = f_rms;
    p.kind = kind;
    p
}

/// A sweep of `f` at ω = 1, 2, …, in sweep order for `dir`.
fn sweep(t: SweepPoint, f: &[f64], dir: Direction) -> Vec<SweepPoint> {
    let mut v: Vec<SweepPoint> = f
        .iter()
        .enumerate()
        .map(|(i, &x)| point(t, (i + 1) as f64, x, Kind::Periodic))
        .collect();
    if dir == Direction::Down {
        v.reverse();
    }
    v
}

#[test]
fn the_spread_counts_the_share_within_ten_percent_and_the_median_of_known_differences() {
    let t = template();
    // against F RMS 1, F RMS 1 − r differs by r relative
    let (ru, rd) = ([0.0, 0.02, 0.05, 0.3, 0.5], [0.01, 0.2, 0.0, 0.0, 0.08]);
    let ones = sweep(t, &[1.0; 5], Direction::Up);
    let up = sweep(t, &ru.map(|r| 1.0 - r), Direction::Up);
    let mut down = sweep(t, &rd.map(|r| 1.0 - r), Direction::Up);
    // a transient is no steady state to compare: left out
    down.push(point(t, 6.0, 0.1, Kind::Unsettled));
    let mut ones_down = ones.clone();
    ones_down.push(point(t, 6.0, 1.0, Kind::Periodic));
    let s = spread([&ones, &ones_down], [&up, &down], 0.1);
    // sorted: 0 0 0 .01 .02 | .05 .08 .2 .3 .5: 7 of 10 within, median .035
    assert_eq!((s.points, s.within), (10, 7), "{s:?}");
    assert!((s.share() - 0.7).abs() < 1e-12);
    assert!((s.median - 0.035).abs() < 1e-12, "{s:?}");
    assert_eq!(Spread::default().share(), 1.0);
}

#[test]
fn unsettled_points_are_neither_a_band_nor_a_jump() {
    let t = template();
    // the down sweep lies on another branch at ω = 3, 4, 5
    let up = sweep(t, &[1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0], Direction::Up);
    let mut down = sweep(t, &[1.0, 1.0, 2.0, 2.0, 2.0, 1.0, 1.0], Direction::Down);
    let b = bands(&up, &down);
    assert_eq!(b.len(), 1);
    assert_eq!((b[0].from, b[0].to, b[0].points), (3.0, 5.0, 3));
    // ω = 4 unsettled (down holds it at index 7 − 4 = 3): it splits the band
    // and is unknown
    down[3].kind = Kind::Unsettled;
    let b = bands(&up, &down);
    let spans: Vec<(f64, f64)> = b.iter().map(|b| (b.from, b.to)).collect();
    assert_eq!(spans, [(3.0, 3.0), (5.0, 5.0)]);
    assert_eq!(unknown(&up, &down), [4.0]);
    // a transient spike is not the sweep's biggest jump
    let mut spiky = sweep(t, &[1.0, 1.0, 1.5, 9.0, 2.0, 1.0], Direction::Up);
    assert_eq!(biggest_jump(&spiky, f64::INFINITY), Some((4.0, 7.5)));
    spiky[3].kind = Kind::Unsettled;
    assert_eq!(biggest_jump(&spiky, f64::INFINITY), Some((6.0, -1.0)));
}
