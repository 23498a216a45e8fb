//! The numeric parameters: one table declares each parameter's field in
//! [`Params`] (and so its name in files and `--set`), its [`ParamId`], its
//! label, whether it is an angle, its step, its valid range, its Table 1
//! value and its description. Everything else reads them from here.

use crate::harmonics::Harmonics;
use crate::names::Named;
use crate::variant::Variant;
use crate::violation::{self, Violation};
use serde::{Deserialize, Serialize};

/// The values a parameter may take.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bound {
    /// Any finite number.
    Finite,
    /// ≥ the value.
    AtLeast(f64),
    /// > the value.
    Above(f64),
    /// |x| < the value: keeps a stiffness or radius positive.
    AbsBelow(f64),
}

impl Bound {
    /// Why `v` is out of bounds, if it is (`v` is finite).
    fn refuse(self, name: &str, v: f64) -> Option<String> {
        match self {
            Bound::Finite => None,
            Bound::AtLeast(b) => (v < b).then(|| format!("must be >= {b}")),
            Bound::Above(b) => (v <= b).then(|| format!("must be > {b}")),
            Bound::AbsBelow(b) => {
                (v.abs() >= b).then(|| format!("|{name}| must be below {b} (keeps it positive)"))
            }
        }
    }
}

/// What the table says of one parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spec {
    /// The paper's symbol, as the explorer labels the parameter.
    pub label: &'static str,
    /// In units of π, in files and on screen.
    pub angle: bool,
    /// The explorer's default step for ←/→.
    pub step: f64,
    pub bound: Bound,
    pub description: &'static str,
}

