//! Mechanical energy of the SWM, Appendix B-3, and actuator power.
//!
//! V is zero at the current stance foot and counts both masses (NOTES.md; eq.
//! B-22 as printed has typos, so V is derived from the positions B-5):
//! V = g L [(m_h + m_f) cos(θ − γ) − m_f cos(φ − θ + γ)].
//! T = ½ q̇ᵀ M(φ) q̇ with the reduced mass matrix of eq. 12 (B-23 to B-27).

use crate::math;
use crate::model::Swm;

/// Potential energy V in J, relative to the stance foot.
pub fn potential(model: &Swm, theta: f64, phi: f64) -> f64 {
    let p = model.params();
    p.gravity
        * p.leg_length
        * ((p.hip_mass + p.foot_mass) * math::cos(theta - p.slope)
            - p.foot_mass * math::cos(phi - theta + p.slope))
}

/// Kinetic energy T in J with the stance foot at rest.
pub fn kinetic(model: &Swm, x: [f64; 4]) -> f64 {
    let p = model.params();
    let [_, phi, td, pd] = x;
    let one_minus_cos = 1.0 - math::cos(phi);
    let mf = p.foot_mass;
    0.5 * p.leg_length
        * p.leg_length
        * ((p.hip_mass + 2.0 * mf * one_minus_cos) * td * td - 2.0 * mf * one_minus_cos * td * pd
            + mf * pd * pd)
}

/// Total energy E = V + T in J (eq. B-20).
pub fn total(model: &Swm, x: [f64; 4]) -> f64 {
    potential(model, x[0], x[1]) + kinetic(model, x)
}

/// Actuator power τ_θ θ̇ + τ_φ φ̇ in W; its integral over a step is the work of eq. 18.
#[inline]
pub fn actuator_power(tau: [f64; 2], x: [f64; 4]) -> f64 {
    tau[0] * x[2] + tau[1] * x[3]
}
