//! Two-parameter boundaries against the sweeps and the ω-branches: the
//! curves of fig02c in rk pass through every end of the sweeps' hysteresis
//! bands, the hardening fold pair is born at a located cusp (where the
//! ω-branches' fold pair shrinks to nothing), a descending range traces
//! the same curves, and every curve ends where its reason says.

use crate::util::common::*;
use hypoid_core::{
    Boundary, Codim2, ContinuationSettings, End, Event, Grid, ParamId, SweepSettings,
    boundaries_within, collect_both, export,
};

const KINDS: [Event; 3] = [Event::Fold, Event::PeriodDoubling, Event::Grazing];

fn curves(from: f64, to: f64) -> Vec<Boundary> {
    let s = ContinuationSettings {
        max_step: 0.1,
        ..ContinuationSettings::default()
    };
    let params = case("fig02c");
    boundaries_within(
        &params,
        ParamId::Rk,
        &KINDS,
        (from, to),
        (0.2, 2.0),
        &s,
        &|| false,
    )
    .0
}

/// Where the curve crosses rk = `mu`, by linear interpolation.
fn omegas_at(c: &Boundary, mu: f64) -> Vec<f64> {
    c.points
        .windows(2)
        .filter(|w| (w[0].mu - mu) * (w[1].mu - mu) <= 0.0 && w[0].mu != w[1].mu)
        .map(|w| w[0].omega + (w[1].omega - w[0].omega) * (mu - w[0].mu) / (w[1].mu - w[0].mu))
        .collect()
}

/// The ends of the bands where the up and down sweeps differ at rk = `rk`.
fn band_ends(rk: f64) -> Vec<f64> {
    let mut params = case("fig02c");
    params.rk = rk;
    let s = SweepSettings {
        grid: Grid {
            from: 0.5,
            to: 1.3,
            step: 0.001,
        },
        ..SweepSettings::default()
    };
    let (up, mut down) = collect_both(&params, &s);
    down.reverse();
    let differ: Vec<bool> = up
        .iter()
        .zip(&down)
        .map(|(u, d)| {
            assert!((u.omega - d.omega).abs() < 1e-9);
            export::differ(u, d) == Some(true)
        })
        .collect();
    differ
        .windows(2)
        .enumerate()
        .filter(|(_, w)| w[0] != w[1])
        .map(|(i, _)| 0.5 * (up[i].omega + up[i + 1].omega))
        .collect()
}

#[test]
fn the_curves_pass_through_every_end_of_the_hysteresis_bands() {
    let cs = curves(0.25, 2.0);
    for rk in [1.0, 2.0] {
        let ends = band_ends(rk);
        assert!(ends.len() >= 4, "rk = {rk}: bands {ends:?}");
        let at: Vec<f64> = cs.iter().flat_map(|c| omegas_at(c, rk)).collect();
        for e in &ends {
            let nearest = at
                .iter()
                .map(|w| (w - e).abs())
                .fold(f64::INFINITY, f64::min);
            assert!(nearest < 0.006, "rk = {rk}: band end {e}, curves at {at:?}");
        }
    }
}

/// The folds' ω of the ω-branches at `rk` within `near` of `omega`.
fn folds_near(rk: f64, omega: f64, near: f64) -> Vec<f64> {
    let mut params = case("fig02c");
    params.rk = rk;
    let mut f: Vec<f64> = folds(&continued(&params, 0.2, 2.0))
        .into_iter()
        .filter(|w| (w - omega).abs() < near)
        .collect();
    f.sort_by(f64::total_cmp);
    f.dedup_by(|a, b| (*a - *b).abs() < 1e-6);
    f
}

