//! The hypoid gear pair of the seed paper (MODEL.md): parameters, model
//! variants, validation, and the per-frequency right-hand side.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Which nonlinearities are kept (MODEL.md, "Model variants").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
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
    pub const ALL: [Variant; 5] = [
        Variant::Full,
        Variant::AsymmetryOnly,
        Variant::BacklashOnly,
        Variant::EqualVariation,
        Variant::Ltv,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Variant::Full => "full",
            Variant::AsymmetryOnly => "asymmetry_only",
            Variant::BacklashOnly => "backlash_only",
            Variant::EqualVariation => "equal_variation",
            Variant::Ltv => "ltv",
        }
    }

    pub fn parse(s: &str) -> Option<Variant> {
        Variant::ALL.into_iter().find(|v| v.name() == s)
    }

    /// Dead-zone half-width of the variant.
    pub fn backlash(self) -> f64 {
        match self {
            Variant::Full | Variant::BacklashOnly | Variant::EqualVariation => 1.0,
            Variant::AsymmetryOnly | Variant::Ltv => 0.0,
        }
    }
}

/// Dimensionless parameters under the names of MODEL.md. Angles are in units of π.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Params {
    pub model: Variant,
    pub tp: f64,
    pub zeta: f64,
    pub eta: f64,
    pub rk: f64,
    pub lambda_pa: f64,
    pub lambda_ga: f64,
    pub phi_p: f64,
    pub phi_g: f64,
    pub ea: f64,
    pub phi_e: f64,
    pub k1a: f64,
    pub k2a: f64,
    pub phi_k1: f64,
    pub phi_k2: f64,
}

impl Default for Params {
    /// Table 1, heavy load.
    fn default() -> Self {
        Params {
            model: Variant::Full,
            tp: 2.01,
            zeta: 0.05,
            eta: 0.74,
            rk: 1.24,
            lambda_pa: 0.01,
            lambda_ga: 0.01,
            phi_p: 0.22,
            phi_g: 0.22,
            ea: 0.49,
            phi_e: 0.74,
            k1a: 0.05,
            k2a: 0.05,
            phi_k1: -0.57,
            phi_k2: -0.75,
        }
    }
}

/// The numeric parameters, in the order the user sees them.
pub const PARAM_NAMES: [&str; 14] = [
    "tp",
    "zeta",
    "eta",
    "rk",
    "lambda_pa",
    "lambda_ga",
    "phi_p",
    "phi_g",
    "ea",
    "phi_e",
    "k1a",
    "k2a",
    "phi_k1",
    "phi_k2",
];

impl Params {
    /// Numeric parameter by name.
    pub fn get(&self, name: &str) -> Option<f64> {
        Some(*self.field(name)?)
    }

    fn field(&self, name: &str) -> Option<&f64> {
        Some(match name {
            "tp" => &self.tp,
            "zeta" => &self.zeta,
            "eta" => &self.eta,
            "rk" => &self.rk,
            "lambda_pa" => &self.lambda_pa,
            "lambda_ga" => &self.lambda_ga,
            "phi_p" => &self.phi_p,
            "phi_g" => &self.phi_g,
            "ea" => &self.ea,
            "phi_e" => &self.phi_e,
            "k1a" => &self.k1a,
            "k2a" => &self.k2a,
            "phi_k1" => &self.phi_k1,
            "phi_k2" => &self.phi_k2,
            _ => return None,
        })
    }

    fn field_mut(&mut self, name: &str) -> Option<&mut f64> {
        Some(match name {
            "tp" => &mut self.tp,
            "zeta" => &mut self.zeta,
            "eta" => &mut self.eta,
            "rk" => &mut self.rk,
            "lambda_pa" => &mut self.lambda_pa,
            "lambda_ga" => &mut self.lambda_ga,
            "phi_p" => &mut self.phi_p,
            "phi_g" => &mut self.phi_g,
            "ea" => &mut self.ea,
            "phi_e" => &mut self.phi_e,
            "k1a" => &mut self.k1a,
            "k2a" => &mut self.k2a,
            "phi_k1" => &mut self.phi_k1,
            "phi_k2" => &mut self.phi_k2,
            _ => return None,
        })
    }

