//! A walk: N consecutive steps, with the optional velocity disturbance of the
//! listing (`integration_sequence_fun`, lines 27–36) at the start of step 1.

use crate::model::{State, Swm};
use crate::sim::{Controller, Fall, HeelStrike, SimError, StepOptions, StepOutcome, step};

/// A walk's steps, and the fall that ended it early, if any.
#[derive(Clone, Debug, PartialEq)]
pub struct Walk {
    /// Completed steps, in order.
    pub steps: Vec<HeelStrike>,
    /// The fall, if the walker did not complete all steps.
    pub fall: Option<Fall>,
}

impl Walk {
    /// True when every requested step ended in a heel strike.
    pub fn walked(&self) -> bool {
        self.fall.is_none()
    }

    /// Start state of the step after the last completed one.
    pub fn final_state(&self) -> Option<State> {
        self.steps.last().map(|s| s.next)
    }
}

/// θ̇ ← θ̇ (1 − mag): `mag` is a dimensionless fraction; negative is faster.
pub fn apply_disturbance(state: State, mag: f64) -> State {
    State {
        theta_dot: state.theta_dot * (1.0 - mag),
        ..state
    }
}

/// Walks up to `n_steps` steps from `start`, disturbing step 1 by `disturbance`.
///
/// ```
/// use limit_cycle_lab::prelude::*;
///
/// let model = Swm::reference();
/// let options = StepOptions::default();
/// // Pushed 5 % faster at step 1 (θ̇ ← 1.05 θ̇), the passive walker
/// // recovers (the thesis' robustness of x0 is −0.05):
/// let w = walk(&model, &Passive, State::THESIS_X0, 10, -0.05, &options)?;
/// assert!(w.walked());
/// // Slowed by half, it does not reach the next heel strike.
/// let w = walk(&model, &Passive, State::THESIS_X0, 10, 0.5, &options)?;
/// assert!(!w.walked() && w.steps.is_empty());
/// # Ok::<(), limit_cycle_lab::sim::SimError>(())
/// ```
pub fn walk<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    start: State,
    n_steps: usize,
    disturbance: f64,
    options: &StepOptions,
) -> Result<Walk, SimError> {
    if !disturbance.is_finite() {
        return Err(SimError::InvalidOptions("the disturbance must be finite"));
    }
    let mut state = apply_disturbance(start, disturbance);
    let mut steps = Vec::with_capacity(n_steps);
    for _ in 0..n_steps {
        match step(model, controller, state, options)? {
            StepOutcome::HeelStrike(hs) => {
                state = hs.next;
                steps.push(hs);
            }
            StepOutcome::Fall(f) => {
                return Ok(Walk {
                    steps,
                    fall: Some(f),
                });
            }
        }
    }
    Ok(Walk { steps, fall: None })
}
