//! Slope or foot mass changed while the walker has a policy (thesis Section
//! 6: a policy fitted for one model may not walk on another): the notice that
//! says whether the policy still walks on the new model.

use crate::control::Policy;
use crate::model::{State, Swm};
use crate::sim::WalkSpec;
use crate::sim::{StepOptions, walk};

/// Steps the policy must walk from x0 to count as walking (Table 1's test).
pub const CHECK_STEPS: usize = 10;

/// Whether the policy walks on the new model.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    /// Not checked yet (it is, on the next frame).
    Pending,
    /// Walks [`CHECK_STEPS`] steps.
    Walks,
    /// Falls after this many steps, for this reason.
    Falls(usize, String),
    /// The simulation refused (the message says why).
    Error(String),
}

impl Verdict {
    /// "pending", "walks", "falls" or "error" (for `lcl_status()`).
    pub fn as_str(&self) -> &'static str {
        match self {
            Self::Pending => "pending",
            Self::Walks => "walks",
            Self::Falls(..) => "falls",
            Self::Error(_) => "error",
        }
    }
}

/// The notice after a model change.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelChange {
    /// The verdict on the current model.
    pub verdict: Verdict,
    /// Whether a learning run was ended and kept among the earlier runs.
    pub kept_run: bool,
    /// Whether learning was running (it stops with the change).
    pub stopped_learning: bool,
}

/// Walks the policy [`CHECK_STEPS`] steps from x0 on `model`.
pub fn check_policy(model: &Swm, policy: &Policy) -> Verdict {
    match walk(
        model,
        policy,
        WalkSpec::new(State::THESIS_X0, CHECK_STEPS),
        &StepOptions::default(),
    ) {
        Ok(w) if w.walked() => Verdict::Walks,
        Ok(w) => Verdict::Falls(
            w.steps.len(),
            w.fall
                .map_or_else(|| "fell".to_owned(), |f| f.reason.as_str().to_owned()),
        ),
        Err(e) => Verdict::Error(e.to_string()),
    }
}
