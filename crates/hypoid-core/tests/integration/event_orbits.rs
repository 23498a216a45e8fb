//! Events at their own orbits: every located event of fig09b's branches
//! (folds, period doublings, grazings in a hysteresis region) carries a
//! state that is a periodic orbit at the event's ω, checked by integrating
//! the period map afresh there; it lies on the arc between the computed
//! points it falls between; and its test function vanishes: a multiplier
//! at +1 at a fold, at −1 at a period doubling, p_min on a contact surface
//! at a grazing.

use hypoid_core::{
    Branch, BranchPoint, ContinuationSettings, Event, Family, Floquet, Gear, Preset, SweepSettings,
    Tolerances, Work, branches_complete, period_map,
};

/// An orbit integrated afresh closes to this, relative to its state: the
/// corrector converges G to 1e-8 of it and the integration is good to 1e-8.
const CLOSES: f64 = 1e-6;
/// How near its critical value a located event's multiplier is: the event
/// is located to 1e-7 in arclength and a multiplier moves like the square
/// root of the distance at a fold, linearly elsewhere.
const AT_CRITICAL: f64 = 1e-4;
/// How near the surface a grazing's p_min is, in backlash half-widths.
const ON_SURFACE: f64 = 1e-5;

fn apart(a: &BranchPoint, b: &BranchPoint) -> f64 {
    (a.x[0] - b.x[0]).hypot(a.x[1] - b.x[1]).hypot(a.mu - b.mu)
}

fn fig09b() -> (hypoid_core::Params, Vec<Branch>) {
    let preset = Preset::load("fig09b").unwrap().1;
    let sweep = SweepSettings {
        grid: preset.grid,
        ..SweepSettings::default()
    };
    let s = ContinuationSettings {
        from: preset.grid.from,
        to: preset.grid.to,
        ..ContinuationSettings::default()
    };
    let bs = branches_complete(&Family::in_omega(&preset.params, s), &sweep, &|| false).0;
    (preset.params, bs)
}

/// The multiplier of `f` nearest `to`, and how far it is.
fn nearest(f: &Floquet, to: f64) -> f64 {
    f.multipliers
        .iter()
        .map(|(re, im)| (re - to).hypot(*im))
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn every_event_is_a_periodic_orbit_of_its_own_between_its_neighbours() {
    let (params, bs) = fig09b();
    let mut seen = [0usize; 3];
    for (i, b) in bs.iter().enumerate() {
        for e in b.events.iter().filter(|e| e.event != Event::BranchPoint) {
            let tag = format!("branch {i}, {:?} at {}", e.event, e.mu);
            let q = e.point.unwrap_or_else(|| panic!("{tag}: no orbit"));
            assert_eq!(q.mu, e.mu, "{tag}");
            // on the arc between its neighbours: the distances to them add
            // up to hardly more than theirs (the arc turns by at most
            // cos⁻¹ 0.9 between points: 2.6 %)
            let (a, c) = (&b.points[e.index - 1], &b.points[e.index]);
            assert!(
                apart(a, &q) + apart(&q, c) <= 1.05 * apart(a, c),
                "{tag}: off the arc from {} to {}",
                a.mu,
                c.mu
            );
            // μ between them, but at a fold, where μ turns back
            if e.event != Event::Fold {
                let (lo, hi) = (a.mu.min(c.mu), a.mu.max(c.mu));
                assert!(lo <= q.mu && q.mu <= hi, "{tag}: not in [{lo}, {hi}]");
            }
            // the period map at the event's ω returns to its state
            let gear = Gear::new(&params, q.mu);
            let pm = period_map(
                &gear,
                Tolerances::default(),
                (q.x, q.period),
                true,
                &mut Work::default(),
                &mut (),
            )
            .unwrap();
            let scale = 1.0f64.max(q.x[0].abs()).max(q.x[1].abs());
            let gap = (pm.end[0] - q.x[0]).hypot(pm.end[1] - q.x[1]);
            assert!(gap < CLOSES * scale, "{tag}: returns {gap:e} away");
            let f = Floquet::from_monodromy(pm.phi);
            match e.event {
                // det(Φ − I) = (λ₁ − 1)(λ₂ − 1) vanishes with λ₁ = 1
                Event::Fold => {
                    assert!(nearest(&f, 1.0) < AT_CRITICAL, "{tag}: {f:?}");
                    seen[0] += 1;
                }
                Event::PeriodDoubling => {
                    assert!(nearest(&f, -1.0) < AT_CRITICAL, "{tag}: {f:?}");
                    seen[1] += 1;
                }
                Event::Grazing => {
                    let off = (q.metrics.p_min.abs() - gear.d).abs();
                    assert!(off < ON_SURFACE, "{tag}: p_min {}", q.metrics.p_min);
                    seen[2] += 1;
                }
                _ => {}
            }
        }
    }
    // the region has all three
    assert!(
        seen.iter().all(|&n| n > 0),
        "folds, doublings, grazings: {seen:?}"
    );
}
