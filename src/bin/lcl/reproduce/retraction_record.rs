//! The checks of the cycle's swing-leg retraction as a part file holds it
//! (the core's `Retraction`): finite, in physical ranges,
//! and its two verdicts consistent with the signs they are read from.

use limit_cycle_lab::benchmark::Retraction;
use limit_cycle_lab::synthesis::file_error::FileError;

use crate::part::{PartError, PartProblem};

/// The checks of a part's retraction (the core's `Retraction`, read as it is).
pub trait RetractionCheck {
    /// Checks the record at `field` (`….lc.retraction`); a step lasts at most
    /// `max_step_time` s.
    fn check(&self, field: &str, max_step_time: f64) -> Result<(), PartError>;
}

impl RetractionCheck for Retraction {
    fn check(&self, field: &str, max_step_time: f64) -> Result<(), PartError> {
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
