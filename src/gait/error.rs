//! Why no period-one gait was found.

use crate::model::ModelError;
use crate::sim::SimError;

/// Why no fixed point was found.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum GaitError {
    /// The stride map fell (reason given) at this slope, so no gait continues here.
    #[error(
        "no fixed point found: at slope {slope} rad the walker falls ({reason}) before the next heel strike, so no period-one gait continues there"
    )]
    Falls {
        /// Slope γ, rad.
        slope: f64,
        /// The fall's reason ([`FallReason::as_str`](crate::sim::FallReason::as_str)).
        reason: &'static str,
    },
    /// Newton did not converge.
    #[error(
        "no fixed point found: Newton did not converge at slope {slope} rad after {iterations} iterations (residual {residual:.3e})"
    )]
    NoConvergence {
        /// Slope γ, rad.
        slope: f64,
        /// Newton iterations done.
        iterations: usize,
        /// ‖P(x) − x‖_∞ at the last iterate.
        residual: f64,
    },
    /// P − I is singular at the iterate.
    #[error(
        "no fixed point found: the stride map's Jacobian minus I is singular at slope {slope} rad"
    )]
    SingularJacobian {
        /// Slope γ, rad.
        slope: f64,
    },
    /// Foot-mass continuation left the long-period branch: Newton converged
    /// on another gait, however short the step.
    #[error(
        "no fixed point found: continuation to foot mass {foot_mass} kg jumps off the long-period gait (its state moves by {jump:.3})"
    )]
    BranchJump {
        /// The foot mass of the step, kg.
        foot_mass: f64,
        /// ‖Δ(θ, θ̇, φ̇)‖∞ of the step.
        jump: f64,
    },
    /// The model's parameters are out of range.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The start state or the step options cannot be simulated.
    #[error(transparent)]
    Sim(#[from] SimError),
}
