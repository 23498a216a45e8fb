//! Dormand–Prince 5(4): one step, its error estimate and its dense output.
//! Coefficients from Hairer, Nørsett & Wanner, "Solving ODEs I", and `dopri5.f`.
//! Generic over the state size so the same stepper can carry variational equations.

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;

const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
// Fifth-order weights (also the last stage row: FSAL).
const B1: f64 = 35.0 / 384.0;
const B3: f64 = 500.0 / 1113.0;
const B4: f64 = 125.0 / 192.0;
const B5: f64 = -2187.0 / 6784.0;
const B6: f64 = 11.0 / 84.0;
// Fifth minus fourth-order weights: the local error estimate.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Shampine's fourth-order continuous extension.
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

pub type Vector<const N: usize> = [f64; N];

/// Everything one step computed: the new state, its derivative (FSAL) and
/// what the error estimate and the dense output need.
#[derive(Clone, Copy, Debug)]
pub struct Step<const N: usize> {
    pub t0: f64,
    pub h: f64,
    pub y0: Vector<N>,
    pub y1: Vector<N>,
    /// Derivative at the new state: the first stage of the next step.
    pub f1: Vector<N>,
    k: [Vector<N>; 7],
}

#[inline(always)]
fn lin<const N: usize, const M: usize>(
    y: &Vector<N>,
    h: f64,
    c: [f64; M],
    k: [&Vector<N>; M],
) -> Vector<N> {
    let mut out = *y;
    for i in 0..N {
        let mut s = 0.0;
        for j in 0..M {
            s += c[j] * k[j][i];
        }
        out[i] += h * s;
    }
    out
}

/// One Dormand–Prince step from `(t, y)` with derivative `f0`; 6 new evaluations.
#[inline(always)]
pub fn step<const N: usize>(
    f: &mut impl FnMut(f64, &Vector<N>) -> Vector<N>,
    t: f64,
    y: &Vector<N>,
    f0: &Vector<N>,
    h: f64,
) -> Step<N> {
    let k1 = *f0;
    let k2 = f(t + C2 * h, &lin(y, h, [A21], [&k1]));
    let k3 = f(t + C3 * h, &lin(y, h, [A31, A32], [&k1, &k2]));
    let k4 = f(t + C4 * h, &lin(y, h, [A41, A42, A43], [&k1, &k2, &k3]));
    let k5 = f(
        t + C5 * h,
        &lin(y, h, [A51, A52, A53, A54], [&k1, &k2, &k3, &k4]),
    );
    let k6 = f(
        t + h,
        &lin(y, h, [A61, A62, A63, A64, A65], [&k1, &k2, &k3, &k4, &k5]),
    );
    let y1 = lin(y, h, [B1, B3, B4, B5, B6], [&k1, &k3, &k4, &k5, &k6]);
    let k7 = f(t + h, &y1);
    Step {
        t0: t,
        h,
        y0: *y,
        y1,
        f1: k7,
        k: [k1, k2, k3, k4, k5, k6, k7],
    }
}

// Component loops index several stage vectors at once: clearer than zips.
#[allow(clippy::needless_range_loop)]
impl<const N: usize> Step<N> {
    /// Hairer's scaled RMS norm of the local error estimate.
    #[cfg(test)]
    pub fn error_norm(&self, atol: f64, rtol: f64) -> f64 {
        self.error_norm_of(N, atol, rtol)
    }

    /// The same over the first `n` components only.
    pub fn error_norm_of(&self, n: usize, atol: f64, rtol: f64) -> f64 {
        let k = &self.k;
        let mut sum = 0.0;
        for i in 0..n.min(N) {
            let e = self.h
                * (E1 * k[0][i]
                    + E3 * k[2][i]
                    + E4 * k[3][i]
                    + E5 * k[4][i]
                    + E6 * k[5][i]
                    + E7 * k[6][i]);
            let sc = atol + rtol * self.y0[i].abs().max(self.y1[i].abs());
            sum += (e / sc) * (e / sc);
        }
        (sum / n.min(N) as f64).sqrt()
    }

