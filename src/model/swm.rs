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
    consts: Constants,
}

/// Products of parameters that appear in every evaluation of eq. 14.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Constants {
    /// m_h L², kg·m².
    pub hip_l2: f64,
    /// m_f L², kg·m².
    pub foot_l2: f64,
    /// g L (m_h + m_f), J.
    pub gl_hip_foot: f64,
    /// g L m_f, J.
    pub gl_foot: f64,
}

impl Swm {
    /// Validates `params` against the range table of [`limits`](crate::model::limits).
    pub fn new(params: SwmParams) -> Result<Self, ModelError> {
        params.validate()?;
        let (sin_slope, cos_slope) = math::sin_cos(params.slope);
        let (mh, mf, l, g) = (
            params.hip_mass,
            params.foot_mass,
            params.leg_length,
            params.gravity,
        );
        let consts = Constants {
            hip_l2: mh * l * l,
            foot_l2: mf * l * l,
            gl_hip_foot: g * l * (mh + mf),
            gl_foot: g * l * mf,
        };
        Ok(Self {
            params,
            sin_slope,
            cos_slope,
            consts,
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

    /// Parameter products for the equations of motion.
    #[inline(always)]
    pub fn consts(&self) -> &Constants {
        &self.consts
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
