//! The period-one gait: the fixed point x* = P(x*) of the stride map, found by
//! Newton's method with a finite-difference Jacobian, and its stability from the
//! eigenvalues of ∂P/∂x (stable when all |λ| < 1).

use serde::Serialize;

use crate::gait::GaitError;
use crate::gait::stride_map::{stride_map, stride_map_jacobian};
use crate::linalg;
use crate::linalg::{Complex, eigenvalues_3x3};
use crate::model::{State, Swm};
use crate::sim::{Controller, Fall, StepOptions};

/// A period-one gait and its linear stability.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FixedPoint {
    /// Start state of the limit-cycle step (φ = 2θ).
    pub state: State,
    /// Step time, s.
    pub step_time: f64,
    /// Eigenvalues of the stride map's Jacobian, by decreasing modulus.
    pub eigenvalues: [Complex; 3],
    /// Largest |λ|.
    pub spectral_radius: f64,
    /// E = V + T at the step start, J.
    pub energy: f64,
    /// Impact loss T⁻ − T⁺ per step, J.
    pub impact_loss: f64,
    /// Newton iterations used.
    pub iterations: usize,
    /// ‖P(x*) − x*‖_∞ at the end.
    pub residual: f64,
}

impl FixedPoint {
    /// All eigenvalues inside the unit circle.
    pub fn stable(&self) -> bool {
        self.spectral_radius < 1.0
    }
}

/// Newton's largest number of iterations.
const MAX_ITERATIONS: usize = 40;
/// A damped Newton step is halved down to this fraction before it counts as stalled.
const MIN_SCALE: f64 = 1e-3;

/// The period-one gait of `controller` on `model`: Newton iteration on
/// r(x) = P(x) − x from `guess` (its φ is ignored: φ = 2θ), then the
/// eigenvalues of ∂P/∂x at x*.
///
/// ```
/// use limit_cycle_lab::prelude::*;
///
/// let options = StepOptions::default();
/// let gait = find_fixed_point(&Swm::reference(), &Passive, State::THESIS_X0, &options)?;
/// assert!(gait.stable(), "|λ| = {}", gait.spectral_radius);
/// assert!((gait.state.phi - 2.0 * gait.state.theta).abs() < 1e-15);
/// # Ok::<(), limit_cycle_lab::gait::GaitError>(())
/// ```
pub fn find_fixed_point<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    guess: State,
    options: &StepOptions,
) -> Result<FixedPoint, GaitError> {
    let slope = model.params().slope;
    let falls = |f: Box<Fall>| GaitError::Falls {
        slope,
        reason: f.reason.as_str(),
    };
    // Converged well below the integration error; see below for the map's floor.
    let tol = (options.tolerances.rtol * 1e-6).max(1e-10);
    let mut x = [guess.theta, guess.theta_dot, guess.phi_dot];
    let (mut px, _) = stride_map(model, controller, x, options).map_err(falls)?;
    let mut residual = max_abs_diff(&px, &x);
    let mut iterations = 0;
    while residual > tol {
        if iterations == MAX_ITERATIONS {
            return Err(GaitError::NoConvergence {
                slope,
                iterations,
                residual,
            });
        }
        iterations += 1;
        let jac = stride_map_jacobian(model, controller, x, options).map_err(falls)?;
        let mut a = jac;
        for (i, row) in a.iter_mut().enumerate() {
            row[i] -= 1.0;
        }
        let r = [px[0] - x[0], px[1] - x[1], px[2] - x[2]];
        let delta = linalg::solve(a, r).ok_or(GaitError::SingularJacobian { slope })?;
        let scale;
        (x, px, residual, scale) =
            damped_step(model, controller, options, x, delta, residual).map_err(falls)?;
        // The map's own floor (the integrator's step choices jump with the
        // start state) is a few 1e-10 at tight tolerances: where Newton can no
        // longer reduce the residual, within 10 × tol counts as converged.
        if scale < MIN_SCALE && residual <= 10.0 * tol {
            break;
        }
        if scale < MIN_SCALE && residual > tol {
            return Err(GaitError::NoConvergence {
                slope,
                iterations,
                residual,
            });
        }
    }
    let jac = stride_map_jacobian(model, controller, x, options).map_err(falls)?;
    let eigenvalues = eigenvalues_3x3(&jac);
    let (_, hs) = stride_map(model, controller, x, options).map_err(falls)?;
    Ok(FixedPoint {
        state: State::on_section(x[0], x[1], x[2]),
        step_time: hs.step_time,
        spectral_radius: eigenvalues[0].abs(),
        eigenvalues,
        energy: hs.energy_start,
        impact_loss: hs.impact_loss,
        iterations,
        residual,
    })
}

/// The damped Newton step x − scale·δ: the scale halves from 1 until the map
/// is defined and the residual drops, or falls below [`MIN_SCALE`] (then the
/// step is taken if the map is defined). Returns (x, P(x), residual, scale).
#[allow(clippy::type_complexity)]
fn damped_step<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    options: &StepOptions,
    x: [f64; 3],
    delta: [f64; 3],
    residual: f64,
) -> Result<([f64; 3], [f64; 3], f64, f64), Box<Fall>> {
    let mut scale = 1.0;
    loop {
        let trial = [
            x[0] - scale * delta[0],
            x[1] - scale * delta[1],
            x[2] - scale * delta[2],
        ];
        match stride_map(model, controller, trial, options) {
            Ok((pt, _)) if max_abs_diff(&pt, &trial) < residual || scale < MIN_SCALE => {
                return Ok((trial, pt, max_abs_diff(&pt, &trial), scale));
            }
            Err(f) if scale < MIN_SCALE => return Err(f),
            _ => scale *= 0.5,
        }
    }
}

fn max_abs_diff(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max)
}