    /// Sets a numeric parameter; `false` if there is no such name.
    pub fn set_value(&mut self, name: &str, value: f64) -> bool {
        match self.field_mut(name) {
            Some(f) => {
                *f = value;
                true
            }
            None => false,
        }
    }

    /// Sets a parameter (or `model`) from text, as `--set key=value` gives it.
    pub fn set_text(&mut self, name: &str, text: &str) -> Result<(), String> {
        if name == "model" {
            self.model = Variant::parse(text.trim()).ok_or_else(|| {
                let names: Vec<_> = Variant::ALL.iter().map(|v| v.name()).collect();
                format!(
                    "model: unknown variant `{text}` (expected one of {})",
                    names.join(", ")
                )
            })?;
            return Ok(());
        }
        let field = self.field_mut(name).ok_or_else(|| {
            format!(
                "unknown parameter `{name}` (expected model or one of {})",
                PARAM_NAMES.join(", ")
            )
        })?;
        *field = text
            .trim()
            .parse::<f64>()
            .map_err(|_| format!("{name}: `{text}` is not a number"))?;
        Ok(())
    }

    /// Every violated constraint, one message each, naming the parameter.
    pub fn validate(&self) -> Result<(), Vec<String>> {
        let mut errs = Vec::new();
        for name in PARAM_NAMES {
            let v = self.get(name).unwrap_or(f64::NAN);
            if !v.is_finite() {
                errs.push(format!("{name} = {v}: must be a finite number"));
            }
        }
        let mut need = |ok: bool, msg: String| {
            if !ok {
                errs.push(msg);
            }
        };
        need(
            self.zeta >= 0.0,
            format!("zeta = {}: must be >= 0", self.zeta),
        );
        need(self.rk > 0.0, format!("rk = {}: must be > 0", self.rk));
        need(self.eta > 0.0, format!("eta = {}: must be > 0", self.eta));
        for (name, v) in [
            ("k1a", self.k1a),
            ("k2a", self.k2a),
            ("lambda_pa", self.lambda_pa),
            ("lambda_ga", self.lambda_ga),
        ] {
            need(
                v.abs() < 1.0,
                format!("{name} = {v}: |{name}| must be below 1 (keeps it positive)"),
            );
        }
        if errs.is_empty() { Ok(()) } else { Err(errs) }
    }

    /// Static deflection of the loaded pair: f(p) balances the mean load.
    pub fn static_deflection(&self) -> f64 {
        self.model.backlash() + (1.0 + self.eta) * self.tp
    }

    /// The same case as the linear time-varying model (Fig. 12's dashed line).
    pub fn ltv_counterpart(&self) -> Params {
        Params {
            model: Variant::Ltv,
            ..self.clone()
        }
    }
}

/// Which flank is in contact; the right-hand side is smooth within a mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Drive,
    Free,
    Coast,
}

/// `a·cos(ωt + φ)` kept as `a·cosφ` and `−a·sinφ`, so that one `sin_cos(ωt)`
/// per evaluation serves every time-varying term.
#[derive(Clone, Copy, Debug)]
struct Harmonic {
    c: f64,
    s: f64,
}

impl Harmonic {
    fn new(amp: f64, phase_pi: f64) -> Self {
        let (s, c) = (phase_pi * PI).sin_cos();
        Harmonic {
            c: amp * c,
            s: -amp * s,
        }
    }
    #[inline(always)]
    fn at(self, sin: f64, cos: f64) -> f64 {
        self.c * cos + self.s * sin
    }
}

/// The equation of motion at one excitation frequency, with every constant
/// folded in. Cheap to copy.
#[derive(Clone, Copy, Debug)]
pub struct Gear {
    pub omega: f64,
    /// Dead-zone half-width.
    pub d: f64,
    zeta2: f64,
    eta: f64,
    inv_1_eta: f64,
    tp: f64,
    rk: f64,
    lp: Harmonic,
    lg: Harmonic,
    k1: Harmonic,
    k2: Harmonic,
    e: Harmonic,
}

/// sin ωt and cos ωt: every time-varying term is a sinusoid of one frequency.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Phase {
    pub sin: f64,
    pub cos: f64,
}

/// Time-varying coefficients at one instant.
#[derive(Clone, Copy, Debug)]
pub struct Coeffs {
    /// L(t)
    pub l: f64,
    /// Contact stiffness of the drive flank, k1(t).
    pub kd: f64,
    /// Contact stiffness of the coast flank, rk·k2(t).
    pub kc: f64,
    /// Right-hand side forcing.
    pub force: f64,
}

