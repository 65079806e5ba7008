//! The period-one gait: the fixed point x* = P(x*) of the stride map and its
//! stability from the eigenvalues of ∂P/∂x (stable when all |λ| < 1), as
//! Newton finds it ([`super::find_fixed_point`]).

use serde::Serialize;

use crate::linalg::Complex;
use crate::model::State;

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
