//! Events of continued branches against sweeps, tolerances, steps, a second
//! parameter and branch switching.

use crate::util::common;
use common::*;
use hypoid_core::{
    Branch, ContinuationSettings, Direction, Event, Family, Grid, Params, Status, SweepPoint,
    SweepSettings, branches, collect, stable_orbits_at,
};

fn events_of(params: &Params, max_step: f64) -> Vec<(Event, f64)> {
    let s = ContinuationSettings {
        max_step,
        ..ContinuationSettings::default()
    };
    let (bs, _) = branches(
        &Family::in_omega(params, s),
        &SweepSettings::default(),
        &[],
        &|| false,
    );
    bs.iter()
        .flat_map(|b| b.events.iter().map(|e| (e.event, e.mu)))
        .collect()
}

/// Where fig03's up and down sweeps part or meet again (a jump), a fold or
/// a grazing of the continued branch is at most two grid steps away.
#[test]
fn the_jumps_of_the_sweeps_are_at_folds_or_grazings() {
    let params = case("fig03");
    let step = 0.002;
    let s = SweepSettings {
        grid: Grid {
            from: 0.6,
            to: 1.0,
            step,
        },
        ..SweepSettings::default()
    };
    let up = collect(&params, &s, Direction::Up);
    let mut down: Vec<SweepPoint> = collect(&params, &s, Direction::Down);
    down.reverse();
    let differ: Vec<bool> = up
        .iter()
        .zip(&down)
        .map(|(u, d)| (u.metrics.f_rms - d.metrics.f_rms).abs() > 1e-3 * u.metrics.f_rms)
        .collect();
    let edges: Vec<f64> = differ
        .windows(2)
        .enumerate()
        .filter(|(_, w)| w[0] != w[1])
        .map(|(i, _)| 0.5 * (up[i].omega + up[i + 1].omega))
        .collect();
    assert!(edges.len() >= 2, "no hysteresis found: {edges:?}");
    let bs = continued(&params, 0.2, 2.0);
    let events: Vec<f64> = bs
        .iter()
        .flat_map(|b| &b.events)
        .filter(|e| matches!(e.event, Event::Fold | Event::Grazing))
        .map(|e| e.mu)
        .collect();
    for w in &edges {
        let nearest = events
            .iter()
            .map(|e| (e - w).abs())
            .fold(f64::INFINITY, f64::min);
        assert!(
            nearest <= 2.0 * step,
            "jump at ω ≈ {w}: nearest event {nearest} away ({events:?})"
        );
    }
}

/// Located on the branch, an event does not depend on the step that
/// happened to bracket it.
#[test]
fn event_locations_do_not_depend_on_the_step() {
    let params = case("fig03");
    let (coarse, fine) = (events_of(&params, 0.2), events_of(&params, 0.03));
    let kinds = |v: &[(Event, f64)]| {
        let mut k: Vec<_> = v.iter().map(|e| format!("{:?}", e.0)).collect();
        k.sort();
        k
    };
    assert_eq!(kinds(&coarse), kinds(&fine));
    for (e, mu) in &coarse {
        let nearest = fine
            .iter()
            .filter(|f| f.0 == *e)
            .map(|f| (f.1 - mu).abs())
            .fold(f64::INFINITY, f64::min);
        assert!(nearest < 1e-5, "{e:?} at {mu}: {nearest} from the fine run");
    }
}

/// The up sweep leaves the lower branch where it folds: marched at a step
/// of 1e-4, its jump lies within a step of the located fold.
#[test]
fn the_up_sweeps_jump_is_at_the_fold_to_a_grid_step() {
    let params = case("fig03");
    let folds: Vec<f64> = events_of(&params, 0.2)
        .into_iter()
        .filter(|e| e.0 == Event::Fold)
        .map(|e| e.1)
        .collect();
    let step = 1e-4;
    let s = SweepSettings {
        grid: Grid {
            from: 0.6,
            to: 0.78,
            step,
        },
        ..SweepSettings::default()
    };
    let up = collect(&params, &s, Direction::Up);
    let jump = up
        .windows(2)
        .find(|w| w[1].metrics.f_rms > 1.5 * w[0].metrics.f_rms)
        .map(|w| (w[0].omega, w[1].omega))
        .expect("no jump up");
    let fold = folds
        .iter()
        .copied()
        .min_by(|a, b| (a - jump.0).abs().total_cmp(&(b - jump.0).abs()))
        .unwrap();
    // the last point on the lower branch is before the fold, the first
    // after the jump past it
    assert!(
        jump.0 <= fold + 1e-6 && fold <= jump.1 + step,
        "jump between {jump:?}, fold at {fold}"
    );
}

