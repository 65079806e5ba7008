//! Physical parameters of the SWM (thesis Section 5.2; defaults per NOTES.md).

use serde::{Deserialize, Serialize};

/// Parameters of the Simplest Walking Model, SI units.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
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

/// A model that cannot be simulated.
#[derive(Clone, Debug, PartialEq)]
pub enum ModelError {
    /// A parameter is NaN or infinite.
    NonFinite(&'static str),
    /// A mass, length or gravity that must be positive is not.
    NotPositive(&'static str),
    /// The slope is outside (−π/4, π/4), where the model is meaningless.
    SlopeOutOfRange(f64),
    /// A start state has a NaN or infinite component.
    NonFiniteState,
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NonFinite(name) => write!(f, "{name} must be a finite number"),
            Self::NotPositive(name) => write!(f, "{name} must be positive"),
            Self::SlopeOutOfRange(s) => write!(f, "slope {s} rad is outside (-pi/4, pi/4)"),
            Self::NonFiniteState => write!(f, "the state must have four finite components"),
        }
    }
}

impl std::error::Error for ModelError {}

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

    /// Checks that every parameter is finite and physically meaningful.
    pub fn validate(&self) -> Result<(), ModelError> {
        let fields = [
            ("slope", self.slope),
            ("foot mass", self.foot_mass),
            ("leg length", self.leg_length),
            ("hip mass", self.hip_mass),
            ("gravity", self.gravity),
        ];
        for (name, value) in fields {
            if !value.is_finite() {
                return Err(ModelError::NonFinite(name));
            }
        }
        for (name, value) in &fields[1..] {
            if *value <= 0.0 {
                return Err(ModelError::NotPositive(name));
            }
        }
        if self.slope.abs() >= std::f64::consts::FRAC_PI_4 {
            return Err(ModelError::SlopeOutOfRange(self.slope));
        }
        Ok(())
    }

    /// Total mass m_h + 2 m_f in kg.
    pub fn total_mass(&self) -> f64 {
        self.hip_mass + 2.0 * self.foot_mass
    }
}
