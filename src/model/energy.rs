//! Mechanical energy of the SWM, Appendix B-3, and actuator power.
//!
//! V is zero at the current stance foot and counts both masses (docs/conventions.md; eq.
//! B-22 as printed has typos, so V is derived from the positions B-5).
//! T = ½ q̇ᵀ M(φ) q̇ with the reduced mass matrix of eq. 12 (B-23 to B-27).
//! The formulas live in [`StanceTerms`](crate::model::dynamics::StanceTerms),
//! which shares its trigonometry with the equations of motion.

use crate::model::{Swm, dynamics};

/// Potential energy V in J, relative to the stance foot.
pub fn potential(model: &Swm, theta: f64, phi: f64) -> f64 {
    dynamics::stance_terms(model, [theta, phi, 0.0, 0.0]).potential(model)
}

/// Kinetic energy T in J with the stance foot at rest.
pub fn kinetic(model: &Swm, x: [f64; 4]) -> f64 {
    dynamics::stance_terms(model, x).kinetic(x)
}

/// Total energy E = V + T in J (eq. B-20).
pub fn total(model: &Swm, x: [f64; 4]) -> f64 {
    let terms = dynamics::stance_terms(model, x);
    terms.potential(model) + terms.kinetic(x)
}

/// Actuator power τ_θ θ̇ + τ_φ φ̇ in W; its integral over a step is the work of eq. 18.
#[inline]
pub fn actuator_power(tau: [f64; 2], x: [f64; 4]) -> f64 {
    tau[0] * x[2] + tau[1] * x[3]
}
