//! One point of `lcl sweep`: seeded trials at one case, form, reward set and
//! σ²_start, summarised as means over the trials.

use indicatif::ProgressBar;
use limit_cycle_lab::control::{Policy, PolicyForm};
use limit_cycle_lab::learn::reward::{RewardSet, RewardWeights};
use limit_cycle_lab::learn::{EpisodeSettings, PowerSettings, rollout};
use limit_cycle_lab::model::{Case, Swm};
use serde_json::{Value, json};

use crate::trials::run_trials;

/// Where in the sweep.
pub struct Point {
    pub case: Case,
    pub param: PolicyForm,
    pub reward: RewardSet,
    pub variance_start: f64,
}

impl Point {
    /// Runs the point's trials (seeds 0..trials, `iterations` each) from
    /// `initial` and returns its JSON row.
    pub fn run(
        &self,
        model: &Swm,
        initial: &Policy,
        (trials, iterations): (usize, usize),
        bar: &ProgressBar,
    ) -> Result<Value, String> {
        let vs = self.variance_start;
        let settings = PowerSettings {
            iterations,
            variance_start: vs,
            variance_end: vs / 1e5,
            episode: EpisodeSettings {
                reward: RewardWeights::of(self.reward),
                ..EpisodeSettings::default()
            },
            ..PowerSettings::default()
        };
        let trials = run_trials(model, initial, &settings, 0, trials, bar)?;
        let n = trials.len() as f64;
        let mean = |f: &dyn Fn(&crate::trials::Trial) -> f64| trials.iter().map(f).sum::<f64>() / n;
        let final_mean = mean(&|t| *t.returns.last().unwrap_or(&0.0));
        let best_mean = mean(&|t| t.best_return);
        let work = mean(&|t| rollout(model, &t.best_policy, &settings.episode).work_per_step);
        let initial_return = trials.first().map_or(0.0, |t| t.returns[0]);
        Ok(json!({
            "case": self.case.as_str(), "param": self.param.as_str(), "reward": self.reward,
            "variance_start": vs, "variance_end": vs / 1e5,
            "initial_return": initial_return, "mean_final_return": final_mean,
            "mean_best_return": best_mean, "mean_work_per_step": work,
        }))
    }
}
