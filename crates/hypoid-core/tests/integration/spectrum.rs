//! The spectrum against the period the solver reports, two methods on the
//! same orbit: a period-2 orbit (fig05d on its up branch near ω = 1.46) has
//! a line at half the mesh frequency, a period-1 orbit none.

use hypoid_core::spectrum::{Signal, spectrum};
use hypoid_core::{Direction, Preset, Status, SweepSettings, collect, trace};

#[test]
fn a_period_two_orbit_has_a_subharmonic_and_a_period_one_orbit_none() {
    let p = Preset::load("fig05d").unwrap().1;
    let mut s = SweepSettings {
        grid: p.grid,
        ..SweepSettings::default()
    };
    // the up branch to 1.46, so that the trace starts on it
    s.grid.to = 1.46;
    let up = collect(&p.params, &s, Direction::Up);
    let last = up.last().unwrap();
    assert_eq!(
        (last.status, last.period),
        (Status::Ok, Some(2)),
        "{last:?}"
    );
    let (_, tr) = trace(&p.params, &s, 1.46, Some(last.end), 8, 128, &|| false).unwrap();
    let sp = spectrum(&tr, Signal::Force, 128, 3.0).unwrap();
    let at = |o: f64| sp.amplitude[sp.order.iter().position(|&x| x == o).unwrap()];
    let fundamental = at(1.0).max(at(2.0));
    assert!(
        at(0.5) > 1e-2 * fundamental,
        "no subharmonic: {} against {fundamental}",
        at(0.5)
    );
    // off the orbit's lines (quarter orders) nothing but round-off
    assert!(at(0.25) < 1e-6 * fundamental, "{}", at(0.25));

    let (pt, tr) = trace(&p.params, &s, 0.5, None, 8, 128, &|| false).unwrap();
    assert_eq!(pt.period, Some(1));
    let sp = spectrum(&tr, Signal::Force, 128, 3.0).unwrap();
    let at = |o: f64| sp.amplitude[sp.order.iter().position(|&x| x == o).unwrap()];
    assert!(at(0.5) < 1e-6 * at(1.0), "{} against {}", at(0.5), at(1.0));
}