impl Gear {
    pub fn new(p: &Params, omega: f64) -> Gear {
        let v = p.model;
        let (rk, k2a, phi_k2) = match v {
            Variant::Full | Variant::AsymmetryOnly => (p.rk, p.k2a, p.phi_k2),
            Variant::EqualVariation => (p.rk, p.k1a, p.phi_k1),
            Variant::BacklashOnly | Variant::Ltv => (1.0, p.k1a, p.phi_k1),
        };
        Gear {
            omega,
            d: v.backlash(),
            zeta2: 2.0 * p.zeta,
            eta: p.eta,
            inv_1_eta: 1.0 / (1.0 + p.eta),
            tp: p.tp,
            rk,
            lp: Harmonic::new(p.lambda_pa, p.phi_p),
            lg: Harmonic::new(p.lambda_ga, p.phi_g),
            k1: Harmonic::new(p.k1a, p.phi_k1),
            k2: Harmonic::new(k2a, phi_k2),
            e: Harmonic::new(omega * omega * p.ea, p.phi_e),
        }
    }

    pub fn period(&self) -> f64 {
        2.0 * PI / self.omega
    }

    /// sin ωt and cos ωt.
    #[inline(always)]
    pub fn phase(&self, t: f64) -> Phase {
        let (sin, cos) = (self.omega * t).sin_cos();
        Phase { sin, cos }
    }

    #[inline(always)]
    pub fn coeffs(&self, t: f64) -> Coeffs {
        self.coeffs_at(self.phase(t))
    }

    /// Every time-varying coefficient from one phase.
    #[inline(always)]
    pub fn coeffs_at(&self, ph: Phase) -> Coeffs {
        let (s, c) = (ph.sin, ph.cos);
        let lp = 1.0 + self.lp.at(s, c);
        let lg = 1.0 + self.lg.at(s, c);
        Coeffs {
            l: (lp * lp + self.eta * lg * lg) * self.inv_1_eta,
            kd: 1.0 + self.k1.at(s, c),
            kc: self.rk * (1.0 + self.k2.at(s, c)),
            force: (lp + self.eta * lg) * self.tp + self.e.at(s, c),
        }
    }

    /// Stiffness and spring offset of a contact mode: f = k·(p − off).
    #[inline(always)]
    fn contact(&self, c: &Coeffs, mode: Mode) -> (f64, f64) {
        match mode {
            Mode::Drive => (c.kd, self.d),
            Mode::Free => (0.0, 0.0),
            Mode::Coast => (c.kc, -self.d),
        }
    }

    /// p'' in a given contact mode (the formula extended smoothly past its surfaces).
    #[inline(always)]
    pub fn accel(&self, t: f64, p: f64, v: f64, mode: Mode) -> f64 {
        self.accel_and_stiffness_at(self.phase(t), p, v, mode).0
    }

    /// p'' and the stiffness L·k the variational equations see, from one evaluation.
    #[inline(always)]
    pub fn accel_and_stiffness_at(&self, ph: Phase, p: f64, v: f64, mode: Mode) -> (f64, f64) {
        let c = self.coeffs_at(ph);
        let (k, off) = self.contact(&c, mode);
        let lk = c.l * k;
        (c.force - lk * (self.zeta2 * v + (p - off)), lk)
    }

    /// 2ζ
    pub fn zeta2(&self) -> f64 {
        self.zeta2
    }

    /// Δa/v at a switch on a contact surface at time t: the jump of p''
    /// divided by the crossing velocity, −2ζ·L·(k_new − k_old). It is the
    /// non-trivial entry of the saltation matrix [[1, 0], [Δa/v, 1]], and
    /// bounded even at grazing.
    pub fn saltation(&self, t: f64, from: Mode, to: Mode) -> f64 {
        let c = self.coeffs(t);
        let k = |m| self.contact(&c, m).0;
        -self.zeta2 * c.l * (k(to) - k(from))
    }

    /// Dynamic mesh force F = 2ζ·g(p, v) + f(p) (Eq. 36) in a given mode.
    #[inline(always)]
    pub fn mesh_force(&self, t: f64, p: f64, v: f64, mode: Mode) -> f64 {
        self.mesh_force_at(self.phase(t), p, v, mode)
    }

