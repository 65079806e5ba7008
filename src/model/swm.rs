//! A validated SWM ready to simulate: the parameters plus constants that every
//! right-hand-side evaluation would otherwise recompute (sin γ, cos γ).

use crate::math;
use crate::model::{ModelError, SwmParams};

/// A validated Simplest Walking Model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Swm {
    params: SwmParams,
    sin_slope: f64,
    cos_slope: f64,
}

impl Swm {
    /// Validates `params` (finite, positive masses, |γ| < π/4).
    pub fn new(params: SwmParams) -> Result<Self, ModelError> {
        params.validate()?;
        let (sin_slope, cos_slope) = math::sin_cos(params.slope);
        Ok(Self {
            params,
            sin_slope,
            cos_slope,
        })
    }

    /// The thesis' reference model (γ = 0.004 rad, m_f = 0.001 kg).
    pub fn reference() -> Self {
        Self::new(SwmParams::default()).unwrap_or_else(|_| unreachable!("defaults are valid"))
    }

    /// The parameters.
    pub fn params(&self) -> &SwmParams {
        &self.params
    }

    /// sin γ.
    #[inline(always)]
    pub fn sin_slope(&self) -> f64 {
        self.sin_slope
    }

    /// cos γ.
    #[inline(always)]
    pub fn cos_slope(&self) -> f64 {
        self.cos_slope
    }
}