    /// The continuous extension over this step (fourth order, C¹ at the ends).
    pub fn dense(&self) -> Dense<N> {
        let k = &self.k;
        let h = self.h;
        let mut r = [[0.0; N]; 5];
        for i in 0..N {
            let dy = self.y1[i] - self.y0[i];
            let bspl = h * k[0][i] - dy;
            r[0][i] = self.y0[i];
            r[1][i] = dy;
            r[2][i] = bspl;
            r[3][i] = dy - h * k[6][i] - bspl;
            r[4][i] = h
                * (D1 * k[0][i]
                    + D3 * k[2][i]
                    + D4 * k[3][i]
                    + D5 * k[4][i]
                    + D6 * k[5][i]
                    + D7 * k[6][i]);
        }
        Dense { t0: self.t0, h, r }
    }
}

/// Dense output of one step, as a function of θ = (t − t0)/h in [0, 1].
#[derive(Clone, Copy, Debug)]
pub struct Dense<const N: usize> {
    pub t0: f64,
    pub h: f64,
    r: [Vector<N>; 5],
}

impl<const N: usize> Dense<N> {
    #[inline(always)]
    pub fn component(&self, i: usize, th: f64) -> f64 {
        let r = &self.r;
        let th1 = 1.0 - th;
        r[0][i] + th * (r[1][i] + th1 * (r[2][i] + th * (r[3][i] + th1 * r[4][i])))
    }

    /// The first two components: (p, v) of the gear pair.
    #[inline(always)]
    pub fn state(&self, th: f64) -> [f64; 2] {
        [self.component(0, th), self.component(1, th)]
    }

    pub fn eval(&self, th: f64) -> Vector<N> {
        std::array::from_fn(|i| self.component(i, th))
    }

    pub fn time(&self, th: f64) -> f64 {
        self.t0 + th * self.h
    }

    /// The dense output of a linear function of the state: each component
    /// of the result is the same combination of the components here, so the
    /// result interpolates `f(y(t))` exactly when `f` is linear.
    #[inline]
    pub fn map<const M: usize>(&self, f: impl Fn(&Vector<N>) -> Vector<M>) -> Dense<M> {
        Dense {
            t0: self.t0,
            h: self.h,
            r: self.r.map(|c| f(&c)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Harmonic oscillator y'' = −y integrated with fixed steps to t = 2:
    /// the global error must fall as h⁵.
    fn global_error(n: usize) -> f64 {
        let mut f = |_t: f64, y: &[f64; 2]| [y[1], -y[0]];
        let h = 2.0 / n as f64;
        let (mut t, mut y) = (0.0, [1.0, 0.0]);
        let mut f0 = f(t, &y);
        for _ in 0..n {
            let s = step(&mut f, t, &y, &f0, h);
            t += h;
            y = s.y1;
            f0 = s.f1;
        }
        ((y[0] - t.cos()).powi(2) + (y[1] + t.sin()).powi(2)).sqrt()
    }

    #[test]
    fn converges_with_order_five() {
        let (e1, e2) = (global_error(20), global_error(40));
        let order = (e1 / e2).log2();
        assert!((order - 5.0).abs() < 0.3, "observed order {order}");
    }

    #[test]
    fn dense_output_is_fourth_order_inside_the_step() {
        let mut f = |_t: f64, y: &[f64; 2]| [y[1], -y[0]];
        let mut err = |h: f64| {
            let s = step(&mut f, 0.0, &[1.0, 0.0], &[0.0, -1.0], h);
            let th = 0.37;
            (s.dense().component(0, th) - (th * h).cos()).abs()
        };
        // local error of a 4th-order interpolant: O(h^5)
        let order = (err(0.2) / err(0.1)).log2();
        assert!(order > 4.5, "observed local order {order}");
        // and it matches the step's end points exactly
        let s = step(&mut f, 0.0, &[1.0, 0.0], &[0.0, -1.0], 0.3);
        assert_eq!(s.dense().eval(1.0)[0], s.y1[0]);
        assert_eq!(s.dense().eval(0.0)[1], 0.0);
    }

    #[test]
    fn error_estimate_tracks_the_true_local_error() {
        let mut f = |_t: f64, y: &[f64; 2]| [y[1], -y[0]];
        let h = 0.2;
        let s = step(&mut f, 0.0, &[1.0, 0.0], &[0.0, -1.0], h);
        let est = s.error_norm(1.0, 0.0) * 2f64.sqrt(); // undo RMS over 2 components
        let true_err = ((s.y1[0] - h.cos()).powi(2) + (s.y1[1] + h.sin()).powi(2)).sqrt();
        // The estimate is of the 4th-order solution: larger than the 5th-order error.
        assert!(
            est > true_err && est < 1e3 * true_err,
            "est {est}, true {true_err}"
        );
    }
}
