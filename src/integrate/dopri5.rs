//! Dormand–Prince 5(4) (Dormand & Prince 1980) with FSAL, the step-size control
//! of MATLAB's `ode45` (inf-norm of the scaled error, threshold atol/rtol), and
//! Hairer's 4th-order dense output (`dopri5.f`, CONTD5).

use std::ops::ControlFlow;

use crate::integrate::Tolerances;
use crate::math;

const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const A2: [f64; 1] = [1.0 / 5.0];
const A3: [f64; 2] = [3.0 / 40.0, 9.0 / 40.0];
const A4: [f64; 3] = [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0];
const A5: [f64; 4] = [
    19372.0 / 6561.0,
    -25360.0 / 2187.0,
    64448.0 / 6561.0,
    -212.0 / 729.0,
];
const A6: [f64; 5] = [
    9017.0 / 3168.0,
    -355.0 / 33.0,
    46732.0 / 5247.0,
    49.0 / 176.0,
    -5103.0 / 18656.0,
];
/// 5th-order weights (row 7 of the tableau, FSAL); b2 = 0.
const B: [f64; 6] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
];
/// Error weights b − b̂ for stages 1..7.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];
/// Dense-output weights d1..d7 (d2 = 0).
const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

/// Why the integrator gave up. The simulation reports each as a fall with reason `integrator`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IntegrationError {
    /// The step size fell below 16 ulp of t.
    StepSizeUnderflow,
    /// The right-hand side returned NaN or infinity.
    NonFiniteDerivative,
    /// More than `Tolerances::max_steps` steps were attempted.
    StepLimit,
    /// Invalid input: non-finite start, empty span or bad tolerances.
    InvalidInput,
}

impl std::fmt::Display for IntegrationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::StepSizeUnderflow => "step size underflow",
            Self::NonFiniteDerivative => "non-finite derivative",
            Self::StepLimit => "step limit reached",
            Self::InvalidInput => "invalid integrator input",
        })
    }
}

/// Work counters.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// Right-hand-side evaluations.
    pub rhs_evals: usize,
    /// Accepted steps.
    pub accepted: usize,
    /// Rejected steps.
    pub rejected: usize,
}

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

/// How an integration ended without error.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Outcome<B, const N: usize> {
    /// The observer stopped it.
    Stopped(B),
    /// It reached `t_end` with this state.
    ReachedEnd([f64; N]),
}

/// Integrates y' = rhs(t, y) from `t0` to `t_end`, calling `observer` after every
/// accepted step; the observer may stop the integration with a value.
///
/// Only the first `n_err` components enter the error norm; the rest are
/// quadratures (work, ∫τ²) that ride along on the same stages.
#[allow(clippy::too_many_arguments)]
pub fn integrate<const N: usize, B>(
    mut rhs: impl FnMut(f64, &[f64; N]) -> [f64; N],
    t0: f64,
    y0: [f64; N],
    t_end: f64,
    tol: &Tolerances,
    n_err: usize,
    stats: &mut Stats,
    mut observer: impl FnMut(&DenseStep<N>) -> ControlFlow<B>,
) -> Result<Outcome<B, N>, IntegrationError> {
    let valid_tol =
        tol.rtol > 0.0 && tol.atol > 0.0 && tol.initial_step > 0.0 && tol.max_step > 0.0;
    if !(valid_tol && t0.is_finite() && t_end > t0 && y0.iter().all(|v| v.is_finite())) {
        return Err(IntegrationError::InvalidInput);
    }
    let n_err = n_err.min(N);
    let threshold = tol.atol / tol.rtol;
    let mut t = t0;
    let mut y = y0;
    let mut k1 = rhs(t, &y);
    stats.rhs_evals += 1;
    if !k1.iter().all(|v| v.is_finite()) {
        return Err(IntegrationError::NonFiniteDerivative);
    }
    let mut h_abs = tol.initial_step.min(tol.max_step);
    let mut attempts = 0usize;
    loop {
        let h_min = 16.0 * f64_eps(t);
        h_abs = h_abs.min(tol.max_step).max(h_min);
        if 1.1 * h_abs >= t_end - t {
            h_abs = t_end - t;
        }
        let mut no_failed = true;
        // Try steps until one is accepted.
        let (h, y_new, k7, k, err) = loop {
            attempts += 1;
            if attempts > tol.max_steps {
                return Err(IntegrationError::StepLimit);
            }
            let h = h_abs;
            // Stages 2–6 (stage 1 is the previous step's last, FSAL).
            let k = stages(&mut rhs, t, &y, &k1, h);
            stats.rhs_evals += 5;
            let y_new = combine(&y, h, &k, &B);
            let k7 = rhs(t + h, &y_new);
            stats.rhs_evals += 1;
            let finite = y_new.iter().chain(k7.iter()).all(|v| v.is_finite());
            let err = if finite {
                error_norm(&y, &y_new, &k, &k7, h, threshold, n_err)
            } else {
                f64::INFINITY
            };
            if err <= tol.rtol {
                break (h, y_new, k7, k, err);
            }
            stats.rejected += 1;
            if h_abs <= h_min {
                return Err(if finite {
                    IntegrationError::StepSizeUnderflow
                } else {
                    IntegrationError::NonFiniteDerivative
                });
            }
            h_abs = if no_failed && err.is_finite() {
                no_failed = false;
                h_min.max(h_abs * 0.1_f64.max(0.8 * math::fifth_root(tol.rtol / err)))
            } else {
                h_min.max(0.5 * h_abs)
            };
        };
        stats.accepted += 1;
        let dense = dense_step(t, h, &y, &y_new, &k1, &k, &k7);
        if let ControlFlow::Break(b) = observer(&dense) {
            return Ok(Outcome::Stopped(b));
        }
        let t_new = t + h;
        if t_new >= t_end {
            return Ok(Outcome::ReachedEnd(y_new));
        }
        if no_failed {
            let grow = 1.25 * math::fifth_root(err / tol.rtol);
            h_abs = if grow > 0.2 {
                h_abs / grow
            } else {
                5.0 * h_abs
            };
        }
        t = t_new;
        y = y_new;
        k1 = k7;
    }
}

