//! Where the down sweep starts (`DownStart`): from rest at the top ω, or
//! chained to the up sweep's end state, as a run-down test continues a
//! run-up.

use hypoid_core::map::differ;
use hypoid_core::{
    self, Direction, DownStart, Grid, Preset, SweepPoint, SweepSettings, collect, collect_both,
};

fn settings(grid: Grid, down_start: DownStart) -> SweepSettings {
    SweepSettings {
        grid,
        down_start,
        ..SweepSettings::default()
    }
}

/// fig03 up to ω = 0.88, inside its multi-valued region: the up sweep ends
/// on the resonant branch (F RMS ≈ 3.3), while from rest the top point
/// settles on the low one (≈ 0.9), as the full sweep's down branch has it.
fn fig03_to_088(down_start: DownStart) -> (Vec<SweepPoint>, Vec<SweepPoint>) {
    let (_, p) = Preset::load("fig03").unwrap();
    let grid = Grid {
        from: 0.7,
        to: 0.88,
        step: 0.01,
    };
    collect_both(&p.params, &settings(grid, down_start))
}

#[test]
fn chained_the_down_sweeps_first_point_is_the_up_sweeps_last_orbit() {
    let (up, down) = fig03_to_088(DownStart::UpEnd);
    let (last, first) = (up.last().unwrap(), &down[0]);
    assert!((last.omega - first.omega).abs() < 1e-12);
    // the same ω continued from its own end state is the same orbit
    let (a, b) = (last.metrics.f_rms, first.metrics.f_rms);
    assert!((a - b).abs() <= 1e-9 * a.abs(), "{a} against {b}");
    assert_eq!(last.period, first.period);
    assert_eq!(differ(last, first), Some(false));
    assert!(a > 2.0, "the up sweep ended off the resonant branch: {a}");
}

#[test]
fn from_rest_the_down_sweep_starts_on_the_other_branch() {
    let (up, down) = fig03_to_088(DownStart::Rest);
    let (last, first) = (up.last().unwrap(), &down[0]);
    assert_eq!(differ(last, first), Some(true));
    assert!(first.metrics.f_rms < 0.5 * last.metrics.f_rms);
}

#[test]
fn a_chained_down_sweep_alone_is_the_one_both_sweeps_give() {
    // `collect(Down)` solves the up sweep itself first (unreported);
    // `collect_both` hands its own up sweep's end over: the same points.
    let (_, p) = Preset::load("fig03").unwrap();
    let s = settings(
        Grid {
            from: 0.8,
            to: 0.88,
            step: 0.02,
        },
        DownStart::UpEnd,
    );
    let alone = collect(&p.params, &s, Direction::Down);
    let (_, both) = collect_both(&p.params, &s);
    assert_eq!(alone.len(), both.len());
    for (a, b) in alone.iter().zip(&both) {
        assert_eq!(a.omega, b.omega);
        assert_eq!(a.metrics.f_rms.to_bits(), b.metrics.f_rms.to_bits());
    }
    // and the up sweep does not depend on where the down one starts
    let rest = SweepSettings {
        down_start: DownStart::Rest,
        ..s.clone()
    };
    let up = |s: &SweepSettings| collect(&p.params, s, Direction::Up);
    assert_eq!(up(&s), up(&rest));
}

/// fig09c (issue 19 asks whether its period-2 band at high ω depends on the
/// down sweep's start): here it does not. The up sweep's period-1 orbit
/// nears its stability limit by ω ≈ 1.92 (largest multiplier > 0.95) and
/// the up sweep leaves it for period 2, so chained or from rest the down
/// sweep is on the period-2 branch over the top of the range.
#[test]
fn fig09c_has_its_period_2_band_at_high_omega_from_rest_and_chained() {
    let (_, p) = Preset::load("fig09c").unwrap();
    for down_start in [DownStart::Rest, DownStart::UpEnd] {
        let (up, down) = collect_both(&p.params, &settings(p.grid, down_start));
        let near = up
            .iter()
            .find(|x| (x.omega - 1.92).abs() < 1e-9)
            .and_then(|x| x.floquet)
            .expect("period 1 at ω = 1.92, examined");
        assert!(near.near_bifurcation(), "{down_start:?}: {near:?}");
        let band: Vec<_> = down.iter().filter(|x| x.omega >= 1.7 - 1e-9).collect();
        assert_eq!(band.len(), 31);
        for x in band {
            assert_eq!(x.period, Some(2), "{down_start:?} at ω = {}", x.omega);
        }
    }
}