    #[inline(always)]
    pub fn mesh_force_at(&self, ph: Phase, p: f64, v: f64, mode: Mode) -> f64 {
        let c = self.coeffs_at(ph);
        let (k, off) = self.contact(&c, mode);
        k * (self.zeta2 * v + (p - off))
    }

    /// The contact mode of a state; on a surface the velocity decides.
    pub fn mode_of(&self, p: f64, v: f64) -> Mode {
        let d = self.d;
        if p > d || (p == d && v >= 0.0) {
            Mode::Drive
        } else if p < -d || (p == -d && v <= 0.0) {
            Mode::Coast
        } else if d == 0.0 {
            // p == 0 exactly with d = 0: the velocity side was handled above.
            if v > 0.0 { Mode::Drive } else { Mode::Coast }
        } else {
            Mode::Free
        }
    }

    /// Whether drive and coast contact are the same smooth law (no switch needed).
    pub fn symmetric_without_backlash(&self) -> bool {
        self.d == 0.0 && self.rk == 1.0 && self.k1.c == self.k2.c && self.k1.s == self.k2.s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn static_deflection_balances_the_mean_load() {
        // Without variations the spring force at the static deflection equals the load.
        let p = Params {
            lambda_pa: 0.0,
            lambda_ga: 0.0,
            k1a: 0.0,
            k2a: 0.0,
            ea: 0.0,
            ..Params::default()
        };
        let g = Gear::new(&p, 1.0);
        let x = p.static_deflection();
        assert!(g.accel(0.3, x, 0.0, Mode::Drive).abs() < 1e-12);
    }

    #[test]
    fn mesh_functions_follow_the_piecewise_law() {
        let p = Params {
            k1a: 0.0,
            k2a: 0.0,
            ..Params::default()
        };
        let g = Gear::new(&p, 1.0);
        assert_eq!(g.mode_of(1.5, 0.0), Mode::Drive);
        assert_eq!(g.mode_of(0.5, 0.0), Mode::Free);
        assert_eq!(g.mode_of(-1.5, 0.0), Mode::Coast);
        assert!((g.mesh_force(0.0, 1.5, 0.0, Mode::Drive) - 0.5).abs() < 1e-15);
        assert!((g.mesh_force(0.0, -1.5, 0.0, Mode::Coast) + 0.5 * 1.24).abs() < 1e-15);
        assert_eq!(g.mesh_force(0.0, 0.5, 3.0, Mode::Free), 0.0);
        // damping 2ζ·k·v acts only in contact
        assert!((g.mesh_force(0.0, 1.0, 2.0, Mode::Drive) - 0.2).abs() < 1e-15);
    }

    #[test]
    fn variants_map_onto_the_parameters() {
        let p = Params {
            model: Variant::BacklashOnly,
            ..Params::default()
        };
        let g = Gear::new(&p, 1.0);
        let c = g.coeffs(0.7);
        assert_eq!(c.kd, c.kc, "backlash only: coast equals drive");
        let p = Params {
            model: Variant::EqualVariation,
            ..Params::default()
        };
        let c = Gear::new(&p, 1.0).coeffs(0.7);
        assert!((c.kc - 1.24 * c.kd).abs() < 1e-15);
        assert!(
            Gear::new(&p.ltv_counterpart(), 1.0).symmetric_without_backlash()
                && Gear::new(&p.ltv_counterpart(), 1.0).d == 0.0
        );
    }

    #[test]
    fn validation_names_every_violation() {
        let p = Params {
            zeta: -1.0,
            rk: 0.0,
            k1a: 1.0,
            tp: f64::NAN,
            ..Params::default()
        };
        let errs = p.validate().unwrap_err();
        assert_eq!(errs.len(), 4, "{errs:?}");
        for name in ["zeta", "rk", "k1a", "tp"] {
            assert!(errs.iter().any(|e| e.starts_with(name)), "{name}: {errs:?}");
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
        assert!(p.set_text("rkk", "1").unwrap_err().contains("rkk"));
        assert!(p.set_text("rk", "x").unwrap_err().contains("rk"));
        assert!(p.set_text("model", "spur").unwrap_err().contains("spur"));
    }
}
