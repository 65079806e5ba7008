//! Physical parameters of the SWM (thesis Section 5.2; defaults per docs/conventions.md).

use serde::{Deserialize, Serialize};

use crate::model::limits::{self, ModelError};

/// Parameters of the Simplest Walking Model, SI units.
///
/// Files that hold a model refuse unknown keys, so a misspelt parameter is
/// an error, not a silent default.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SwmParams {
    /// Slope γ in rad (positive: downhill in +x).
    pub slope: f64,
    /// Foot mass m_f in kg (each foot).
    pub foot_mass: f64,
    /// Leg length L in m.
    pub leg_length: f64,
    /// Hip mass m_h in kg.
    pub hip_mass: f64,
    /// Gravitational acceleration g in m/s².
    pub gravity: f64,
}

impl Default for SwmParams {
    /// The thesis' reference case: L = 1 m, m_h = 1 kg, g = 10 m/s², m_f = 0.001 kg, γ = 0.004 rad.
    fn default() -> Self {
        Self {
            slope: 0.004,
            foot_mass: 0.001,
            leg_length: 1.0,
            hip_mass: 1.0,
            gravity: 10.0,
        }
    }
}

impl SwmParams {
    /// The reference model with another slope and foot mass.
    pub fn with_slope_and_foot_mass(slope: f64, foot_mass: f64) -> Self {
        Self {
            slope,
            foot_mass,
            ..Self::default()
        }
    }

    /// Checks every parameter against the range table of
    /// [`limits`](crate::model::limits), in field order; the error names the
    /// first parameter out of range and its range.
    pub fn validate(&self) -> Result<(), ModelError> {
        for (limit, value) in [
            (limits::SLOPE, self.slope),
            (limits::FOOT_MASS, self.foot_mass),
            (limits::LEG_LENGTH, self.leg_length),
            (limits::HIP_MASS, self.hip_mass),
            (limits::GRAVITY, self.gravity),
        ] {
            limit.check(value)?;
        }
        Ok(())
    }

    /// Total mass m_h + 2 m_f in kg.
    pub fn total_mass(&self) -> f64 {
        self.hip_mass + 2.0 * self.foot_mass
    }
}
