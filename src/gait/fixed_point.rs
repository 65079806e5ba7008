//! The period-one gait: the fixed point x* = P(x*) of the stride map, found by
//! Newton's method with a finite-difference Jacobian, and its stability from the
//! eigenvalues of ∂P/∂x (stable when all |λ| < 1).

use serde::Serialize;

use crate::gait::stride_map::{stride_map, stride_map_jacobian};
use crate::linalg;
use crate::linalg::{Complex, eigenvalues_3x3};
use crate::model::{State, Swm};
use crate::sim::{Controller, StepOptions};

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

/// Why no fixed point was found.
#[derive(Clone, Debug, PartialEq)]
pub enum GaitError {
    /// The stride map fell (reason given) at this slope, so no gait continues here.
    Falls { slope: f64, reason: &'static str },
    /// Newton did not converge.
    NoConvergence {
        slope: f64,
        iterations: usize,
        residual: f64,
    },
    /// P − I is singular at the iterate.
    SingularJacobian { slope: f64 },
    /// Invalid model or input.
    Invalid(String),
}

impl std::fmt::Display for GaitError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Falls { slope, reason } => write!(
                f,
                "no fixed point found: at slope {slope} rad the walker falls ({reason}) before the next heel strike, so no period-one gait continues there"
            ),
            Self::NoConvergence {
                slope,
                iterations,
                residual,
            } => write!(
                f,
                "no fixed point found: Newton did not converge at slope {slope} rad after {iterations} iterations (residual {residual:.3e})"
            ),
            Self::SingularJacobian { slope } => write!(
                f,
                "no fixed point found: the stride map's Jacobian minus I is singular at slope {slope} rad"
            ),
            Self::Invalid(why) => write!(f, "{why}"),
        }
    }
}

impl std::error::Error for GaitError {}

/// Newton iteration on r(x) = P(x) − x from `guess` (its φ is ignored: φ = 2θ).
pub fn find_fixed_point<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    guess: State,
    options: &StepOptions,
) -> Result<FixedPoint, GaitError> {
    const MAX_ITERATIONS: usize = 40;
    let slope = model.params().slope;
    let falls = |f: Box<crate::sim::Fall>| GaitError::Falls {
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
        // Damped step: halve until the map is defined and the residual drops.
        let mut scale = 1.0;
        loop {
            let trial = [
                x[0] - scale * delta[0],
                x[1] - scale * delta[1],
                x[2] - scale * delta[2],
            ];
            match stride_map(model, controller, trial, options) {
                Ok((pt, _)) if max_abs_diff(&pt, &trial) < residual || scale < 1e-3 => {
                    x = trial;
                    px = pt;
                    residual = max_abs_diff(&pt, &trial);
                    break;
                }
                Err(f) if scale < 1e-3 => return Err(falls(f)),
                _ => scale *= 0.5,
            }
        }
        // The map's own floor (the integrator's step choices jump with the
        // start state) is a few 1e-10 at tight tolerances: where Newton can no
        // longer reduce the residual, within 10 × tol counts as converged.
        if scale < 1e-3 && residual <= 10.0 * tol {
            break;
        }
        if scale < 1e-3 && residual > tol {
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

fn max_abs_diff(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max)
}
