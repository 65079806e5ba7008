//! Virtual gravity (Asano & Yamakita 2001; the listing's `controller_vg` and
//! `v_gamma`), the thesis' comparison controller: the torques are the
//! generalised forces of gravity tilted to a virtual slope γ_v minus those of
//! the real slope γ, τ = −∂V/∂q(γ_v) + ∂V/∂q(γ), so the stance phase (eq. 14)
//! on γ is the passive one on γ_v. This is exact for the SWM, whose two
//! coordinates θ and φ are both actuated; the impact (B-18) and the heel-strike
//! condition do not depend on gravity.

use crate::model::limits::Limit;
use crate::model::{ModelError, Swm, SwmParams, dynamics};
use crate::sim::Controller;

/// The virtual slope γ_v, rad: the range of the real slope (`model::limits::SLOPE`).
pub const VIRTUAL_SLOPE: Limit = Limit {
    name: "virtual slope",
    field: "virtual_slope",
    unit: "rad",
    min: -0.5,
    max: 0.5,
};

/// The virtual-gravity controller of a model and a virtual slope.
#[derive(Clone, Copy, Debug)]
pub struct VirtualGravity {
    real: Swm,
    tilted: Swm,
}

impl VirtualGravity {
    /// Virtual gravity on `model` (its slope is the real one) towards the
    /// virtual slope `virtual_slope` in rad, checked against [`VIRTUAL_SLOPE`].
    ///
    /// ```
    /// use limit_cycle_lab::control::virtual_gravity::VirtualGravity;
    /// use limit_cycle_lab::prelude::*;
    ///
    /// // Flat ground, walking as if on the reference slope 0.004 rad.
    /// let flat = Swm::new(Case::SlopeModified.params().ok_or("a thesis case")?)?;
    /// let vg = VirtualGravity::new(&flat, 0.004)?;
    /// let w = walk(&flat, &vg, WalkSpec::new(State::THESIS_X0, 10), &StepOptions::default())?;
    /// assert!(w.walked());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn new(model: &Swm, virtual_slope: f64) -> Result<Self, ModelError> {
        let slope = VIRTUAL_SLOPE.check(virtual_slope)?;
        let tilted = Swm::new(SwmParams {
            slope,
            ..*model.params()
        })?;
        Ok(Self {
            real: *model,
            tilted,
        })
    }

    /// The virtual slope γ_v, rad.
    pub fn virtual_slope(&self) -> f64 {
        self.tilted.params().slope
    }

    /// The real slope γ, rad.
    pub fn real_slope(&self) -> f64 {
        self.real.params().slope
    }
}

impl Controller for VirtualGravity {
    /// −∂V/∂q on γ_v minus −∂V/∂q on γ, N·m: the bias h of eq. 14 at q̇ = 0
    /// is the gravity term alone.
    #[inline]
    fn torque(&self, q: [f64; 2]) -> [f64; 2] {
        let trig = dynamics::Trig::of(q[0], q[1]);
        let x = [q[0], q[1], 0.0, 0.0];
        let tilted = dynamics::stance_terms_with(&self.tilted, x, trig).bias;
        let real = dynamics::stance_terms_with(&self.real, x, trig).bias;
        [tilted[0] - real[0], tilted[1] - real[1]]
    }
}
