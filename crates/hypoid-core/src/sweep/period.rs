//! The period maps every solver is built on: the plain m-period map of the
//! state, and the map with its monodromy matrix from the variational
//! equations (saltation at every contact switch). Each period starts step
//! control afresh, so that a map is a smooth function of the state.

use crate::integrate::variational::{self, Variational};
use crate::integrate::{self, Failure, Observer, Span, State, Tolerances, Work, advance_system};
use crate::linalg::Mat2;
use crate::model::Gear;

/// Initial step of every period: fixed per frequency so that the period map is
/// a deterministic, smooth function of the state.
pub(crate) fn initial_step(gear: &Gear) -> f64 {
    gear.period().min(2.0 * std::f64::consts::PI) / 64.0
}

/// One period from phase 0 to phase 0 (time restarts at 0 each period: every
/// coefficient is T-periodic, and small t keeps full precision).
pub(crate) fn one_period(
    gear: &Gear,
    tol: integrate::Tolerances,
    x: State,
    obs: &mut impl Observer,
) -> Result<(State, Work), (Failure, Work)> {
    integrate::advance(gear, tol, 0.0, gear.period(), x, initial_step(gear), obs)
}

/// `m` periods from the state x, the work added to `work`: the plain
/// m-period map, with `obs` watching.
pub(crate) fn march_periods(
    gear: &Gear,
    tol: integrate::Tolerances,
    (x, m): ([f64; 2], usize),
    obs: &mut impl Observer,
    work: &mut Work,
) -> Result<[f64; 2], Failure> {
    let mut s = State {
        p: x[0],
        v: x[1],
        mode: gear.mode_of(x[0], x[1]),
    };
    for _ in 0..m {
        let (ns, w) = one_period(gear, tol, s, obs).map_err(|(f, w)| {
            *work += w;
            f
        })?;
        *work += w;
        s = ns;
    }
    Ok([s.p, s.v])
}

/// The m-period map from x and its monodromy matrix.
pub struct PeriodMap {
    pub end: [f64; 2],
    pub phi: Mat2,
    /// The state and the monodromy after each of the m periods (the last
    /// are `end` and `phi`): where a shorter map closes already.
    pub strobe: Vec<([f64; 2], Mat2)>,
}

/// Integrates the state with its variational equations over `m` periods.
/// `saltation: false` exists only to show, in a test, that it is needed.
pub fn period_map(
    gear: &Gear,
    tol: Tolerances,
    (x, m): ([f64; 2], usize),
    saltation: bool,
    work: &mut Work,
    obs: &mut impl Observer<6>,
) -> Result<PeriodMap, Failure> {
    let sys = Variational { gear, saltation };
    let mut y = variational::start(x);
    let mut mode = gear.mode_of(x[0], x[1]);
    let mut strobe = Vec::with_capacity(m);
    for _ in 0..m {
        let span = Span {
            t: 0.0,
            t_end: gear.period(),
            h0: initial_step(gear),
        };
        let r = advance_system(&sys, tol, span, y, mode, obs);
        match r {
            Ok((ny, nm, w)) => {
                *work += w;
                y = ny;
                mode = nm;
                strobe.push(([y[0], y[1]], variational::matrix(&y)));
            }
            Err((f, w)) => {
                *work += w;
                return Err(f);
            }
        }
    }
    Ok(PeriodMap {
        end: [y[0], y[1]],
        phi: variational::matrix(&y),
        strobe,
    })
}
