//! Impedance controllers τ(q): maps from the configuration q = (θ, φ) to the
//! generalized torques (τ_θ, τ_φ) of eq. 12 (thesis Section 2), built from
//! normalized compactly supported RBFs and fitted by least squares (Appendix C).

pub mod cases;
pub mod centers;
pub mod fit;
pub mod fit_steps;
pub mod initial;
pub mod policy;
pub mod policy_file;
pub mod provenance;
pub mod rbf;
pub mod training;

pub use cases::Case;
pub use policy::{Param, Policy};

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