/// A fold continued in rk (fig02's jump): each point of the curve, checked
/// by continuing in ω alone at its rk, is a fold there to 1e-5.
#[test]
fn a_fold_curve_in_rk_is_made_of_folds() {
    let mut params = case("fig02c");
    params.rk = 0.25;
    let s = ContinuationSettings::default();
    let bs = branches(
        &Family::in_omega(&params, s),
        &SweepSettings::default(),
        &[],
        &|| false,
    )
    .0;
    // the fold that rk moves: the lower end of the hysteresis
    let (b, e) = bs
        .iter()
        .flat_map(|b| b.events.iter().map(move |e| (b, e)))
        .filter(|(_, e)| e.event == Event::Fold)
        .min_by(|x, y| x.1.mu.total_cmp(&y.1.mu))
        .unwrap();
    let q = &b.points[e.index];
    let along = ContinuationSettings {
        from: 0.25,
        to: 2.0,
        initial_step: 0.02,
        ..ContinuationSettings::default()
    };
    let mut work = hypoid_core::Work::default();
    let start = hypoid_core::BoundaryStart {
        param: hypoid_core::ParamId::Rk,
        kind: Event::Fold,
        orbit: hypoid_core::Seed {
            x: q.x,
            mu: e.mu,
            m: q.period,
        },
    };
    let curve = hypoid_core::boundary(&params, start, (0.2, 2.0), &along, &mut work, &|| false);
    assert!(curve.points.len() >= 5, "{} points", curve.points.len());
    let last = curve.points.last().unwrap();
    assert!(last.mu > 1.5, "the curve stopped at rk = {}", last.mu);
    // the fold moves with rk: it is in the double-impact region
    assert!((last.omega - curve.points[0].omega).abs() > 1e-3);
    for pt in [curve.points[0], curve.points[curve.points.len() / 2], *last] {
        let mut p = params.clone();
        p.rk = pt.mu;
        let folds = folds(&continued(&p, 0.2, 2.0));
        let nearest = folds
            .iter()
            .map(|f| (f - pt.omega).abs())
            .fold(f64::INFINITY, f64::min);
        assert!(
            nearest < 1e-5,
            "rk = {}: curve at ω {}, folds {folds:?}",
            pt.mu,
            pt.omega
        );
    }
}

/// Fold locations converge as the integration tolerances tighten: ten times
/// tighter moves none of fig03's folds by more than 1e-6.
#[test]
fn fold_locations_converge_with_the_tolerances() {
    let params = case("fig03");
    let at = |rtol: f64| {
        let tol = hypoid_core::Tolerances { rtol, atol: rtol };
        let s = ContinuationSettings {
            tol,
            settle_tol: rtol,
            ..ContinuationSettings::default()
        };
        let sweep = SweepSettings {
            tol,
            ..SweepSettings::default()
        };
        folds(&branches(&Family::in_omega(&params, s), &sweep, &[], &|| false).0)
    };
    let (coarse, fine) = (at(1e-8), at(1e-9));
    assert_eq!(coarse.len(), fine.len(), "{coarse:?} {fine:?}");
    for (a, b) in coarse.iter().zip(&fine) {
        assert!((a - b).abs() < 1e-6, "fold at {a} moves to {b}");
    }
}

/// The other way round: every fold where a stable part of a branch ends
/// is where one of the sweeps jumps (a jump of F RMS between neighbouring
/// grid points, step 0.002), and every such jump is at a fold or a grazing.
#[test]
fn every_fold_that_ends_a_stable_part_is_a_jump_of_a_sweep() {
    let params = case("fig03");
    let step = 0.002;
    let s = SweepSettings {
        grid: Grid {
            from: 0.6,
            to: 1.0,
            step,
        },
        ..SweepSettings::default()
    };
    let mut jumps = Vec::new();
    for dir in [Direction::Up, Direction::Down] {
        let pts = collect(&params, &s, dir);
        for w in pts.windows(2) {
            let (a, b) = (w[0].metrics.f_rms, w[1].metrics.f_rms);
            if (a - b).abs() > 0.05 * a.max(b) {
                jumps.push(0.5 * (w[0].omega + w[1].omega));
            }
        }
    }
    let bs = continued(&params, 0.2, 2.0);
    let mut bounding = Vec::new();
    for b in &bs {
        for e in b.events.iter().filter(|e| e.event == Event::Fold) {
            let (before, after) = (&b.points[e.index - 1], &b.points[e.index]);
            if before.stable() != after.stable() && (0.6..1.0).contains(&e.mu) {
                bounding.push(e.mu);
            }
        }
    }
    assert!(bounding.len() >= 2, "{bounding:?}");
    let near = |w: f64, set: &[f64]| {
        set.iter()
            .map(|x| (x - w).abs())
            .fold(f64::INFINITY, f64::min)
    };
    for f in &bounding {
        assert!(
            near(*f, &jumps) <= 2.0 * step,
            "fold at {f}: jumps {jumps:?}"
        );
    }
    let events: Vec<f64> = bs
        .iter()
        .flat_map(|b| &b.events)
        .filter(|e| matches!(e.event, Event::Fold | Event::Grazing))
        .map(|e| e.mu)
        .collect();
    for j in &jumps {
        assert!(
            near(*j, &events) <= 2.0 * step,
            "jump at {j}: events {events:?}"
        );
    }
}