macro_rules! parameters {
    ($(
        #[doc = $doc:literal]
        $id:ident => $field:ident, $label:literal, angle: $angle:literal, step: $step:literal,
            bound: $bound:expr, table1: $default:literal;
    )*) => {
        /// Dimensionless parameters under their file names. Angles are in units of π.
        #[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
        #[serde(deny_unknown_fields, default)]
        pub struct Params {
            /// Which nonlinearities are kept.
            pub model: Variant,
            $(#[doc = $doc] pub $field: f64,)*
            /// Higher mesh harmonics, j ≥ 2; none in the paper's cases.
            #[serde(skip_serializing_if = "Harmonics::is_empty")]
            pub harmonics: Harmonics,
        }

        impl Default for Params {
            /// Table 1, heavy load.
            fn default() -> Self {
                Params { model: Variant::Full, $($field: $default,)* harmonics: Harmonics::default() }
            }
        }

        /// One numeric parameter of [`Params`].
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum ParamId {
            $(#[doc = $doc] $id,)*
        }

        impl ParamId {
            /// Every parameter, in the order the user sees them.
            pub const ALL: &'static [ParamId] = &[$(ParamId::$id,)*];

            /// The name in files and `--set`: the field of [`Params`].
            pub fn name(self) -> &'static str {
                match self { $(ParamId::$id => stringify!($field),)* }
            }

            pub fn spec(self) -> Spec {
                match self {
                    $(ParamId::$id => Spec {
                        label: $label,
                        angle: $angle,
                        step: $step,
                        bound: $bound,
                        description: $doc.trim_ascii(),
                    },)*
                }
            }
        }

        impl Params {
            pub fn get(&self, id: ParamId) -> f64 {
                match id { $(ParamId::$id => self.$field,)* }
            }

            pub fn get_mut(&mut self, id: ParamId) -> &mut f64 {
                match id { $(ParamId::$id => &mut self.$field,)* }
            }
        }
    };
}

parameters! {
    /// Pinion torque, the mean load (2.01 heavy, 0.4 light)
    Tp => tp, "Tp", angle: false, step: 0.1, bound: Bound::Finite, table1: 2.01;
    /// Mesh damping ratio
    Zeta => zeta, "ζ", angle: false, step: 0.01, bound: Bound::AtLeast(0.0), table1: 0.05;
    /// Inertia ratio of the pinion to the gear side
    Eta => eta, "η", angle: false, step: 0.01, bound: Bound::Above(0.0), table1: 0.74;
    /// Coast to drive mesh stiffness ratio
    Rk => rk, "rk", angle: false, step: 0.01, bound: Bound::Above(0.0), table1: 1.24;
    /// Amplitude of the pinion's directional rotation radius variation
    LambdaPa => lambda_pa, "λpa", angle: false, step: 0.01, bound: Bound::AbsBelow(1.0), table1: 0.01;
    /// Amplitude of the gear's directional rotation radius variation
    LambdaGa => lambda_ga, "λga", angle: false, step: 0.01, bound: Bound::AbsBelow(1.0), table1: 0.01;
    /// Phase of the pinion's rotation radius variation (units of π)
    PhiP => phi_p, "φp", angle: true, step: 0.01, bound: Bound::Finite, table1: 0.22;
    /// Phase of the gear's rotation radius variation (units of π)
    PhiG => phi_g, "φg", angle: true, step: 0.01, bound: Bound::Finite, table1: 0.22;
    /// Amplitude of the transmission error excitation
    Ea => ea, "ea", angle: false, step: 0.01, bound: Bound::Finite, table1: 0.49;
    /// Phase of the transmission error excitation (units of π)
    PhiE => phi_e, "φe", angle: true, step: 0.01, bound: Bound::Finite, table1: 0.74;
    /// Amplitude of the drive side mesh stiffness variation
    K1a => k1a, "k1a", angle: false, step: 0.01, bound: Bound::AbsBelow(1.0), table1: 0.05;
    /// Amplitude of the coast side mesh stiffness variation
    K2a => k2a, "k2a", angle: false, step: 0.01, bound: Bound::AbsBelow(1.0), table1: 0.05;
    /// Phase of the drive side stiffness variation (units of π)
    PhiK1 => phi_k1, "φk1", angle: true, step: 0.01, bound: Bound::Finite, table1: -0.57;
    /// Phase of the coast side stiffness variation (units of π)
    PhiK2 => phi_k2, "φk2", angle: true, step: 0.01, bound: Bound::Finite, table1: -0.75;
}

impl ParamId {
    pub fn parse(name: &str) -> Option<ParamId> {
        ParamId::ALL.iter().copied().find(|p| p.name() == name)
    }

    /// Whether the model variant reads this parameter (the others replace
    /// rk by 1, or the coast variation by the drive one).
    pub fn used_by(self, v: Variant) -> bool {
        match self {
            ParamId::Rk => v.keeps_rk(),
            ParamId::K2a | ParamId::PhiK2 => v.keeps_coast_variation(),
            _ => true,
        }
    }

    /// "tp, zeta, …": every name, for messages.
    pub fn names() -> String {
        let n: Vec<_> = ParamId::ALL.iter().map(|p| p.name()).collect();
        n.join(", ")
    }
}

/// The name of the variant field in files and `--set`.
pub const MODEL_FIELD: &str = "model";

/// Why a parameter could not be set from text.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum SetError {
    #[error("model: unknown variant `{0}` (expected {choices})", choices = Variant::choices())]
    UnknownVariant(String),
    #[error("unknown parameter `{0}` (expected {MODEL_FIELD} or one of {names})", names = ParamId::names())]
    UnknownParam(String),
    #[error("{name}: `{text}` is not a number")]
    NotANumber { name: String, text: String },
    /// `--set` without its `=`.
    #[error("expected KEY=VALUE")]
    NoEquals,
}

/// Where a message is all the caller keeps.
impl From<SetError> for String {
    fn from(e: SetError) -> String {
        e.to_string()
    }
}

impl Params {
    pub fn set(&mut self, id: ParamId, value: f64) {
        *self.get_mut(id) = value;
    }

    /// Sets a parameter (or `model`) from text, as `--set key=value` gives it.
    pub fn set_text(&mut self, name: &str, text: &str) -> Result<(), SetError> {
        let text = text.trim();
        if name == MODEL_FIELD {
            self.model =
                Variant::parse(text).ok_or_else(|| SetError::UnknownVariant(text.into()))?;
            return Ok(());
        }
        let id = ParamId::parse(name).ok_or_else(|| SetError::UnknownParam(name.into()))?;
        let v = text.parse::<f64>().map_err(|_| SetError::NotANumber {
            name: name.into(),
            text: text.into(),
        })?;
        self.set(id, v);
        Ok(())
    }

    /// Applies one `KEY=VALUE` of `--set`; the parameter it set, if not
    /// `model`.
    pub fn assign(&mut self, kv: &str) -> Result<Option<ParamId>, SetError> {
        let (k, v) = kv.split_once('=').ok_or(SetError::NoEquals)?;
        self.set_text(k.trim(), v)?;
        Ok(ParamId::parse(k.trim()))
    }

