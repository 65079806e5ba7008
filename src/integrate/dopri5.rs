//! The driver of Dormand–Prince 5(4) (Dormand & Prince 1980) with FSAL: the
//! step-size control of MATLAB's `ode45` (inf-norm of the scaled error,
//! threshold atol/rtol), an observer after every accepted step, and the
//! breakdowns as errors.

use std::ops::ControlFlow;

use crate::integrate::Tolerances;
use crate::integrate::dense::{DenseStep, dense_step};
use crate::integrate::tableau::{B, combine, error_norm, stages};
use crate::math;

/// Why the integrator gave up. The simulation reports each as a fall with reason `integrator`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum IntegrationError {
    /// The step size fell below 16 ulp of t.
    #[error("step size underflow")]
    StepSizeUnderflow,
    /// The right-hand side returned NaN or infinity.
    #[error("non-finite derivative")]
    NonFiniteDerivative,
    /// More than `Tolerances::max_steps` steps were attempted.
    #[error("step limit reached")]
    StepLimit,
    /// Invalid input: non-finite start, empty span or bad tolerances.
    #[error("invalid integrator input")]
    InvalidInput,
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
///
/// ```
/// use std::ops::ControlFlow;
/// use limit_cycle_lab::integrate::{Outcome, Stats, Tolerances, integrate};
///
/// // y' = −y from y(0) = 1: y(1) = 1/e.
/// let mut stats = Stats::default();
/// let end = integrate(|_t, y: &[f64; 1]| [-y[0]], 0.0, [1.0], 1.0, &Tolerances::TIGHT, 1,
///     &mut stats, |_| ControlFlow::<()>::Continue(()))?;
/// let Outcome::ReachedEnd(y) = end else { unreachable!() };
/// assert!((y[0] - (-1.0f64).exp()).abs() < 1e-9);
/// # Ok::<(), limit_cycle_lab::integrate::IntegrationError>(())
/// ```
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
    let mut driver = Driver {
        tol,
        threshold: tol.atol / tol.rtol,
        n_err: n_err.min(N),
        attempts: 0,
        stats,
    };
    let mut t = t0;
    let mut y = y0;
    let mut k1 = rhs(t, &y);
    driver.stats.rhs_evals += 1;
    if !k1.iter().all(|v| v.is_finite()) {
        return Err(IntegrationError::NonFiniteDerivative);
    }
    let mut h_abs = tol.initial_step.min(tol.max_step);
    loop {
        let h_min = 16.0 * f64_eps(t);
        h_abs = h_abs.min(tol.max_step).max(h_min);
        if 1.1 * h_abs >= t_end - t {
            h_abs = t_end - t;
        }
        let step = driver.accept(&mut rhs, t, &y, &k1, h_abs, h_min)?;
        let dense = dense_step(t, step.h, &y, &step.y_new, &k1, &step.k, &step.k7);
        if let ControlFlow::Break(b) = observer(&dense) {
            return Ok(Outcome::Stopped(b));
        }
        let t_new = t + step.h;
        if t_new >= t_end {
            return Ok(Outcome::ReachedEnd(step.y_new));
        }
        h_abs = step.h;
        if step.first_try {
            // ode45's growth: at most ×5, and no growth past the error bound.
            let grow = 1.25 * math::fifth_root(step.err / tol.rtol);
            h_abs = if grow > 0.2 {
                h_abs / grow
            } else {
                5.0 * h_abs
            };
        }
        t = t_new;
        y = step.y_new;
        k1 = step.k7;
    }
}

/// The step-size control's settings and counters.
struct Driver<'a> {
    tol: &'a Tolerances,
    /// atol/rtol: the floor of the error scale.
    threshold: f64,
    /// Components under error control.
    n_err: usize,
    /// Steps tried so far, accepted or not.
    attempts: usize,
    stats: &'a mut Stats,
}

/// An accepted step of size h from (t, y).
struct Accepted<const N: usize> {
    h: f64,
    y_new: [f64; N],
    /// Stages k1..k6 and the FSAL stage k7 = f(t + h, y_new).
    k: [[f64; N]; 6],
    k7: [f64; N],
    /// Its scaled error.
    err: f64,
    /// True when no step was rejected before it (then h may grow).
    first_try: bool,
}

impl Driver<'_> {
    /// Tries steps from (t, y) with slope `k1`, starting at `h_abs` and
    /// shrinking as `ode45` does (by the error estimate once, then halving),
    /// until one is accepted.
    #[inline(always)]
    fn accept<const N: usize>(
        &mut self,
        rhs: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
        t: f64,
        y: &[f64; N],
        k1: &[f64; N],
        mut h_abs: f64,
        h_min: f64,
    ) -> Result<Accepted<N>, IntegrationError> {
        let mut first_try = true;
        loop {
            self.attempts += 1;
            if self.attempts > self.tol.max_steps {
                return Err(IntegrationError::StepLimit);
            }
            let h = h_abs;
            // Stages 2–6 (stage 1 is the previous step's last, FSAL).
            let k = stages(rhs, t, y, k1, h);
            self.stats.rhs_evals += 5;
            let y_new = combine(y, h, &k, &B);
            let k7 = rhs(t + h, &y_new);
            self.stats.rhs_evals += 1;
            let finite = y_new.iter().chain(k7.iter()).all(|v| v.is_finite());
            let err = if finite {
                error_norm(y, &y_new, &k, &k7, h, self.threshold, self.n_err)
            } else {
                f64::INFINITY
            };
            if err <= self.tol.rtol {
                self.stats.accepted += 1;
                return Ok(Accepted {
                    h,
                    y_new,
                    k,
                    k7,
                    err,
                    first_try,
                });
            }
            self.stats.rejected += 1;
            if h_abs <= h_min {
                return Err(if finite {
                    IntegrationError::StepSizeUnderflow
                } else {
                    IntegrationError::NonFiniteDerivative
                });
            }
            h_abs = if first_try && err.is_finite() {
                first_try = false;
                h_min.max(h_abs * 0.1_f64.max(0.8 * math::fifth_root(self.tol.rtol / err)))
            } else {
                h_min.max(0.5 * h_abs)
            };
        }
    }
}

/// Spacing of doubles at |t| (MATLAB's eps(t)).
fn f64_eps(t: f64) -> f64 {
    let a = t.abs().max(f64::MIN_POSITIVE);
    f64::from_bits(a.to_bits() + 1) - a
}
