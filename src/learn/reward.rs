//! Per-step reward of an episode (thesis eq. 17 and `Policy_Eval.m`; docs/conventions.md).
//!
//! Listing set (default): R = max(0, R_step − R_Δ(Δθ² + Δθ̇²) − R_t‖t_steps − t₀‖
//! − R_τ,ank τ̄_θ − R_τ,hip τ̄_φ), with Δ against x0 and ‖·‖ over all steps so far.
//! Paper set (eq. 17): R = max(0, R_step − R_Δ(|Δθ| + |Δθ̇|) − R_t|t_h − t₀| − R_τ‖τ̄‖),
//! with Δ against the previous step's start. τ̄ is the RMS torque over the step.

use serde::{Deserialize, Serialize};

use crate::math;
use crate::model::State;

/// Which reward.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum RewardSet {
    /// `Policy_Eval.m` with the main script's weights.
    #[serde(rename = "listing")]
    Listing,
    /// Eq. 17 with Section 5.1's weights.
    #[serde(rename = "paper")]
    Paper,
}

/// Reward weights. For the paper set only `torque_ankle` is used, as R_τ.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RewardWeights {
    /// Which formula.
    pub set: RewardSet,
    /// R_step.
    pub step: f64,
    /// R_Δ.
    pub change: f64,
    /// R_t, per second.
    pub time: f64,
    /// R_τ,ank (listing) or R_τ (paper), per N·m.
    pub torque_ankle: f64,
    /// R_τ,hip, per N·m (listing only).
    pub torque_hip: f64,
    /// Reference step time t₀, s.
    pub t0: f64,
}

impl RewardWeights {
    /// Listing: R_step = 1, R_Δ = 10, R_t = 1, R_τ,ank = 10, R_τ,hip = 100.
    pub const LISTING: RewardWeights = RewardWeights {
        set: RewardSet::Listing,
        step: 1.0,
        change: 10.0,
        time: 1.0,
        torque_ankle: 10.0,
        torque_hip: 100.0,
        t0: State::THESIS_STEP_TIME,
    };

    /// Paper: R_step = 1, R_Δ = 10, R_t = 1, R_τ = 5.
    pub const PAPER: RewardWeights = RewardWeights {
        set: RewardSet::Paper,
        step: 1.0,
        change: 10.0,
        time: 1.0,
        torque_ankle: 5.0,
        torque_hip: 0.0,
        t0: State::THESIS_STEP_TIME,
    };

    /// The default weights of a set.
    pub fn of(set: RewardSet) -> Self {
        match set {
            RewardSet::Listing => Self::LISTING,
            RewardSet::Paper => Self::PAPER,
        }
    }
}

/// What the reward needs to know about one completed step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepFacts {
    /// Start state of this step.
    pub start: State,
    /// Start state of the next step.
    pub next: State,
    /// Step time, s.
    pub step_time: f64,
    /// RMS torques (ankle, hip) over the step, N·m.
    pub rms_torque: [f64; 2],
}

/// The reward of step h given all completed steps `steps[..=h]` and the episode start x0.
pub fn step_reward(w: &RewardWeights, x0: State, steps: &[StepFacts]) -> f64 {
    let Some(last) = steps.last() else { return 0.0 };
    let r = match w.set {
        RewardSet::Listing => {
            let d_theta = last.next.theta - x0.theta;
            let d_rate = last.next.theta_dot - x0.theta_dot;
            let dt = steps
                .iter()
                .map(|s| (s.step_time - w.t0).powi(2))
                .sum::<f64>()
                .sqrt();
            w.step
                - w.change * (d_theta * d_theta + d_rate * d_rate)
                - w.time * dt
                - w.torque_ankle * last.rms_torque[0]
                - w.torque_hip * last.rms_torque[1]
        }
        RewardSet::Paper => {
            let d_theta = last.next.theta - last.start.theta;
            let d_rate = last.next.theta_dot - last.start.theta_dot;
            w.step
                - w.change * (d_theta.abs() + d_rate.abs())
                - w.time * (last.step_time - w.t0).abs()
                - w.torque_ankle * math::hypot(last.rms_torque[0], last.rms_torque[1])
        }
    };
    if r.is_finite() { r.max(0.0) } else { 0.0 }
}
