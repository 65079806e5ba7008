//! A walk: N consecutive steps, with the optional velocity disturbance of the
//! listing (`integration_sequence_fun`, lines 27–36) at the start of step 1:
//! of the stance leg's θ̇ (`disturbance.which = 1`) or the hip's φ̇ (`which = 4`).

use serde::{Deserialize, Serialize};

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

    /// Steps retried after an integrator breakdown (the fall's included).
    pub fn retries(&self) -> usize {
        let fall = self.fall.as_ref().is_some_and(|f| f.retried);
        self.steps.iter().filter(|s| s.retried).count() + usize::from(fall)
    }

    /// Start state of the step after the last completed one.
    pub fn final_state(&self) -> Option<State> {
        self.steps.last().map(|s| s.next)
    }
}

/// Which velocity a disturbance scales (the listing's `par.disturbance.which`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum DisturbanceKind {
    /// The stance leg's θ̇ (`which = 1`), Section 5.3's disturbance.
    #[default]
    ThetaDot,
    /// The swing leg's, through the hip rate φ̇ (`which = 4`).
    PhiDot,
}

/// A disturbance kind's name that [`DisturbanceKind::parse`] does not know.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("unknown disturbance {0:?}: expected theta-dot or phi-dot")]
pub struct UnknownDisturbance(pub String);

impl DisturbanceKind {
    /// The name in the CLI and JSON: "theta-dot" or "phi-dot".
    pub fn as_str(&self) -> &'static str {
        match self {
            Self::ThetaDot => "theta-dot",
            Self::PhiDot => "phi-dot",
        }
    }

    /// Parses "theta-dot" or "phi-dot".
    pub fn parse(s: &str) -> Result<Self, UnknownDisturbance> {
        match s {
            "theta-dot" => Ok(Self::ThetaDot),
            "phi-dot" => Ok(Self::PhiDot),
            other => Err(UnknownDisturbance(other.to_owned())),
        }
    }
}

/// θ̇ ← θ̇ (1 − mag): `mag` is a dimensionless fraction; negative is faster.
pub fn apply_disturbance(state: State, mag: f64) -> State {
    apply_disturbance_to(state, DisturbanceKind::ThetaDot, mag)
}

/// θ̇ or φ̇ (by `kind`) ← itself × (1 − mag), listing lines 29–35.
pub fn apply_disturbance_to(state: State, kind: DisturbanceKind, mag: f64) -> State {
    match kind {
        DisturbanceKind::ThetaDot => State {
            theta_dot: state.theta_dot * (1.0 - mag),
            ..state
        },
        DisturbanceKind::PhiDot => State {
            phi_dot: state.phi_dot * (1.0 - mag),
            ..state
        },
    }
}

/// The velocity disturbance of the listing (`integration_sequence_fun`) at
/// the start of step 1: θ̇ or φ̇ (by `kind`) ← itself × (1 − `fraction`).
/// `fraction` is dimensionless; negative is faster (docs/conventions.md).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Push {
    /// Which velocity.
    pub kind: DisturbanceKind,
    /// The fraction taken off it (negative: added).
    pub fraction: f64,
}

impl Push {
    /// No push.
    pub const NONE: Self = Self {
        kind: DisturbanceKind::ThetaDot,
        fraction: 0.0,
    };

    /// θ̇ ← θ̇ (1 − `fraction`), the thesis' robustness test (Section 5.3).
    pub fn theta_dot(fraction: f64) -> Self {
        Self {
            kind: DisturbanceKind::ThetaDot,
            fraction,
        }
    }

    /// φ̇ ← φ̇ (1 − `fraction`), the listing's `disturbance.which = 4`.
    pub fn phi_dot(fraction: f64) -> Self {
        Self {
            kind: DisturbanceKind::PhiDot,
            fraction,
        }
    }
}

/// What a walk does: where it starts, how many steps it takes at most, and
/// the push at step 1 ([`Push::NONE`] unless [`WalkSpec::pushed`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WalkSpec {
    /// The state at the start of step 1 (before the push).
    pub start: State,
    /// Most steps.
    pub steps: usize,
    /// The push at step 1.
    pub push: Push,
}

impl WalkSpec {
    /// `steps` steps from `start`, unpushed.
    pub fn new(start: State, steps: usize) -> Self {
        Self {
            start,
            steps,
            push: Push::NONE,
        }
    }

    /// The same walk, pushed at step 1.
    pub fn pushed(self, push: Push) -> Self {
        Self { push, ..self }
    }
}

/// Walks as `spec` says: up to its steps from its start, pushed at step 1.
///
/// ```
/// use limit_cycle_lab::prelude::*;
///
/// let model = Swm::reference();
/// let options = StepOptions::default();
/// // Pushed 5 % faster at step 1 (θ̇ ← 1.05 θ̇), the passive walker
/// // recovers (the thesis' robustness of x0 is −0.05):
/// let pushed = WalkSpec::new(State::THESIS_X0, 10).pushed(Push::theta_dot(-0.05));
/// assert!(walk(&model, &Passive, pushed, &options)?.walked());
/// // Slowed by half, it does not reach the next heel strike.
/// let slowed = WalkSpec::new(State::THESIS_X0, 10).pushed(Push::theta_dot(0.5));
/// let w = walk(&model, &Passive, slowed, &options)?;
/// assert!(!w.walked() && w.steps.is_empty());
/// # Ok::<(), limit_cycle_lab::sim::SimError>(())
/// ```
pub fn walk<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    spec: WalkSpec,
    options: &StepOptions,
) -> Result<Walk, SimError> {
    let Push { kind, fraction } = spec.push;
    if !fraction.is_finite() {
        return Err(SimError::InvalidOptions("the disturbance must be finite"));
    }
    let mut state = apply_disturbance_to(spec.start, kind, fraction);
    let mut steps = Vec::with_capacity(spec.steps.min(MAX_RESERVED_STEPS));
    for _ in 0..spec.steps {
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

/// Steps reserved up front (a walk of more steps grows as it goes).
const MAX_RESERVED_STEPS: usize = 4096;
