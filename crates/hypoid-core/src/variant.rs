//! The model variants of the paper: which nonlinearities are kept (the
//! `model` parameter of every case).

use serde::{Deserialize, Serialize};

/// Which nonlinearities are kept (MODEL.md, "Model variants").
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default, strum::VariantArray,
)]
#[serde(rename_all = "snake_case")]
pub enum Variant {
    /// Eq. 31/37: backlash and asymmetric drive/coast stiffness.
    #[default]
    Full,
    /// Eq. 38: no backlash (d = 0), asymmetric stiffness switching at p = 0.
    AsymmetryOnly,
    /// Eq. 40: backlash, coast side equal to drive (rk = 1, k2 = k1).
    BacklashOnly,
    /// Eq. 42: backlash and rk, coast variation equal to drive (k2 = k1).
    EqualVariation,
    /// Eq. 43: linear time-varying, d = 0, rk = 1, k2 = k1.
    Ltv,
}

impl Variant {
    /// Dead-zone half-width of the variant.
    pub fn backlash(self) -> f64 {
        match self {
            Variant::Full | Variant::BacklashOnly | Variant::EqualVariation => 1.0,
            Variant::AsymmetryOnly | Variant::Ltv => 0.0,
        }
    }

    /// Whether the coast flank keeps its own stiffness ratio rk (else rk = 1).
    pub fn keeps_rk(self) -> bool {
        matches!(
            self,
            Variant::Full | Variant::AsymmetryOnly | Variant::EqualVariation
        )
    }

    /// Whether the coast stiffness varies on its own (else k2 = k1).
    pub fn keeps_coast_variation(self) -> bool {
        matches!(self, Variant::Full | Variant::AsymmetryOnly)
    }
}
