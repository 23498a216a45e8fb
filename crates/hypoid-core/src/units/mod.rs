//! Physical units (MODEL.md, "Physical units"): a preset's optional gear
//! section gives the dimensional quantities of the pair, from which the
//! dimensionless model is derived (ωn, the equivalent mass, η, rk, T̃p, ẽa),
//! and the scales that turn results back into rpm, Hz, N and µm.

mod derived;

use crate::model::Params;
use crate::violation::{self, Violation};
use serde::{Deserialize, Serialize};

/// The dimensional quantities of a hypoid pair, in SI units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GearData {
    /// Pinion mass moment of inertia Ip [kg·m²].
    pub ip: f64,
    /// Gear mass moment of inertia Ig [kg·m²].
    pub ig: f64,
    /// Mean directional rotation radius of the pinion λpm [m].
    pub lambda_pm: f64,
    /// Mean directional rotation radius of the gear λgm [m].
    pub lambda_gm: f64,
    /// Mean drive-side mesh stiffness k1m [N/m].
    pub k1m: f64,
    /// Mean coast-side mesh stiffness k2m [N/m].
    pub k2m: f64,
    /// Backlash half-width b [m] (the backlash is 2b).
    pub b: f64,
    /// Mean pinion torque Tp [N·m].
    pub tp: f64,
    /// Mesh damping ratio ζ.
    pub zeta: f64,
    /// Amplitude of the unloaded static transmission error ea [m].
    pub ea: f64,
    /// Pinion tooth count: one mesh cycle per tooth.
    pub pinion_teeth: u32,
}

/// The quantities in file order: name, label, unit (labels apart from the
/// dimensionless parameters' own: `torque`, not a second `Tp`).
pub const FIELDS: [(&str, &str, &str); 11] = [
    ("ip", "Ip", "kg·m²"),
    ("ig", "Ig", "kg·m²"),
    ("lambda_pm", "λpm", "m"),
    ("lambda_gm", "λgm", "m"),
    ("k1m", "k1m", "N/m"),
    ("k2m", "k2m", "N/m"),
    ("b", "b", "m"),
    ("tp", "torque", "N·m"),
    ("zeta", "ζ (gear)", ""),
    ("ea", "TE ea", "m"),
    ("pinion_teeth", "teeth", ""),
];

/// What the gear section decides of the dimensionless model, by field name.
pub const DERIVED: [&str; 5] = ["zeta", "eta", "rk", "tp", "ea"];

/// What decides a parameter of [`DERIVED`]: the gear quantities to change
/// instead (as the gear section names them); `None` for any other name.
pub fn derived_by(param: &str) -> Option<&'static str> {
    match param {
        "rk" => Some("k2m or k1m"),
        "eta" => Some("ig, ip, lambda_pm or lambda_gm"),
        "tp" => Some("the torque tp (N·m), b or the inertias"),
        "ea" => Some("the gear's ea (m) or b"),
        "zeta" => Some("the gear's zeta"),
        _ => None,
    }
}

impl GearData {
    /// Equivalent mass at the mean radii, m_em = 1/(λpm²/Ip + λgm²/Ig) [kg].
    pub fn mass(&self) -> f64 {
        1.0 / (self.lambda_pm.powi(2) / self.ip + self.lambda_gm.powi(2) / self.ig)
    }

    /// Natural frequency ωn = √(k1m/m_em) [rad/s].
    pub fn omega_n(&self) -> f64 {
        (self.k1m / self.mass()).sqrt()
    }

    /// The dimensionless values it decides, in the order of [`DERIVED`]:
    /// ζ, η = λgm² Ip/(λpm² Ig), rk = k2m/k1m, T̃p = λpm Tp/(b ωn² Ip),
    /// ẽa = ea/b.
    pub fn derived(&self) -> [f64; 5] {
        let wn = self.omega_n();
        [
            self.zeta,
            self.lambda_gm.powi(2) * self.ip / (self.lambda_pm.powi(2) * self.ig),
            self.k2m / self.k1m,
            self.lambda_pm * self.tp / (self.b * wn * wn * self.ip),
            self.ea / self.b,
        ]
    }

    /// Quantity `i` of [`FIELDS`].
    pub fn get(&self, i: usize) -> f64 {
        match i {
            0 => self.ip,
            1 => self.ig,
            2 => self.lambda_pm,
            3 => self.lambda_gm,
            4 => self.k1m,
            5 => self.k2m,
            6 => self.b,
            7 => self.tp,
            8 => self.zeta,
            9 => self.ea,
            _ => f64::from(self.pinion_teeth),
        }
    }

    /// Sets quantity `i` of [`FIELDS`] (the tooth count rounded, at least 0).
    pub fn set(&mut self, i: usize, v: f64) {
        let slot = match i {
            0 => &mut self.ip,
            1 => &mut self.ig,
            2 => &mut self.lambda_pm,
            3 => &mut self.lambda_gm,
            4 => &mut self.k1m,
            5 => &mut self.k2m,
            6 => &mut self.b,
            7 => &mut self.tp,
            8 => &mut self.zeta,
            9 => &mut self.ea,
            _ => {
                self.pinion_teeth = v.round().clamp(0.0, f64::from(u32::MAX)) as u32;
                return;
            }
        };
        *slot = v;
    }

    /// `params` with the derived values set.
    pub fn apply(&self, params: &mut Params) {
        let [zeta, eta, rk, tp, ea] = self.derived();
        (params.zeta, params.eta, params.rk, params.tp, params.ea) = (zeta, eta, rk, tp, ea);
    }

    pub fn scales(&self) -> Scales {
        Scales {
            omega_n: self.omega_n(),
            force: self.k1m * self.b,
            length: self.b,
            teeth: self.pinion_teeth,
        }
    }

