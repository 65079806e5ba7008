//! Why a command failed: a message for the user, or a failed write to
//! standard output (which `main` reports differently, see `output`).

use crate::output::OutputError;

/// The error of a command.
#[derive(Debug)]
pub enum CliError {
    /// Bad input or a failed computation, said in words.
    Message(String),
    /// Standard output could not be written.
    Output(OutputError),
}

impl From<String> for CliError {
    fn from(message: String) -> Self {
        Self::Message(message)
    }
}

impl From<&str> for CliError {
    fn from(message: &str) -> Self {
        Self::Message(message.to_owned())
    }
}

impl From<OutputError> for CliError {
    fn from(e: OutputError) -> Self {
        Self::Output(e)
    }
}

/// What a command returns.
pub type CliResult = Result<(), CliError>;

/// The core's typed errors become messages (their `Display` is the message).
macro_rules! from_core {
    ($($t:ty),* $(,)?) => {
        $(impl From<$t> for CliError {
            fn from(e: $t) -> Self {
                Self::Message(e.to_string())
            }
        })*
    };
}

from_core!(
    limit_cycle_lab::gait::GaitError,
    limit_cycle_lab::gait::RobustnessError,
    limit_cycle_lab::learn::CurveFileError,
    limit_cycle_lab::learn::PowerError,
    limit_cycle_lab::model::ModelError,
    limit_cycle_lab::sim::SimError,
    limit_cycle_lab::synthesis::FitError,
    limit_cycle_lab::synthesis::TrainingError,
    limit_cycle_lab::synthesis::policy_file::PolicyFileError,
);
