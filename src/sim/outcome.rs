//! Results of a simulated step: a heel strike or a named fall.

use serde::Serialize;

use crate::integrate::Stats;
use crate::model::State;

/// Why the walker fell.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum FallReason {
    /// No valid heel strike within the step time limit (1.6 s, `par.dt_I`).
    Timeout,
    /// The stance normal force Q_yc dropped to ≤ 0 (unidirectional contact).
    Liftoff,
    /// |θ| reached π/2: the walker lies on the ground.
    Angle,
    /// The integrator broke down (step-size underflow, non-finite values, step limit).
    Integrator,
}

impl FallReason {
    /// The name used in JSON and tables.
    pub fn as_str(&self) -> &'static str {
        match self {
            Self::Timeout => "timeout",
            Self::Liftoff => "liftoff",
            Self::Angle => "angle",
            Self::Integrator => "integrator",
        }
    }
}

/// A point of the sampled trajectory (only when requested).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Sample {
    /// Time since the step start, s.
    pub t: f64,
    /// State (θ, φ, θ̇, φ̇).
    pub state: State,
    /// Torques (τ_θ, τ_φ), N·m.
    pub torque: [f64; 2],
    /// Potential energy V, J.
    pub potential: f64,
    /// Kinetic energy T, J.
    pub kinetic: f64,
}

/// A completed step that ended in a heel strike.
#[derive(Clone, Debug, PartialEq)]
pub struct HeelStrike {
    /// State at the step start.
    pub start: State,
    /// State just before impact.
    pub end: State,
    /// Start state of the next step (after impact and leg swap).
    pub next: State,
    /// Step time, s.
    pub step_time: f64,
    /// E = V + T at the step start, J (NaN unless `StepOptions::track_energy`).
    pub energy_start: f64,
    /// Largest E over the step up to impact, J (NaN untracked).
    pub energy_max: f64,
    /// Smallest E over the step up to impact, J (NaN untracked).
    pub energy_min: f64,
    /// Kinetic energy lost in the impact, T⁻ − T⁺ ≥ 0, J.
    pub impact_loss: f64,
    /// Signed actuator work ∫(τ_θ θ̇ + τ_φ φ̇) dt over the step, J.
    pub work: f64,
    /// ∫τ_θ² dt and ∫τ_φ² dt over the step, N²·m²·s.
    pub torque_sq_integral: [f64; 2],
    /// The sampled trajectory, if requested: every `sample_dt` from 0, then the
    /// exact pre-impact state at `step_time` (a fall by angle or lift-off ends
    /// the same way at its detection).
    pub trajectory: Option<Vec<Sample>>,
    /// Integrator work for this step (both attempts when retried).
    pub stats: Stats,
    /// The integrator broke down at the step's tolerances and the step was
    /// run again at [`StepOptions::retry`](crate::sim::StepOptions::retry)'s.
    pub retried: bool,
}

impl HeelStrike {
    /// RMS torque of each joint over the step, N·m.
    pub fn rms_torque(&self) -> [f64; 2] {
        self.torque_sq_integral
            .map(|i| (i.max(0.0) / self.step_time).sqrt())
    }
}

/// A step that ended in a fall.
#[derive(Clone, Debug, PartialEq)]
pub struct Fall {
    /// Why.
    pub reason: FallReason,
    /// State at the step start.
    pub start: State,
    /// Last state reached.
    pub state: State,
    /// Time since the step start, s.
    pub time: f64,
    /// E at the step start, J (NaN unless `StepOptions::track_energy`).
    pub energy_start: f64,
    /// Largest E seen before the fall, J (NaN untracked).
    pub energy_max: f64,
    /// Work done before the fall, J.
    pub work: f64,
    /// The sampled trajectory, if requested.
    pub trajectory: Option<Vec<Sample>>,
    /// Integrator work for this step (both attempts when retried).
    pub stats: Stats,
    /// The step was retried at [`StepOptions::retry`](crate::sim::StepOptions::retry)'s tolerances.
    pub retried: bool,
}

/// The result of one step.
#[derive(Clone, Debug, PartialEq)]
pub enum StepOutcome {
    /// The swing foot struck the ground.
    HeelStrike(HeelStrike),
    /// The walker fell.
    Fall(Fall),
}

impl StepOutcome {
    /// True when the step was retried after an integrator breakdown.
    pub fn retried(&self) -> bool {
        match self {
            Self::HeelStrike(h) => h.retried,
            Self::Fall(f) => f.retried,
        }
    }
}

/// Input that cannot be simulated at all (as opposed to a fall).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SimError {
    /// The start state has a NaN or infinite component.
    #[error("the start state must be four finite numbers")]
    NonFiniteState,
    /// The options are invalid (e.g. a non-positive sample interval).
    #[error("invalid simulation options: {0}")]
    InvalidOptions(&'static str),
}
