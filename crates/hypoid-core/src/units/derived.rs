//! Whether what a gear section derives is usable: a quantity that
//! overflows to inf or underflows to 0 from valid fields (k1m = 1e-300
//! makes rk = inf) is refused, naming the fields that made it and the
//! quantity, so that a preset reports it at those fields.

use super::{DERIVED, FIELDS, GearData};
use crate::model::Params;
use crate::violation::{self, Violation};

impl GearData {
    /// Each quantity derived that is not usable (an overflow to inf, an
    /// underflow to 0), named by the fields that made it so: those which,
    /// set to an ordinary pair's value ([`ORDINARY`]), make it usable again.
    /// An overflow needs about 300 decades, a real pair's values are within
    /// a few of the ordinary one's: the field that moves it back is one far
    /// out. When no single field does, every field it is made of is named.
    pub(super) fn derivation_violations(&self) -> Vec<Violation> {
        let unusable = self.unusable();
        let mut errs = Vec::new();
        for (quantity, why) in &unusable {
            let (_, made_of) = MADE_OF
                .iter()
                .find(|(q, _)| q == quantity)
                .expect("every derived quantity says what it is made of");
            let fixes = |f: &&str| {
                let mut g = self.clone();
                let i = field_index(f);
                g.set(i, ORDINARY.get(i));
                g.unusable().iter().all(|(q, _)| q != quantity)
            };
            let mut by: Vec<&'static str> = made_of.iter().copied().filter(fixes).collect();
            if by.is_empty() {
                by = made_of.to_vec();
            }
            let named: Vec<String> = by
                .iter()
                .map(|f| format!("{f} = {}", violation::short(self.get(field_index(f)))))
                .collect();
            let verb = if by.len() == 1 { "makes" } else { "make" };
            let message = format!("gear {} {verb} {why}", and_list(&named));
            errs.push(Violation::between(&by, message));
        }
        errs
    }

    /// (quantity, "its value: why it is refused") for each derived quantity
    /// that is not usable; the model's parameters by their own bounds.
    fn unusable(&self) -> Vec<(&'static str, String)> {
        let mut p = Params::default();
        self.apply(&mut p);
        let mut out: Vec<(&'static str, String)> = p
            .validate()
            .err()
            .unwrap_or_default()
            .into_iter()
            .filter(|v| DERIVED.contains(&v.field()))
            .map(|v| (v.field(), v.message))
            .collect();
        let scales = self.scales();
        for (quantity, shown, v) in [
            ("omega_n", "ωn", scales.omega_n),
            ("force", "the force scale k1m·b", scales.force),
        ] {
            if !(v.is_finite() && v > 0.0) {
                let why = format!(
                    "{shown} = {}: must be a finite number > 0",
                    violation::short(v)
                );
                out.push((quantity, why));
            }
        }
        out
    }
}

/// An ordinary automotive pair (the `automotive-heavy` preset's).
const ORDINARY: GearData = GearData {
    ip: 2e-3,
    ig: 8e-2,
    lambda_pm: 0.025,
    lambda_gm: 0.1,
    k1m: 3e8,
    k2m: 2.7e8,
    b: 50e-6,
    tp: 1050.0,
    zeta: 0.05,
    ea: 10e-6,
    pinion_teeth: 11,
};

/// The fields each derived quantity is made of (the formulas of
/// [`GearData::derived`] and [`GearData::scales`]).
const MADE_OF: [(&str, &[&str]); 7] = [
    ("zeta", &["zeta"]),
    ("eta", &["ip", "ig", "lambda_pm", "lambda_gm"]),
    ("rk", &["k1m", "k2m"]),
    (
        "tp",
        &["ip", "ig", "lambda_pm", "lambda_gm", "k1m", "b", "tp"],
    ),
    ("ea", &["ea", "b"]),
    ("omega_n", &["ip", "ig", "lambda_pm", "lambda_gm", "k1m"]),
    ("force", &["k1m", "b"]),
];

/// The index in [`FIELDS`] of a field's name.
fn field_index(name: &str) -> usize {
    FIELDS
        .iter()
        .position(|(n, _, _)| *n == name)
        .expect("a field of the gear section")
}

/// "a", "a and b", "a, b and c".
fn and_list(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::tests::example;

    /// Each quantity changes with the fields [`MADE_OF`] lists and with no
    /// other: the list is the formulas', checked by perturbing each field.
    #[test]
    fn each_derived_quantity_is_made_of_the_fields_it_lists() {
        let g = example();
        let values = |g: &GearData| {
            let [zeta, eta, rk, tp, ea] = g.derived();
            let s = g.scales();
            [zeta, eta, rk, tp, ea, s.omega_n, s.force]
        };
        let base = values(&g);
        for (i, (field, _, _)) in FIELDS.iter().enumerate().take(10) {
            let mut h = g.clone();
            h.set(i, g.get(i) * 1.5 + 1e-6);
            let moved = values(&h);
            for (k, (q, made_of)) in MADE_OF.iter().enumerate() {
                let changed = (moved[k] - base[k]).abs() > 1e-12 * base[k].abs();
                assert_eq!(changed, made_of.contains(field), "{q} and {field}");
            }
        }
    }

    /// Valid fields whose derived quantities overflow or underflow are named,
    /// with the quantity: the one far out, or both of a pair that is.
    #[test]
    fn a_derived_quantity_out_of_range_names_the_fields_that_made_it() {
        let message = |g: &GearData| Violation::joined(&g.validate().unwrap_err());
        // rk = k2m/k1m = 2.7e8/1e-300 overflows
        let g = GearData {
            k1m: 1e-300,
            ..example()
        };
        // (k2m alone is ordinary: it is not named; T̃p = 5/4.4e-308 and
        // ωn = 6.6e-151 still are numbers)
        assert_eq!(
            message(&g),
            "gear k1m = 1e-300 makes rk = inf: must be a finite number"
        );
        assert_eq!(g.validate().unwrap_err()[0].fields, ["k1m"]);
        // η = λgm² Ip/(λpm² Ig) = 0.01·1e-200/(6.25e-4·1e200) underflows to 0:
        // either of the two far out brings it back
        let g = GearData {
            ip: 1e-200,
            ig: 1e200,
            ..example()
        };
        let errs = g.validate().unwrap_err();
        assert_eq!(errs[0].fields, ["ip", "ig"]);
        assert!(
            errs[0]
                .message
                .starts_with("gear ip = 1e-200 and ig = 1e200 make eta = 0: must be > 0"),
            "{}",
            errs[0].message
        );
        // k1m·b = 1e200 · 1e200 overflows; nothing else does (T̃p ∝ 1/(k1m b))
        let g = GearData {
            k1m: 1e200,
            b: 1e200,
            ea: 0.0,
            ..example()
        };
        let all = message(&g);
        assert!(all.contains("the force scale k1m·b = inf"), "{all}");
        // a real pair: nothing to say
        assert_eq!(example().validate(), Ok(()));
    }
}