/// Started from the sweeps' periodic points too, continuation finds fig05d's
/// period-2 branch: every period-2 sweep point lies on a stable part of it,
/// and a period doubling of the period-1 branch lies in the band.
#[test]
fn the_period_two_band_of_fig05d_is_a_branch_born_at_a_period_doubling() {
    let params = case("fig05d");
    let grid = Grid {
        from: 0.2,
        to: 2.0,
        step: 0.01,
    };
    let s = SweepSettings {
        grid,
        ..SweepSettings::default()
    };
    let (up, down) = hypoid_core::collect_both(&params, &s);
    let seeds: Vec<hypoid_core::Seed> = up
        .iter()
        .chain(&down)
        .filter(|p| p.status == Status::Ok)
        .filter_map(|p| {
            Some(hypoid_core::Seed {
                x: [p.end.p, p.end.v],
                mu: p.omega,
                m: p.period? as usize,
            })
        })
        .collect();
    let cs = ContinuationSettings::default();
    let (bs, _) = branches(&Family::in_omega(&params, cs), &s, &seeds, &|| false);
    let p2: Vec<&SweepPoint> = up
        .iter()
        .chain(&down)
        .filter(|p| p.period == Some(2) && (1.3..1.7).contains(&p.omega))
        .collect();
    assert!(p2.len() > 10, "{} period-2 points", p2.len());
    for p in &p2 {
        let on: Vec<_> = bs
            .iter()
            .filter(|b| b.points.iter().any(|q| q.period == 2))
            .flat_map(|b| stable_orbits_at(b, &params, 1.0, p.omega, &cs))
            .collect();
        assert!(
            on.iter()
                .any(|q| (q.metrics.f_rms - p.metrics.f_rms).abs() <= 1e-6 * p.metrics.f_rms),
            "ω = {} {:?}: F rms {} not on a period-2 branch ({:?})",
            p.omega,
            p.direction,
            p.metrics.f_rms,
            on.iter().map(|q| q.metrics.f_rms).collect::<Vec<_>>()
        );
    }
    let (lo, hi) = p2.iter().fold((f64::INFINITY, 0.0f64), |(a, b), p| {
        (a.min(p.omega), b.max(p.omega))
    });
    let pd_on_p1 = bs
        .iter()
        .flat_map(|b| b.events.iter().map(move |e| (b, e)))
        .any(|(b, e)| {
            e.event == Event::PeriodDoubling
                && b.points[e.index].period == 1
                && (lo..=hi).contains(&e.mu)
        });
    assert!(
        pd_on_p1,
        "no period doubling of the period-1 branch in [{lo}, {hi}]"
    );
}

/// Branch switching: at a period doubling of a period-m branch a branch of
/// period 2m starts, whose orbits are not fixed points of the m-map.
#[test]
fn a_period_doubling_starts_the_doubled_branch() {
    let params = case("fig05d");
    let bs = continued(&params, 0.2, 2.0);
    let doubled: Vec<&Branch> = bs
        .iter()
        .filter(|b| b.points.first().is_some_and(|p| p.period == 4))
        .collect();
    assert!(
        !doubled.is_empty(),
        "periods: {:?}",
        bs.iter().map(|b| b.points[0].period).collect::<Vec<_>>()
    );
    for b in doubled {
        let q = b.points[b.points.len() / 2];
        let gear = hypoid_core::Gear::new(&params, q.mu);
        let mut w = hypoid_core::Work::default();
        let two = hypoid_core::period_map(
            &gear,
            hypoid_core::Tolerances::default(),
            (q.x, 2),
            true,
            &mut w,
            &mut (),
        )
        .unwrap();
        let four = hypoid_core::period_map(
            &gear,
            hypoid_core::Tolerances::default(),
            (q.x, 4),
            true,
            &mut w,
            &mut (),
        )
        .unwrap();
        let back = |e: [f64; 2]| (e[0] - q.x[0]).abs().max((e[1] - q.x[1]).abs());
        assert!(
            back(four.end) < 1e-6,
            "not a period-4 orbit: {}",
            back(four.end)
        );
        assert!(back(two.end) > 1e-4, "a period-2 orbit: {}", back(two.end));
    }
}
