//! The cycle's swing-leg retraction as it travels in a part file (the core's
//! `Retraction`, field for field) and its checks: finite, in physical ranges,
//! and its two verdicts consistent with the signs they are read from.

use limit_cycle_lab::benchmark::Retraction;
use limit_cycle_lab::synthesis::file_error::FileError;
use serde::{Deserialize, Serialize};

use crate::part::{PartError, PartProblem};

/// The swing leg just before heel strike (see the core's `Retraction`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RetractionRecord {
    /// φ, rad.
    pub phi: f64,
    /// φ̇, rad/s.
    pub phi_dot: f64,
    /// α̇ = θ̇ − φ̇, rad/s.
    pub swing_leg_rate: f64,
    pub inter_leg_closing: bool,
    pub swing_leg_backward: bool,
    /// rad.
    pub closing_angle: f64,
    /// s.
    pub closing_time: f64,
}

impl From<&Retraction> for RetractionRecord {
    fn from(r: &Retraction) -> Self {
        let Retraction {
            phi,
            phi_dot,
            swing_leg_rate,
            inter_leg_closing,
            swing_leg_backward,
            closing_angle,
            closing_time,
        } = *r;
        Self {
            phi,
            phi_dot,
            swing_leg_rate,
            inter_leg_closing,
            swing_leg_backward,
            closing_angle,
            closing_time,
        }
    }
}

impl RetractionRecord {
    /// Checks the record at `field` (`….lc.retraction`); a step lasts at most
    /// `max_step_time` s.
    pub fn check(&self, field: &str, max_step_time: f64) -> Result<(), PartError> {
        let pi = std::f64::consts::PI;
        let at = |name: &str| format!("{field}.{name}");
        FileError::check_range(|| at("phi"), self.phi, [-pi, pi], " rad")?;
        FileError::check_range(|| at("phi_dot"), self.phi_dot, [-100.0, 100.0], " rad/s")?;
        FileError::check_range(
            || at("swing_leg_rate"),
            self.swing_leg_rate,
            [-100.0, 100.0],
            " rad/s",
        )?;
        FileError::check_range(
            || at("closing_angle"),
            self.closing_angle,
            [0.0, pi],
            " rad",
        )?;
        FileError::check_range(
            || at("closing_time"),
            self.closing_time,
            [0.0, max_step_time],
            " s",
        )?;
        let consistent = self.inter_leg_closing == (self.phi * self.phi_dot < 0.0)
            && self.swing_leg_backward == (self.swing_leg_rate < 0.0);
        if !consistent {
            return Err(FileError::field(
                field,
                PartProblem::Unit(
                    "inter_leg_closing and swing_leg_backward must match the signs of φ φ̇ and α̇"
                        .into(),
                ),
            ));
        }
        Ok(())
    }
}
