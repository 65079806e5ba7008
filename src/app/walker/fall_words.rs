//! Falls in plain words, for the walker banner and the model-change notice.

use crate::sim::{FallReason, StepOptions};

/// Plain words for a fall reason code from the core ([`FallReason::as_str`]).
pub fn fall_words(code: &str) -> String {
    let all = [
        FallReason::Timeout,
        FallReason::Liftoff,
        FallReason::Angle,
        FallReason::Integrator,
    ];
    match all.into_iter().find(|r| r.as_str() == code) {
        Some(FallReason::Timeout) => format!(
            "fell: no heel strike within {:.1} s",
            StepOptions::default().max_step_time
        ),
        Some(FallReason::Liftoff) => "fell: the stance foot lifted off the ground".to_owned(),
        Some(FallReason::Angle) => "fell: the stance leg reached horizontal".to_owned(),
        Some(FallReason::Integrator) => "fell: the simulation failed (integrator)".to_owned(),
        None => format!("fell: {code}"),
    }
}
