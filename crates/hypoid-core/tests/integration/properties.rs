//! Random cases across and beyond the valid ranges: a case is refused by
//! validation with a message naming the parameter, or every point it gives
//! is finite or flagged. Nothing panics.
//!
//! CI runs 64 cases; a long run: `PROPTEST_CASES=10000 cargo test --release
//! -p hypoid-core --test integration -- properties:: --skip map_properties`
//! (recorded in RELIABILITY.md).

use hypoid_core::names::Named;
use hypoid_core::{
    Direction, Grid, Method, ParamId, Params, Status, SweepSettings, Variant, collect, trace,
};
use proptest::prelude::*;

/// Mostly valid parameters (so that the solver is exercised), with one in
/// eight values anywhere in [−3, 6] whatever its bound.
fn params() -> impl Strategy<Value = Params> {
    let values = prop::collection::vec((-3.0f64..6.0, 0..8u8), ParamId::ALL.len());
    (values, 0..Variant::all().len()).prop_map(|(v, m)| {
        let mut p = Params {
            model: Variant::all()[m],
            ..Params::default()
        };
        for (id, (x, wild)) in ParamId::ALL.iter().zip(v) {
            let x = if wild == 0 {
                x
            } else {
                match id {
                    ParamId::K1a | ParamId::K2a | ParamId::LambdaPa | ParamId::LambdaGa => x / 6.5,
                    ParamId::Zeta => x.abs() / 10.0,
                    ParamId::Eta | ParamId::Rk => x.abs() + 0.01,
                    _ => x,
                }
            };
            p.set(*id, x);
        }
        p
    })
}

fn check_points(points: &[hypoid_core::SweepPoint]) -> Result<(), TestCaseError> {
    for p in points {
        if p.status == Status::Ok {
            let m = &p.metrics;
            for v in [
                m.f_rms, m.f_mean, m.f_max, m.f_min, m.p_rms, m.p_mean, m.p_max, m.p_min,
            ] {
                prop_assert!(
                    v.is_finite(),
                    "ω = {}: a non-finite metric in an ok point",
                    p.omega
                );
            }
            if let Some(f) = p.floquet {
                prop_assert!(f.max_modulus().is_finite());
            }
        } else {
            prop_assert!(!p.status.name().is_empty());
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(64),
        .. ProptestConfig::default()
    })]

    #[test]
    fn a_case_is_refused_or_solved_to_finite_or_flagged_points(
        p in params(),
        from in 0.05f64..3.0,
        width in 0.01f64..0.5,
        march in any::<bool>(),
    ) {
        if let Err(v) = p.validate() {
            // refused, naming a parameter
            prop_assert!(v.iter().all(|x| ParamId::parse(x.field()).is_some()), "{v:?}");
            return Ok(());
        }
        let s = SweepSettings {
            grid: Grid { from, to: from + width, step: width / 2.0 },
            method: if march { Method::March } else { Method::Shoot },
            max_evals: 300_000,
            ..SweepSettings::default()
        };
        prop_assert!(s.validate().is_ok());
        let up = collect(&p, &s, Direction::Up);
        prop_assert_eq!(up.len(), 3);
        check_points(&up)?;
        // and a short trace from rest
        if let Ok((point, tr)) = trace(&p, &s, from, None, 1, 16, &|| false) {
            check_points(&[point])?;
            prop_assert!(tr.p.iter().chain(&tr.v).chain(&tr.f).all(|x| x.is_finite()));
        }
    }
}
