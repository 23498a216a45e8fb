//! Synthetic basin maps and stability strips for the basin tests and the
//! snapshots: no solver, no clock.

use hypoid::tui::app::{App, BasinView, StabilityView};
use hypoid_core::basin::{Attractor, AttractorKind, Basins, Cell, DIVERGED, NO_ATTRACTOR};
use hypoid_core::{Grid, Impact, Metrics};

/// A synthetic basin map of fig03 at ω 0.85 on a 21 × 11 grid: attractor
/// 1 (double-sided, F RMS 2.5) where p0 > 0, attractor 0 (single-sided,
/// 0.9) elsewhere, none in one corner, diverged in another.
pub(crate) fn synthetic_basins() -> Basins {
    let p = Grid {
        from: -5.0,
        to: 5.0,
        step: 0.5,
    };
    let v = Grid {
        from: -5.0,
        to: 5.0,
        step: 1.0,
    };
    let mut cells = Vec::new();
    for j in 0..v.len() {
        for i in 0..p.len() {
            let (p0, v0) = (p.omega(i), v.omega(j));
            let attractor = match (i, j) {
                (0, 0) => NO_ATTRACTOR,
                (20, 10) => DIVERGED,
                _ if p0 > 0.0 => 1,
                _ => 0,
            };
            cells.push(Cell {
                p0,
                v0,
                attractor,
                periods: 3,
            });
        }
    }
    let orbit = |id: usize, f_rms: f64, impact: Impact| Attractor {
        id,
        kind: AttractorKind::Periodic,
        period: Some(1),
        impact,
        metrics: Metrics {
            f_rms,
            ..Metrics::NAN
        },
        x0: [0.0, 0.0],
        floquet: None,
        lyapunov: None,
        strobe: Vec::new(),
        fraction: 0.0,
        fraction_se: 0.0,
        branch: Some(id),
    };
    let mut saddle = orbit(2, 1.4, Impact::Single);
    saddle.kind = AttractorKind::Saddle;
    let n = cells.len();
    let mut b = Basins {
        omega: 0.85,
        p,
        v,
        attractors: vec![
            orbit(0, 0.9, Impact::Single),
            orbit(1, 2.5, Impact::Double),
            saddle,
        ],
        cells,
        done: n,
        work: hypoid_core::Work::default(),
    };
    b.set_fractions();
    b
}

/// fig03 with the synthetic basin map shown (no solver, no clock).
pub(crate) fn synthetic() -> App {
    let mut app = App::load("fig03").unwrap();
    app.restart();
    let b = synthetic_basins();
    app.results.basins = Some(BasinView {
        omega: 0.85,
        grids: Some((b.p, b.v)),
        size: (b.p.len(), b.v.len()),
        cell: (b.p.len() / 2, b.v.len() / 2),
        basins: Some(b),
        done: true,
        first_ms: Some(12),
        elapsed_ms: Some(34),
        failed: None,
    });
    app
}

/// The solved synthetic response with a synthetic stability strip: two
/// branches trading places along ω.
pub(crate) fn with_strip() -> App {
    let mut app = crate::util::screen::solved_app();
    let grid = app.setup.settings.grid;
    let n = grid.len();
    let b = synthetic_basins();
    let at = (0..n)
        .map(|i| {
            let f = i as f64 / (n - 1) as f64;
            let mut a = b.attractors[..2].to_vec();
            a[0].fraction = 1.0 - f;
            a[1].fraction = f;
            Some(a)
        })
        .collect();
    app.results.stability = Some(StabilityView {
        grids: Some((b.p, b.v)),
        at,
        done: Some(Ok(())),
    });
    app
}
