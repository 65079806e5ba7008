//! One accepted integrator step with its continuous extension: Hairer's
//! 4th-order dense output of DOPRI5 (`dopri5.f`, CONTD5), which the event
//! location of the heel strike and the trajectory samples evaluate.

use crate::integrate::tableau::D;

/// One accepted step with its continuous extension.
#[derive(Clone, Copy, Debug)]
pub struct DenseStep<const N: usize> {
    /// Start time.
    pub t0: f64,
    /// Step size.
    pub h: f64,
    /// State at `t0`.
    pub y0: [f64; N],
    /// State at `t0 + h`.
    pub y1: [f64; N],
    /// Derivative at `t0 + h` (FSAL stage).
    pub f1: [f64; N],
    rcont: [[f64; N]; 4],
}

impl<const N: usize> DenseStep<N> {
    /// End time.
    pub fn t1(&self) -> f64 {
        self.t0 + self.h
    }

    /// Component `i` of the dense output at `t` in [t0, t0 + h].
    #[inline]
    pub fn component(&self, i: usize, t: f64) -> f64 {
        let s = (t - self.t0) / self.h;
        let s1 = 1.0 - s;
        let [r2, r3, r4, r5] = &self.rcont;
        self.y0[i] + s * (r2[i] + s1 * (r3[i] + s * (r4[i] + s1 * r5[i])))
    }

    /// The Bernstein coefficients of component `i`'s dense output on the
    /// step, in s = (t − t0)/h: the first is y0, the last y1, and the
    /// polynomial lies in their convex hull ([`crate::integrate::crossing`]).
    #[inline]
    pub fn bernstein(&self, i: usize) -> [f64; 5] {
        let [c1, c2, c3, c4] = [0, 1, 2, 3].map(|k| self.rcont[k][i]);
        // The power form y0 + a1 s + a2 s² + a3 s³ + a4 s⁴ of `component`.
        let (a0, a1, a2, a3) = (self.y0[i], c1 + c2, c3 + c4 - c2, -(c3 + 2.0 * c4));
        [
            a0,
            a0 + 0.25 * a1,
            a0 + 0.5 * a1 + a2 / 6.0,
            a0 + 0.75 * a1 + 0.5 * a2 + 0.25 * a3,
            self.y1[i],
        ]
    }

    /// The dense output at `t` in [t0, t0 + h] (4th order).
    #[inline]
    pub fn eval(&self, t: f64) -> [f64; N] {
        let mut y = [0.0; N];
        for (i, v) in y.iter_mut().enumerate() {
            *v = self.component(i, t);
        }
        y
    }
}

/// The dense output of the accepted step from (t, y) to (t + h, y_new), from
/// its stages `k` (k1..k6) and the FSAL stage `k7`.
#[inline(always)]
pub(super) fn dense_step<const N: usize>(
    t: f64,
    h: f64,
    y: &[f64; N],
    y_new: &[f64; N],
    k1: &[f64; N],
    k: &[[f64; N]; 6],
    k7: &[f64; N],
) -> DenseStep<N> {
    let mut rcont = [[0.0; N]; 4];
    for i in 0..N {
        let dy = y_new[i] - y[i];
        let bspl = h * k1[i] - dy;
        rcont[0][i] = dy;
        rcont[1][i] = bspl;
        rcont[2][i] = dy - h * k7[i] - bspl;
        let mut d = D[6] * k7[i];
        for j in 0..6 {
            if D[j] != 0.0 {
                d += D[j] * k[j][i];
            }
        }
        rcont[3][i] = h * d;
    }
    DenseStep {
        t0: t,
        h,
        y0: *y,
        y1: *y_new,
        f1: *k7,
        rcont,
    }
}
