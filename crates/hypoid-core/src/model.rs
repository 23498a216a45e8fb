//! The hypoid gear pair (docs/MODEL.md): the equation of motion at one
//! excitation frequency. The parameters are in `param.rs`, the model
//! variants in `variant.rs`.

pub use crate::param::Params;
pub use crate::variant::Variant;

use std::f64::consts::PI;

impl Params {
    /// Static deflection of the loaded pair: f(p) balances the mean load.
    pub fn static_deflection(&self) -> f64 {
        self.model.backlash() + self.reference_force()
    }

    /// The mean mesh force, (1 + η)·Tp: what F averages to.
    pub fn reference_force(&self) -> f64 {
        (1.0 + self.eta) * self.tp
    }

    /// The same case as the linear time-varying model (Fig. 12's dashed line).
    pub fn ltv_counterpart(&self) -> Params {
        Params {
            model: Variant::Ltv,
            ..self.clone()
        }
    }
}

/// The contact surfaces p = ±d where the mesh law switches; without
/// backlash the one surface p = 0.
pub fn contact_surfaces(d: f64) -> impl Iterator<Item = f64> + Clone {
    let n = if d > 0.0 { 2 } else { 1 };
    [d, -d].into_iter().take(n)
}

/// Which flank is in contact; the right-hand side is smooth within a mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Drive,
    Free,
    Coast,
}

/// `a·cos(ωt + φ)` kept as `a·cosφ` and `−a·sinφ`, so that one `sin_cos(ωt)`
/// per evaluation serves every time-varying term (the higher harmonics too,
/// by angle addition).
use crate::harmonics::{Higher, Sums, Term as Harmonic};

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
    /// j ≥ 2 of every series; none in the paper's cases.
    higher: Higher,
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
        let rk = if v.keeps_rk() { p.rk } else { 1.0 };
        let (k2a, phi_k2, k2_higher) = if v.keeps_coast_variation() {
            (p.k2a, p.phi_k2, &p.harmonics.k2)
        } else {
            (p.k1a, p.phi_k1, &p.harmonics.k1)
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
            higher: Higher::new(&p.harmonics, omega, k2_higher),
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
        let h = self.higher_at(s, c);
        let lp = 1.0 + self.lp.at(s, c) + h.lp;
        let lg = 1.0 + self.lg.at(s, c) + h.lg;
        Coeffs {
            l: (lp * lp + self.eta * lg * lg) * self.inv_1_eta,
            kd: 1.0 + self.k1.at(s, c) + h.k1,
            kc: self.rk * (1.0 + self.k2.at(s, c) + h.k2),
            force: (lp + self.eta * lg) * self.tp + self.e.at(s, c) + h.e,
        }
    }

    /// The higher harmonics' sums; zero, and nothing computed, without them.
    #[inline(always)]
    fn higher_at(&self, s: f64, c: f64) -> Sums {
        if self.higher.n == 0 {
            Sums::default()
        } else {
            self.higher.sums(s, c)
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

    /// F from the contact stiffness alone: measuring F needs neither L nor
    /// the forcing, only the flank in contact.
    #[inline(always)]
    pub fn mesh_force_at(&self, ph: Phase, p: f64, v: f64, mode: Mode) -> f64 {
        let (s, c) = (ph.sin, ph.cos);
        let h = match mode {
            Mode::Free => return 0.0,
            _ => self.higher_at(s, c),
        };
        let (k, off) = match mode {
            Mode::Drive => (1.0 + self.k1.at(s, c) + h.k1, self.d),
            Mode::Free => return 0.0,
            Mode::Coast => (self.rk * (1.0 + self.k2.at(s, c) + h.k2), -self.d),
        };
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
        self.d == 0.0
            && self.rk == 1.0
            && self.k1 == self.k2
            && self.higher.k1[..self.higher.n] == self.higher.k2[..self.higher.n]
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
    fn mesh_force_agrees_with_the_contact_law_of_the_coefficients() {
        let g = Gear::new(&Params::default(), 1.3);
        for (t, p, v) in [(0.2, 1.4, 0.3), (1.1, -1.6, -0.2), (2.5, 0.3, 1.0)] {
            let c = g.coeffs(t);
            let mode = g.mode_of(p, v);
            let (k, off) = g.contact(&c, mode);
            let f = k * (g.zeta2() * v + p - off);
            assert_eq!(g.mesh_force(t, p, v, mode), f);
        }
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

    /// Each variant ignores exactly the parameters its equation replaces: a
    /// change of an ignored one leaves every coefficient as it was, a change
    /// of any other moves one.
    #[test]
    fn ignored_parameters_do_not_reach_the_equation() {
        use crate::ParamId;
        for &v in <Variant as crate::names::Named>::all() {
            let base = Params {
                model: v,
                ..Params::default()
            };
            for &id in ParamId::ALL {
                let mut p = base.clone();
                *p.get_mut(id) += 0.1;
                let (g0, g1) = (Gear::new(&base, 1.3), Gear::new(&p, 1.3));
                let moved = g0.zeta2() != g1.zeta2()
                    || [0.1, 0.9, 2.3, 4.0].iter().any(|&t| {
                        let (a, b) = (g0.coeffs(t), g1.coeffs(t));
                        a.l != b.l || a.kd != b.kd || a.kc != b.kc || a.force != b.force
                    });
                assert_eq!(moved, id.used_by(v), "{v:?} {id:?}");
            }
        }
    }
}
