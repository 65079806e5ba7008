//! One episode: H steps of the walker under a policy, scored step by step
//! (Algorithm 1 of the thesis). A fall earns 0 and ends the episode.

use serde::{Deserialize, Serialize};

use crate::control::Policy;

use crate::integrate::Tolerances;
use crate::learn::reward::{RewardWeights, StepFacts, step_reward};
use crate::model::{State, Swm};
use crate::sim::{Controller, StepOptions, StepOutcome, step};

/// How an episode is run and scored.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EpisodeSettings {
    /// Horizon H in steps.
    pub horizon: usize,
    /// Start state (the thesis' x0).
    pub start: State,
    /// Reward.
    pub reward: RewardWeights,
    /// Integrator tolerances.
    pub tolerances: Tolerances,
}

impl Default for EpisodeSettings {
    fn default() -> Self {
        Self {
            horizon: 10,
            start: State::THESIS_X0,
            reward: RewardWeights::LISTING,
            tolerances: Tolerances::THESIS,
        }
    }
}

/// The result of one episode.
#[derive(Clone, Debug, PartialEq)]
pub struct Episode {
    /// Return J = Σ R_h ≥ 0.
    pub ret: f64,
    /// Reward of each completed step.
    pub rewards: Vec<f64>,
    /// Whether the walker fell before H steps.
    pub fell: bool,
    /// Mean actuator work per completed step, J.
    pub work_per_step: f64,
}

/// Runs one episode of `controller` on `model`.
pub fn rollout<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    settings: &EpisodeSettings,
) -> Episode {
    let options = StepOptions {
        track_energy: false,
        ..StepOptions::with_tolerances(settings.tolerances)
    };
    let mut facts: Vec<StepFacts> = Vec::with_capacity(settings.horizon);
    let mut rewards = Vec::with_capacity(settings.horizon);
    let mut state = settings.start;
    let mut work = 0.0;
    let mut fell = false;
    for _ in 0..settings.horizon {
        match step(model, controller, state, &options) {
            Ok(StepOutcome::HeelStrike(hs)) => {
                facts.push(StepFacts {
                    start: hs.start,
                    next: hs.next,
                    step_time: hs.step_time,
                    rms_torque: hs.rms_torque(),
                });
                rewards.push(step_reward(&settings.reward, settings.start, &facts));
                work += hs.work;
                state = hs.next;
            }
            _ => {
                fell = true;
                break;
            }
        }
    }
    let n = facts.len().max(1) as f64;
    Episode {
        // From +0.0: `f64::sum` starts at −0.0, which an episode that falls
        // on its first step would report as a return of −0.
        ret: rewards.iter().fold(0.0, |s, r| s + r),
        rewards,
        fell,
        work_per_step: work / n,
    }
}

/// The return of one perturbed episode: `policy`'s basis with `weights`
/// (0 if the weights do not fit the basis).
pub fn episode_return(
    model: &Swm,
    policy: &Policy,
    settings: &EpisodeSettings,
    weights: Vec<f64>,
) -> f64 {
    match policy.with_weights(weights) {
        Ok(p) => rollout(model, &p, settings).ret,
        Err(_) => 0.0,
    }
}