#[test]
fn the_hardening_fold_pair_is_born_at_a_cusp_where_its_width_vanishes() {
    let cs = curves(0.25, 2.0);
    let cusps: Vec<_> = cs
        .iter()
        .filter(|c| c.kind == Event::Fold)
        .flat_map(|c| &c.codim2)
        .filter(|p| p.kind == Codim2::Cusp)
        .collect();
    let cusp = cusps
        .iter()
        .find(|p| p.mu > 0.25 && p.mu < 1.0)
        .unwrap_or_else(|| panic!("no cusp in 0.25 < rk < 1: {cusps:?}"));
    // a second method: the ω-branches just past the cusp have a fold pair
    // (the two nearest folds) near it, whose width shrinks towards the cusp
    // as (rk − cusp)^(3/2) does, and none before it
    let pair = |d: f64| {
        let f = folds_near(cusp.mu + d, cusp.omega, 0.05);
        let w = f
            .windows(2)
            .min_by(|a, b| (a[1] - a[0]).total_cmp(&(b[1] - b[0])))
            .unwrap_or_else(|| panic!("rk = cusp + {d}: folds {f:?}"));
        (w[1] - w[0], 0.5 * (w[0] + w[1]))
    };
    let ((wide, far), (narrow, near)) = (pair(0.04), pair(0.01));
    let ratio = wide / narrow;
    assert!(
        (4.0..16.0).contains(&ratio) && wide < 0.01,
        "widths {wide}, {narrow}"
    );
    assert!(
        (near - cusp.omega).abs() < (far - cusp.omega).abs(),
        "the pair moves away from the cusp: {far}, {near}, cusp {}",
        cusp.omega
    );
    assert!(
        folds_near(cusp.mu - 0.02, cusp.omega, 0.005).is_empty(),
        "folds before the cusp at rk = {}",
        cusp.mu
    );
}

#[test]
fn a_descending_range_traces_the_same_curves() {
    let (up, down) = (curves(0.25, 2.0), curves(2.0, 0.25));
    assert_eq!(up.len(), down.len());
    let ends = |c: &Boundary| {
        let (a, b) = (c.points[0], c.points[c.points.len() - 1]);
        let mut e = [(a.omega, a.mu), (b.omega, b.mu)];
        e.sort_by(|x, y| x.1.total_cmp(&y.1).then(x.0.total_cmp(&y.0)));
        e
    };
    for c in up.iter().filter(|c| !c.points.is_empty()) {
        let e = ends(c);
        let same = down
            .iter()
            .filter(|d| d.kind == c.kind && !d.points.is_empty())
            .any(|d| {
                let f = ends(d);
                (0..2).all(|i| (e[i].0 - f[i].0).abs() < 1e-6 && (e[i].1 - f[i].1).abs() < 1e-6)
            });
        assert!(
            same,
            "{:?} curve ending at {e:?}: not traced descending",
            c.kind
        );
    }
}

#[test]
fn a_curve_ends_on_the_range_edge_when_it_says_range() {
    for c in curves(0.25, 2.0) {
        for (end, p) in [(c.begin, c.points.first()), (c.end, c.points.last())] {
            let Some(p) = p else { continue };
            if end == End::Range {
                let on = [(p.mu, 0.25), (p.mu, 2.0), (p.omega, 0.2), (p.omega, 2.0)]
                    .iter()
                    .any(|(x, edge)| (x - edge).abs() < 1e-9);
                assert!(
                    on,
                    "{:?} curve ends at ω {}, rk {}: not an edge",
                    c.kind, p.omega, p.mu
                );
            }
            assert_ne!(end, End::NewtonFailed, "{:?} curve at rk {}", c.kind, p.mu);
        }
    }
}

/// Every event of fig03's ω-branches at the range's start lies on exactly
/// one curve (a seed that failed there and a curve traced from another
/// seed through it are one).
#[test]
fn every_event_at_the_start_is_on_exactly_one_curve() {
    let mut params = case("fig03");
    params.rk = 0.5;
    let mut events: Vec<(Event, f64)> = Vec::new();
    for b in continued(&params, 0.2, 2.0) {
        for e in b.events.iter().filter(|e| KINDS.contains(&e.event)) {
            if !events
                .iter()
                .any(|(k, w)| *k == e.event && (w - e.mu).abs() < 1e-5)
            {
                events.push((e.event, e.mu));
            }
        }
    }
    assert!(events.len() >= 4, "{events:?}");
    let s = ContinuationSettings {
        max_step: 0.1,
        ..ContinuationSettings::default()
    };
    let cs = boundaries_within(
        &case("fig03"),
        ParamId::Rk,
        &KINDS,
        (0.5, 1.5),
        (0.2, 2.0),
        &s,
        &|| false,
    )
    .0;
    for (kind, w) in events {
        let on = cs
            .iter()
            .filter(|c| c.kind == kind)
            .filter(|c| {
                let at = c.points.iter().filter(|p| p.mu == 0.5).map(|p| p.omega);
                let mut at: Vec<f64> = at.chain(omegas_at(c, 0.5)).collect();
                if c.points.is_empty() && c.seed == 0.5 {
                    at.push(c.located);
                }
                at.iter().any(|x| (x - w).abs() < 1e-5)
            })
            .count();
        assert_eq!(on, 1, "{kind:?} at ω {w}: on {on} curves");
    }
}
