//! The rows of a preset's gear section: its dimensional quantities, each
//! changed by a relative step (× (1 ± step)) or typed in SI; every change
//! derives the model again, so ζ, η, rk, Tp and ea follow. Those five are
//! then the gear section's to decide, not typed on their own.

use super::{RowError, Setup, check, num};
use hypoid_core::ParamId;
use hypoid_core::units::{self, FIELDS};

/// Default relative step of a quantity: 1 %.
pub const STEP: f64 = 0.01;

pub fn label(i: usize) -> &'static str {
    FIELDS[i].1
}

/// A quantity as shown: short, in SI, with its unit.
pub fn value(s: &Setup, i: usize) -> String {
    match &s.gear {
        Some(g) => format!("{} {}", text(g.get(i)), FIELDS[i].2)
            .trim_end()
            .into(),
        None => "-".into(),
    }
}

/// Scientific form outside 1e-3 ..= 1e5, so that 3e8 and 5e-5 stay short.
pub fn text(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 || (1e-3..1e5).contains(&a) {
        num(v)
    } else {
        format!("{v:e}")
    }
}

pub fn edit_text(s: &Setup, i: usize) -> String {
    s.gear.as_ref().map_or(String::new(), |g| text(g.get(i)))
}

/// `s` with quantity `i` set to `v` and the model derived again.
pub fn with(s: &Setup, i: usize, v: f64) -> Result<Setup, RowError> {
    let mut out = s.clone();
    let Some(g) = out.gear.as_mut() else {
        return Err(RowError::NoGear);
    };
    g.set(i, v);
    g.validate()?;
    let g = g.clone();
    g.apply(&mut out.params);
    check(&out).map(|()| out)
}

pub fn nudge(s: &Setup, i: usize, dir: i32, step: f64) -> Result<Setup, RowError> {
    let v = s.gear.as_ref().map_or(0.0, |g| g.get(i));
    with(s, i, super::tidy(v * (1.0 + f64::from(dir) * step)))
}

/// Why a parameter cannot be changed on its own: the gear section decides it.
pub fn decided(s: &Setup, p: ParamId) -> Option<RowError> {
    let by = units::derived_by(p.name()).filter(|_| s.gear.is_some())?;
    Some(RowError::Decided {
        label: p.spec().label,
        by,
    })
}
