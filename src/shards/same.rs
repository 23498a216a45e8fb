//! What identifies an attractor across shards: its `# attractor:` line
//! read back into the core's [`Attractor`] (kind, period, x0 and strobe
//! points), so that shards are matched by the rule a run matches by,
//! [`same_attractor`].

use hypoid_core::basin::{Attractor, same_attractor};
use hypoid_core::{Impact, Metrics};
use serde_json::Value;

/// An attractor line's identity.
#[derive(Clone, Debug, PartialEq)]
pub struct Identity(Attractor);

impl Identity {
    /// From an attractor line's JSON; `None` if a field is missing.
    pub fn of(v: &Value) -> Option<Identity> {
        let num = |k: &str| v.get(k)?.as_f64();
        Some(Identity(Attractor {
            id: 0,
            kind: serde_json::from_value(v.get("kind")?.clone()).ok()?,
            period: match v.get("period")? {
                Value::Null => None,
                p => Some(u32::try_from(p.as_u64()?).ok()?),
            },
            impact: Impact::None,
            metrics: Metrics::NAN,
            x0: [num("x0_p")?, num("x0_v")?],
            floquet: None,
            lyapunov: None,
            strobe: serde_json::from_value(v.get("strobe")?.clone()).ok()?,
            fraction: 0.0,
            fraction_se: 0.0,
            branch: None,
        }))
    }

    pub fn attracts(&self) -> bool {
        self.0.kind.attracts()
    }
}

/// Whether `a` and `b` are one attractor (or one listed unstable orbit).
pub fn same(a: &Identity, b: &Identity) -> bool {
    same_attractor(&a.0, &b.0)
}