    /// Every violated constraint, one per parameter at most, naming it.
    pub fn validate(&self) -> Result<(), Vec<Violation>> {
        let mut out = Vec::new();
        for &id in ParamId::ALL {
            let v = self.get(id);
            let why = if v.is_finite() {
                id.spec().bound.refuse(id.name(), v)
            } else {
                Some("must be a finite number".into())
            };
            if let Some(why) = why {
                out.push(Violation::new(
                    id.name(),
                    format!("{} = {}: {why}", id.name(), violation::short(v)),
                ));
            }
        }
        let first = [self.lambda_pa, self.lambda_ga, self.ea, self.k1a, self.k2a];
        out.extend(self.harmonics.validate(first).err().unwrap_or_default());
        violation::result(out)
    }

    /// The parameters the model variant ignores.
    pub fn ignored(&self) -> impl Iterator<Item = ParamId> + '_ {
        ParamId::ALL
            .iter()
            .copied()
            .filter(|p| !p.used_by(self.model))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_the_file_fields() {
        // The RON writer names the fields; the registry must name the same.
        let ron = ron::to_string(&Params::default()).unwrap();
        for &id in ParamId::ALL {
            assert!(ron.contains(&format!("{}:", id.name())), "{ron}");
            assert_eq!(ParamId::parse(id.name()), Some(id));
        }
        assert_eq!(ParamId::ALL.len(), 14);
    }

    #[test]
    fn validation_names_every_violation_once() {
        let p = Params {
            zeta: -1.0,
            rk: 0.0,
            k1a: 1.0,
            tp: f64::NAN,
            eta: f64::NAN,
            ..Params::default()
        };
        let errs = p.validate().unwrap_err();
        let fields: Vec<_> = errs
            .iter()
            .map(super::super::violation::Violation::field)
            .collect();
        assert_eq!(fields, ["tp", "zeta", "eta", "rk", "k1a"], "{errs:?}");
        for v in &errs {
            assert!(v.message.starts_with(v.field()), "{v:?}");
        }
        assert!(Params::default().validate().is_ok());
    }

    #[test]
    fn set_text_reports_bad_names_and_values() {
        let mut p = Params::default();
        p.set_text("rk", "0.5").unwrap();
        assert_eq!(p.rk, 0.5);
        p.set_text("model", "ltv").unwrap();
        assert_eq!(p.model, Variant::Ltv);
        let e = p.set_text("rkk", "1").unwrap_err();
        assert_eq!(e, SetError::UnknownParam("rkk".into()));
        let e = e.to_string();
        assert!(e.contains("rkk") && e.contains("lambda_pa"), "{e}");
        assert!(
            p.set_text("rk", "x")
                .unwrap_err()
                .to_string()
                .contains("rk")
        );
        let e = p.set_text("model", "spur").unwrap_err();
        assert_eq!(e, SetError::UnknownVariant("spur".into()));
        assert!(e.to_string().contains("spur"));
    }

    /// The typed errors say what the strings before them said, to the byte.
    #[test]
    fn set_errors_keep_their_messages() {
        let mut p = Params::default();
        assert_eq!(
            p.set_text("rk", " x ").unwrap_err().to_string(),
            "rk: `x` is not a number"
        );
        assert_eq!(
            p.assign("rk").unwrap_err().to_string(),
            "expected KEY=VALUE"
        );
        assert_eq!(
            p.set_text("model", "spur").unwrap_err().to_string(),
            format!(
                "model: unknown variant `spur` (expected {})",
                Variant::choices()
            )
        );
        assert_eq!(
            p.set_text("rkk", "1").unwrap_err().to_string(),
            format!(
                "unknown parameter `rkk` (expected model or one of {})",
                ParamId::names()
            )
        );
    }

    #[test]
    fn each_variant_ignores_what_it_replaces() {
        let ignored = |v| {
            let p = Params {
                model: v,
                ..Params::default()
            };
            p.ignored().map(super::ParamId::name).collect::<Vec<_>>()
        };
        assert!(ignored(Variant::Full).is_empty());
        assert!(ignored(Variant::AsymmetryOnly).is_empty());
        assert_eq!(ignored(Variant::EqualVariation), ["k2a", "phi_k2"]);
        assert_eq!(ignored(Variant::BacklashOnly), ["rk", "k2a", "phi_k2"]);
        assert_eq!(ignored(Variant::Ltv), ["rk", "k2a", "phi_k2"]);
    }
}
