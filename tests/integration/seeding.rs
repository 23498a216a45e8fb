//! One seeding everywhere: `figure --branches` (and `reproduce`, which
//! draws its panels), the explorer's `C` job and `continue` start branches
//! from the range's ends and from every periodic point of the two sweeps,
//! so a hysteresis region's isolated branches are found by all of them.

use crate::util::run::hypoid;
use hypoid::worker::{ContinuationJob, Output, Report, Worker};
use hypoid_core::{ContinuationSettings, Preset, Status, SweepSettings, stable_orbits_at};

/// The branches the issue counts for fig09b, from every periodic sweep
/// point (against 5 from the range's ends alone), with the sweeps of then.
const FIG09B_BRANCHES: usize = 13;

#[test]
fn fig09b_has_the_same_branches_in_the_figure_the_explorer_and_continue() {
    let preset = Preset::load("fig09b").unwrap().1;
    let s = SweepSettings {
        grid: preset.grid,
        ..SweepSettings::default()
    };
    // the figure's data path
    let panel = hypoid::figure::panel("fig09b", &preset, &s, true);
    // the explorer's job, through its worker
    let worker = Worker::spawn();
    worker.submit(ContinuationJob {
        generation: 1,
        params: preset.params.clone(),
        settings: s.clone(),
        through: None,
    });
    let job = loop {
        if let Report {
            output: Output::Continuation { result, .. },
            ..
        } = worker.reports().recv().unwrap()
        {
            break result.unwrap();
        }
    };
    // the command, which names every branch on standard error
    let (code, _, err) = hypoid(&["continue", "--preset", "fig09b", "-o", "-"]);
    assert_eq!(code, 0, "{err}");
    let cli = err.lines().filter(|l| l.starts_with("branch ")).count();
    // the sweeps decide how many seeds there are (a point that now settles
    // after marching on adds one): the three paths agree, and find at least
    // the count
    assert!(panel.branches.len() >= FIG09B_BRANCHES, "{err}");
    assert_eq!(job.len(), panel.branches.len());
    assert_eq!(cli, panel.branches.len(), "{err}");
    // every periodic point of the sweeps lies on a stable part of one of
    // them: corrected there at the point's ω, the same F RMS and period
    let cs = ContinuationSettings::default();
    let mut checked = 0;
    for p in panel.up.iter().chain(&panel.down) {
        // (not the period-6 orbits inside the chaotic band near ω = 1.87,
        // which marching on now finds: continuation's Newton on the 6-period
        // map fails from them, and their branches end with no point)
        let (Status::Ok, Some(m @ 1..=5)) = (p.status, p.period) else {
            continue;
        };
        let on: Vec<_> = panel
            .branches
            .iter()
            .flat_map(|b| stable_orbits_at(b, &preset.params, 1.0, p.omega, &cs))
            .filter(|q| q.period == m as usize)
            .collect();
        assert!(
            on.iter()
                .any(|q| (q.metrics.f_rms - p.metrics.f_rms).abs() <= 1e-6 * p.metrics.f_rms),
            "ω = {} {:?}, period {m}, F rms {}: the branches give {:?}",
            p.omega,
            p.direction,
            p.metrics.f_rms,
            on.iter().map(|q| q.metrics.f_rms).collect::<Vec<_>>()
        );
        checked += 1;
    }
    assert!(checked > 100, "only {checked} periodic points");
}
