//! Whether two `# attractor:` lines of two shards name one attractor: an
//! orbit by its period and cycle (a point of one cycle on the other, to
//! 1e-4 relative, as the core tells orbits apart), a chaotic or
//! quasi-periodic attractor by the overlap of the two strobe clouds.

use hypoid_core::basin::AttractorKind;
use serde_json::Value;

/// Two cycle points this close (relative) are one orbit's: both converged
/// to the settling tolerance, 1e-8 by default.
const SAME_ORBIT: f64 = 1e-4;
/// Two clouds are one attractor if this share of one's points lies within
/// [`CLOUD_NEAR`] × its bounding box's diagonal of the other's.
const CLOUD_SHARE: f64 = 0.5;
const CLOUD_NEAR: f64 = 0.05;

/// What identifies an attractor across shards.
#[derive(Clone, Debug, PartialEq)]
pub struct Identity {
    pub kind: AttractorKind,
    pub period: Option<u32>,
    pub x0: [f64; 2],
    pub strobe: Vec<[f64; 2]>,
}

impl Identity {
    /// From an attractor line's JSON; `None` if a field is missing.
    pub fn of(v: &Value) -> Option<Identity> {
        let num = |k: &str| v.get(k)?.as_f64();
        Some(Identity {
            kind: serde_json::from_value(v.get("kind")?.clone()).ok()?,
            period: match v.get("period")? {
                Value::Null => None,
                p => Some(u32::try_from(p.as_u64()?).ok()?),
            },
            x0: [num("x0_p")?, num("x0_v")?],
            strobe: serde_json::from_value(v.get("strobe")?.clone()).ok()?,
        })
    }
}

fn orbit(k: AttractorKind) -> bool {
    !matches!(k, AttractorKind::Chaotic | AttractorKind::QuasiPeriodic)
}

/// Relative to the size of the motion, absolute near zero (as the core's).
fn dist(a: &[f64; 2], b: &[f64; 2]) -> f64 {
    let scale = 1.0f64.max(a[0].abs()).max(a[1].abs());
    (a[0] - b[0]).abs().max((a[1] - b[1]).abs()) / scale
}

/// Whether `a` and `b` are one attractor (or one listed unstable orbit).
pub fn same(a: &Identity, b: &Identity) -> bool {
    if a.kind != b.kind {
        return false;
    }
    if orbit(a.kind) {
        let on = |c: &[[f64; 2]], x: &[f64; 2]| c.iter().any(|y| dist(y, x) < SAME_ORBIT);
        return a.period == b.period && (on(&a.strobe, &b.x0) || on(&b.strobe, &a.x0));
    }
    covers(a, b) || covers(b, a)
}

/// Whether most of `b`'s cloud lies near `a`'s.
fn covers(a: &Identity, b: &Identity) -> bool {
    let near = CLOUD_NEAR * diagonal(&a.strobe);
    let close = |x: &[f64; 2]| {
        a.strobe
            .iter()
            .any(|c| (c[0] - x[0]).hypot(c[1] - x[1]) <= near)
    };
    let k = b.strobe.iter().filter(|x| close(x)).count();
    !b.strobe.is_empty() && k as f64 >= CLOUD_SHARE * b.strobe.len() as f64
}

/// The diagonal of the points' bounding box.
fn diagonal(points: &[[f64; 2]]) -> f64 {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for x in points {
        for i in 0..2 {
            lo[i] = lo[i].min(x[i]);
            hi[i] = hi[i].max(x[i]);
        }
    }
    (hi[0] - lo[0]).hypot(hi[1] - lo[1])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn orbit(period: u32, cycle: &[[f64; 2]], at: usize) -> Identity {
        Identity {
            kind: AttractorKind::Periodic,
            period: Some(period),
            x0: cycle[at],
            strobe: cycle.to_vec(),
        }
    }

    #[test]
    fn an_orbit_is_itself_from_any_point_of_its_cycle_and_not_a_neighbour() {
        let cycle = [[1.0, 2.0], [3.0, -1.0]];
        // the same period-2 orbit, entered at its other point, converged to 1e-8
        let moved = [[3.0 + 3e-8, -1.0], [1.0, 2.0 - 2e-8]];
        assert!(same(&orbit(2, &cycle, 0), &orbit(2, &moved, 0)));
        // 1e-3 away (relative to |x| = 3): another orbit
        let other = [[3.003, -1.0], [1.001, 2.0]];
        assert!(!same(&orbit(2, &cycle, 0), &orbit(2, &other, 0)));
        // the same points as a period-1 orbit: a different period
        assert!(!same(&orbit(2, &cycle, 0), &orbit(1, &cycle[..1], 0)));
        // a saddle at the same place is not the attractor
        let mut saddle = orbit(2, &cycle, 0);
        saddle.kind = AttractorKind::Saddle;
        assert!(!same(&orbit(2, &cycle, 0), &saddle));
    }

    #[test]
    fn clouds_are_one_attractor_when_they_overlap() {
        // two samplings of one circle (different phases), and a circle far off
        let ring = |phase: f64, centre: f64| -> Vec<[f64; 2]> {
            (0..200)
                .map(|k| {
                    let t = phase + f64::from(k) * std::f64::consts::TAU / 200.0;
                    [centre + t.cos(), t.sin()]
                })
                .collect()
        };
        let cloud = |pts: Vec<[f64; 2]>| Identity {
            kind: AttractorKind::Chaotic,
            period: None,
            x0: pts[0],
            strobe: pts,
        };
        assert!(same(&cloud(ring(0.0, 0.0)), &cloud(ring(0.013, 0.0))));
        assert!(!same(&cloud(ring(0.0, 0.0)), &cloud(ring(0.0, 5.0))));
    }
}