    /// Every quantity must be a positive finite number (ζ and ea may be 0),
    /// and what they derive usable (`derived.rs`).
    pub fn validate(&self) -> Result<(), Vec<Violation>> {
        let mut errs = Vec::new();
        let positive = [
            ("ip", self.ip),
            ("ig", self.ig),
            ("lambda_pm", self.lambda_pm),
            ("lambda_gm", self.lambda_gm),
            ("k1m", self.k1m),
            ("k2m", self.k2m),
            ("b", self.b),
            ("tp", self.tp),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                errs.push(Violation::new(
                    name,
                    format!("gear {name} = {}: must be > 0", violation::short(v)),
                ));
            }
        }
        for (name, v) in [("zeta", self.zeta), ("ea", self.ea)] {
            if !(v.is_finite() && v >= 0.0) {
                errs.push(Violation::new(
                    name,
                    format!("gear {name} = {}: must be >= 0", violation::short(v)),
                ));
            }
        }
        if self.pinion_teeth == 0 {
            errs.push(Violation::new(
                "pinion_teeth",
                "gear pinion_teeth = 0: a pinion has teeth",
            ));
        }
        if errs.is_empty() {
            errs = self.derivation_violations();
        }
        violation::result(errs)
    }
}

/// From the dimensionless model back to SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scales {
    /// ωn [rad/s]: ω = ω̃ ωn, t = t̃/ωn.
    pub omega_n: f64,
    /// k1m·b [N]: F = F̃ k1m b.
    pub force: f64,
    /// b [m]: p = p̃ b.
    pub length: f64,
    pub teeth: u32,
}

impl Scales {
    /// Mesh frequency [Hz] at dimensionless ω (the mesh parameters vary at ω).
    pub fn mesh_hz(&self, omega: f64) -> f64 {
        omega * self.omega_n / (2.0 * std::f64::consts::PI)
    }

    /// Pinion speed [rpm]: one mesh cycle per pinion tooth.
    pub fn pinion_rpm(&self, omega: f64) -> f64 {
        60.0 * self.mesh_hz(omega) / f64::from(self.teeth)
    }

    pub fn newtons(&self, f: f64) -> f64 {
        f * self.force
    }

    pub fn micrometres(&self, p: f64) -> f64 {
        p * self.length * 1e6
    }

    pub fn seconds(&self, t: f64) -> f64 {
        t / self.omega_n
    }

    /// A velocity p' [m/s]: dp/dt = ṽ b ωn.
    pub fn metres_per_second(&self, v: f64) -> f64 {
        v * self.length * self.omega_n
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_derived_parameter_says_what_decides_it_and_no_other_does() {
        for id in crate::ParamId::ALL {
            let derived = super::DERIVED.contains(&id.name());
            assert_eq!(
                super::derived_by(id.name()).is_some(),
                derived,
                "{}",
                id.name()
            );
        }
    }

    use super::*;

    /// By hand: Ip = 2e-3, Ig = 8e-2, λpm = 0.025, λgm = 0.1, k1m = 3e8,
    /// k2m = 2.7e8, b = 50 µm, Tp = 200 N·m, ea = 10 µm, 11 teeth.
    pub(super) fn example() -> GearData {
        GearData {
            ip: 2e-3,
            ig: 8e-2,
            lambda_pm: 0.025,
            lambda_gm: 0.1,
            k1m: 3e8,
            k2m: 2.7e8,
            b: 50e-6,
            tp: 200.0,
            zeta: 0.05,
            ea: 10e-6,
            pinion_teeth: 11,
        }
    }

    #[test]
    fn the_derivation_matches_a_hand_computed_example() {
        let g = example();
        // λpm²/Ip = 0.3125, λgm²/Ig = 0.125: m_em = 1/0.4375 = 2.285714 kg
        assert!((g.mass() - 1.0 / 0.4375).abs() < 1e-12);
        // ωn = √(3e8 · 0.4375) = √131250000 = 11456.44 rad/s
        assert!((g.omega_n() - 131_250_000f64.sqrt()).abs() < 1e-9);
        assert!((g.omega_n() - 11_456.439).abs() < 1e-3);
        let [zeta, eta, rk, tp, ea] = g.derived();
        assert_eq!(zeta, 0.05);
        // η = 0.01 · 2e-3 / (6.25e-4 · 8e-2) = 0.4
        assert!((eta - 0.4).abs() < 1e-12);
        assert!((rk - 0.9).abs() < 1e-12);
        // T̃p = 0.025 · 200 / (5e-5 · 1.3125e8 · 2e-3) = 5 / 13.125
        assert!((tp - 5.0 / 13.125).abs() < 1e-12);
        assert!((ea - 0.2).abs() < 1e-12);
        let s = g.scales();
        // ω̃ = 1: 11456.44/(2π) = 1823.35 Hz; ×60/11 = 9945.5 rpm
        assert!((s.mesh_hz(1.0) - 1823.35).abs() < 0.01);
        assert!((s.pinion_rpm(1.0) - 9945.5).abs() < 0.1);
        // F̃ = 1 is k1m b = 15 kN; p̃ = 1 is 50 µm
        assert!((s.newtons(1.0) - 15_000.0).abs() < 1e-9);
        assert!((s.micrometres(1.0) - 50.0).abs() < 1e-9);
    }

    #[test]
    fn every_quantity_is_checked() {
        let mut g = example();
        g.ip = 0.0;
        g.zeta = -1.0;
        g.pinion_teeth = 0;
        let errs = g.validate().unwrap_err();
        let fields: Vec<&str> = errs
            .iter()
            .map(super::super::violation::Violation::field)
            .collect();
        assert_eq!(fields, ["ip", "zeta", "pinion_teeth"]);
    }
}