fn f64_eps(t: f64) -> f64 {
    let a = t.abs().max(f64::MIN_POSITIVE);
    // Spacing of doubles at |t| (MATLAB's eps(t)).
    f64::from_bits(a.to_bits() + 1) - a
}

/// Stages k2..k6 (index 1..5 of the returned array; index 0 is k1).
#[inline(always)]
fn stages<const N: usize>(
    rhs: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t: f64,
    y: &[f64; N],
    k1: &[f64; N],
    h: f64,
) -> [[f64; N]; 6] {
    let mut k = [[0.0; N]; 6];
    k[0] = *k1;
    k[1] = rhs(t + C[1] * h, &combine(y, h, &k, &A2));
    k[2] = rhs(t + C[2] * h, &combine(y, h, &k, &A3));
    k[3] = rhs(t + C[3] * h, &combine(y, h, &k, &A4));
    k[4] = rhs(t + C[4] * h, &combine(y, h, &k, &A5));
    k[5] = rhs(t + C[5] * h, &combine(y, h, &k, &A6));
    k
}

/// y + h Σ_j a_j k_j over the first `a.len()` stages.
#[inline(always)]
fn combine<const N: usize, const M: usize>(
    y: &[f64; N],
    h: f64,
    k: &[[f64; N]; 6],
    a: &[f64; M],
) -> [f64; N] {
    // A plain loop: `array::from_fn` is not always inlined, and this runs six times per step.
    let mut out = [0.0; N];
    for (i, o) in out.iter_mut().enumerate() {
        let mut s = 0.0;
        for (j, &aj) in a.iter().enumerate() {
            // The tableau's zeros (b2) are skipped: adding 0·k changes nothing.
            if aj != 0.0 {
                s += aj * k[j][i];
            }
        }
        *o = y[i] + h * s;
    }
    out
}

/// `ode45`'s error: h‖Σ e_j k_j / max(|y|, |y_new|, atol/rtol)‖_∞ over the controlled components.
#[inline]
fn error_norm<const N: usize>(
    y: &[f64; N],
    y_new: &[f64; N],
    k: &[[f64; N]; 6],
    k7: &[f64; N],
    h: f64,
    threshold: f64,
    n_err: usize,
) -> f64 {
    let mut err = 0.0_f64;
    for i in 0..n_err {
        let mut e = E[6] * k7[i];
        for j in 0..6 {
            if E[j] != 0.0 {
                e += E[j] * k[j][i];
            }
        }
        let scale = y[i].abs().max(y_new[i].abs()).max(threshold);
        err = err.max((e / scale).abs());
    }
    h.abs() * err
}

#[inline(always)]
fn dense_step<const N: usize>(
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
