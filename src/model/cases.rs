//! The thesis' three cases (Section 5.2) and custom ones: the model the policy
//! must make walk. Training trajectories always come from the reference model.

use serde::{Deserialize, Serialize};

use crate::model::SwmParams;

/// A case name that [`Case::parse`] does not know.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("unknown case {0:?}: expected reference, slope-modified, mass-modified or custom")]
pub struct UnknownCase(pub String);

/// A named experiment case.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Case {
    /// γ = 0.004 rad, m_f = 0.001 kg: the passive walker itself.
    #[serde(rename = "reference")]
    Reference,
    /// γ = 0 (flat ground), m_f = 0.001 kg.
    #[serde(rename = "slope-modified")]
    SlopeModified,
    /// γ = 0, m_f = 0.01 kg (ten times the reference).
    #[serde(rename = "mass-modified")]
    MassModified,
    /// Any other slope and foot mass.
    #[serde(rename = "custom")]
    Custom,
}

impl Case {
    /// The three thesis cases.
    pub const THESIS: [Case; 3] = [Case::Reference, Case::SlopeModified, Case::MassModified];

    /// The name used in files and the CLI.
    pub fn as_str(&self) -> &'static str {
        match self {
            Self::Reference => "reference",
            Self::SlopeModified => "slope-modified",
            Self::MassModified => "mass-modified",
            Self::Custom => "custom",
        }
    }

    /// Parses a case name.
    pub fn parse(s: &str) -> Result<Self, UnknownCase> {
        match s {
            "reference" => Ok(Self::Reference),
            "slope-modified" => Ok(Self::SlopeModified),
            "mass-modified" => Ok(Self::MassModified),
            "custom" => Ok(Self::Custom),
            other => Err(UnknownCase(other.to_owned())),
        }
    }

    /// (slope rad, foot mass kg) of the case; `None` for custom.
    pub fn slope_and_foot_mass(&self) -> Option<(f64, f64)> {
        match self {
            Self::Reference => Some((0.004, 0.001)),
            Self::SlopeModified => Some((0.0, 0.001)),
            Self::MassModified => Some((0.0, 0.01)),
            Self::Custom => None,
        }
    }

    /// The case's model with the reference L, m_h, g.
    pub fn params(&self) -> Option<SwmParams> {
        self.slope_and_foot_mass()
            .map(|(s, m)| SwmParams::with_slope_and_foot_mass(s, m))
    }
}
