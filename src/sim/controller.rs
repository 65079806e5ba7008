//! The controller interface of a step: torques τ(q) at the configuration
//! q = (θ, φ) (thesis Section 2, eq. 12), and the passive walker.

/// An impedance controller: torques depend on the configuration only.
pub trait Controller {
    /// Generalized torques (τ_θ, τ_φ) in N·m at q = (θ, φ) in rad.
    fn torque(&self, q: [f64; 2]) -> [f64; 2];

    /// True only for a controller that never applies torque; its steps skip the
    /// work and ∫τ² quadratures (they are zero).
    fn is_passive(&self) -> bool {
        false
    }
}

/// No actuation: the passive walker.
#[derive(Clone, Copy, Debug, Default)]
pub struct Passive;

impl Controller for Passive {
    #[inline(always)]
    fn torque(&self, _q: [f64; 2]) -> [f64; 2] {
        [0.0, 0.0]
    }

    fn is_passive(&self) -> bool {
        true
    }
}

impl<C: Controller + ?Sized> Controller for &C {
    #[inline(always)]
    fn torque(&self, q: [f64; 2]) -> [f64; 2] {
        (**self).torque(q)
    }

    fn is_passive(&self) -> bool {
        (**self).is_passive()
    }
}
