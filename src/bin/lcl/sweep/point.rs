//! One point of `lcl sweep`: seeded trials at one case, form, reward set and
//! σ²_start; one trial is a unit, and the point's row is the means over them.

use indicatif::ProgressBar;
use limit_cycle_lab::benchmark::limit_cycle_from_x0;
use limit_cycle_lab::control::{Policy, PolicyForm};
use limit_cycle_lab::learn::reward::{RewardSet, RewardWeights};
use limit_cycle_lab::learn::{EpisodeSettings, PowerSettings, rollout};
use limit_cycle_lab::model::{Case, Swm};
use limit_cycle_lab::sim::StepOptions;
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};

use crate::trials::{Select, run_trial};

/// One trial of a point: its unit's result.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrialResult {
    /// Noise-free return J0 of the fitted policy.
    pub initial_return: f64,
    /// After the last iteration.
    pub final_return: f64,
    /// The best (J0 included).
    pub best_return: f64,
    /// The best of the updated policies (iterations 1…I).
    pub best_updated_return: f64,
    /// Actuator work per step of the best policy, J.
    pub work_per_step: f64,
    /// The best updated policy reaches a stable period-one cycle from x0.
    pub limit_cycle: bool,
}

/// σ²_start values of the sweep; σ²_end = σ²_start × 1e-5 (computed as σ²_start / 1e5,
/// which gives the round values 1e-10 … 1e-15).
pub const VARIANCES: [f64; 6] = [1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10];
/// The cases, forms and reward sets of the sweep.
const CASES: [Case; 2] = [Case::SlopeModified, Case::MassModified];
const FORMS: [PolicyForm; 2] = [PolicyForm::Unconstrained, PolicyForm::Pf];
const REWARDS: [RewardSet; 2] = [RewardSet::Listing, RewardSet::Paper];

/// Where in the sweep.
pub struct Point {
    pub case: Case,
    pub param: PolicyForm,
    pub reward: RewardSet,
    pub variance_start: f64,
}

/// The sweep's points in order: case, form, reward set, σ²_start.
pub fn points() -> Vec<Point> {
    let mut v = Vec::new();
    for case in CASES {
        for param in FORMS {
            for reward in REWARDS {
                for variance_start in VARIANCES {
                    v.push(Point {
                        case,
                        param,
                        reward,
                        variance_start,
                    });
                }
            }
        }
    }
    v
}

impl Point {
    /// The fitted policy this point learns from: (case, form).
    pub fn key(&self) -> (&'static str, &'static str) {
        (self.case.as_str(), self.param.as_str())
    }

    /// The point's PoWER settings.
    fn settings(&self, iterations: usize) -> PowerSettings {
        let vs = self.variance_start;
        PowerSettings {
            iterations,
            variance_start: vs,
            variance_end: vs / 1e5,
            episode: EpisodeSettings {
                reward: RewardWeights::of(self.reward),
                ..EpisodeSettings::default()
            },
            ..PowerSettings::paper()
        }
    }

    /// Trial `seed` of the point from `initial`: its unit result.
    pub fn unit(
        &self,
        model: &Swm,
        initial: &Policy,
        seed: u64,
        iterations: usize,
        bar: &ProgressBar,
    ) -> Result<TrialResult, String> {
        let settings = self.settings(iterations);
        let t = run_trial(model, initial, &settings, seed, bar)?;
        let work = rollout(model, &t.best_policy, &settings.episode).work_per_step;
        let (updated, updated_return, _) = Select::Updated.pick(&t);
        let options = StepOptions::thesis_with_retry();
        let cycle = limit_cycle_from_x0(model, updated, 10, &options)
            .map_err(|e| e.to_string())?
            .is_some();
        Ok(TrialResult {
            initial_return: t.returns.first().copied().unwrap_or(0.0),
            final_return: *t.returns.last().unwrap_or(&0.0),
            best_return: t.best_return,
            best_updated_return: updated_return,
            work_per_step: work,
            limit_cycle: cycle,
        })
    }

    /// The most a return of this point can be: R_step per step of an episode.
    pub fn max_return(&self) -> f64 {
        let episode = self.settings(0).episode;
        episode.horizon as f64 * episode.reward.step.max(0.0)
    }

    /// The point's row: means over its trials' units, in trial order.
    pub fn summary(&self, units: &[&TrialResult]) -> Value {
        let n = units.len().max(1) as f64;
        let mean = |f: fn(&TrialResult) -> f64| units.iter().map(|u| f(u)).sum::<f64>() / n;
        let vs = self.variance_start;
        let cycles = units.iter().filter(|u| u.limit_cycle).count();
        json!({
            "case": self.case.as_str(), "param": self.param.as_str(), "reward": self.reward,
            "variance_start": vs, "variance_end": vs / 1e5,
            "initial_return": units.first().map_or(0.0, |u| u.initial_return),
            "mean_final_return": mean(|u| u.final_return),
            "mean_best_return": mean(|u| u.best_return),
            "mean_work_per_step": mean(|u| u.work_per_step),
            "mean_best_updated_return": mean(|u| u.best_updated_return), "limit_cycles": cycles,
        })
    }
}
