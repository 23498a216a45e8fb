//! What is measured of a steady state: one table declares each metric's
//! field in [`Metrics`] (and so its CSV and JSON column), its [`Metric`], its
//! label, its unit and its description. Charts, writers and help read them
//! from here; `sweep/measure.rs` computes them.

use serde::{Deserialize, Serialize};

macro_rules! metrics {
    ($(
        #[doc = $doc:literal]
        $id:ident => $field:ident, $label:literal, unit: $unit:literal, si: $si:ident;
    )*) => {
        /// What is measured of one steady state.
        #[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
        pub struct Metrics {
            $(#[doc = $doc] pub $field: f64,)*
        }

        impl Metrics {
            /// Every metric unknown: a point that was not solved.
            pub const NAN: Metrics = Metrics { $($field: f64::NAN,)* };
        }

        /// One metric of [`Metrics`].
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum Metric {
            $(#[doc = $doc] $id,)*
        }

        impl Metric {
            /// Every metric, in column order.
            pub const ALL: &'static [Metric] = &[$(Metric::$id,)*];

            /// The column name: the field of [`Metrics`].
            pub fn name(self) -> &'static str {
                match self { $(Metric::$id => stringify!($field),)* }
            }

            /// How the chart and the help name it.
            pub fn label(self) -> &'static str {
                match self { $(Metric::$id => $label,)* }
            }

            /// The column of its value in SI units (`--units si`).
            pub fn si_name(self) -> &'static str {
                match self { $(Metric::$id => stringify!($si),)* }
            }

            /// The unit of the dimensionless model it is measured in.
            pub fn unit(self) -> &'static str {
                match self { $(Metric::$id => $unit,)* }
            }

            pub fn description(self) -> &'static str {
                match self { $(Metric::$id => $doc.trim_ascii(),)* }
            }

            /// Its value in a point's metrics.
            pub fn of(self, m: &Metrics) -> f64 {
                match self { $(Metric::$id => m.$field,)* }
            }
        }
    };
}

metrics! {
    /// RMS of the dynamic mesh force F about its mean (the paper's variational response)
    FRms => f_rms, "F rms", unit: "k·b", si: f_rms_n;
    /// Mean of the dynamic mesh force F
    FMean => f_mean, "F mean", unit: "k·b", si: f_mean_n;
    /// Largest dynamic mesh force F over the steady state
    FMax => f_max, "F max", unit: "k·b", si: f_max_n;
    /// Smallest dynamic mesh force F over the steady state
    FMin => f_min, "F min", unit: "k·b", si: f_min_n;
    /// RMS of the relative displacement p about its mean
    PRms => p_rms, "p rms", unit: "b", si: p_rms_um;
    /// Mean of the relative displacement p
    PMean => p_mean, "p mean", unit: "b", si: p_mean_um;
    /// Largest relative displacement p
    PMax => p_max, "p max", unit: "b", si: p_max_um;
    /// Smallest relative displacement p: it decides the impact class
    PMin => p_min, "p min", unit: "b", si: p_min_um;
}

impl Metric {
    /// A force (in k·b: newtons in SI), else a displacement (in b: µm).
    pub fn is_force(self) -> bool {
        self.unit() == "k·b"
    }

    pub fn parse(name: &str) -> Option<Metric> {
        Metric::ALL.iter().copied().find(|m| m.name() == name)
    }

    /// "f_rms, f_mean, …": every name, for messages.
    pub fn names() -> String {
        let n: Vec<_> = Metric::ALL.iter().map(|m| m.name()).collect();
        n.join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_the_serialized_fields_in_order() {
        let m = Metrics::NAN;
        let json = serde_json::to_value(m).unwrap();
        let keys: Vec<_> = json.as_object().unwrap().keys().cloned().collect();
        let mut names: Vec<_> = Metric::ALL.iter().map(|m| m.name().to_string()).collect();
        names.sort(); // serde_json's map is sorted
        assert_eq!(keys, names);
        for &id in Metric::ALL {
            assert_eq!(Metric::parse(id.name()), Some(id));
            assert!(!id.label().is_empty() && !id.description().is_empty());
        }
    }
}
