//! The learning part of the share link: σ²_end, the reward set and weights,
//! batch, elite, iterations, horizon and trials (σ²_start and the seed are in
//! [`super::share`]). Every key is written, so a link reproduces the run
//! whatever the receiver has stored.

use super::learn_settings::LearnSettings;
use super::settings::{
    self, BATCH_MAX, HORIZON_MAX, ITERATIONS_MAX, MAX_TRIALS, VARIANCE_END_MIN, VARIANCE_RANGE,
};
use crate::learn::{RewardSet, RewardWeights};

/// Learning settings from the URL; applied in a fixed order by [`LearnPatch::apply`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LearnPatch {
    pub variance_end: Option<f64>,
    pub reward_set: Option<RewardSet>,
    /// R_step, R_Δ, R_t, R_τ,ank, R_τ,hip.
    pub weights: [Option<f64>; 5],
    pub batch: Option<usize>,
    pub elite: Option<usize>,
    pub iterations: Option<usize>,
    pub horizon: Option<usize>,
    pub trials: Option<usize>,
}

const WEIGHT_KEYS: [&str; 5] = ["r_step", "r_change", "r_time", "r_ankle", "r_hip"];

/// σ²_end: in the advanced field's range (it may lie far below the σ²
/// slider's range: σ²_end defaults to σ²_start × 1e-5); at most σ²_start is
/// checked in [`LearnPatch::apply`].
fn variance_end(x: f64) -> Result<f64, String> {
    let hi = *VARIANCE_RANGE.end();
    if x.is_finite() && (VARIANCE_END_MIN..=hi).contains(&x) {
        Ok(x)
    } else {
        Err(format!(
            "variance_end {x:e} must be in {VARIANCE_END_MIN:e}..={hi:e}"
        ))
    }
}

impl LearnPatch {
    /// Reads one `key=value`; `None` when the key is not a learning key.
    pub fn parse_pair(&mut self, k: &str, v: &str) -> Option<Result<(), String>> {
        let r = match k {
            "variance_end" => settings::number_text("variance_end", v, variance_end)
                .map(|x| self.variance_end = Some(x)),
            "reward" => match v {
                "listing" => Ok(RewardSet::Listing),
                "paper" => Ok(RewardSet::Paper),
                _ => Err(format!(
                    "reward {:?}: expected listing or paper",
                    settings::short(v)
                )),
            }
            .map(|set| self.reward_set = Some(set)),
            "batch" => settings::whole_text(k, v, 1, BATCH_MAX).map(|n| self.batch = Some(n)),
            "elite" => settings::whole_text(k, v, 1, BATCH_MAX).map(|n| self.elite = Some(n)),
            "iterations" => {
                settings::whole_text(k, v, 1, ITERATIONS_MAX).map(|n| self.iterations = Some(n))
            }
            "horizon" => settings::whole_text(k, v, 1, HORIZON_MAX).map(|n| self.horizon = Some(n)),
            "trials" => settings::whole_text(k, v, 1, MAX_TRIALS).map(|n| self.trials = Some(n)),
            _ => {
                let i = WEIGHT_KEYS.iter().position(|w| *w == k)?;
                v.trim()
                    .parse::<f64>()
                    .map_err(|_| format!("{k} {:?} is not a number", settings::short(v)))
                    .and_then(|x| settings::weight(k, x))
                    .map(|x| self.weights[i] = Some(x))
            }
        };
        Some(r)
    }

    /// `s` with the patch applied (after σ²_start), or why the combination
    /// is refused (e.g. elite > batch, σ²_end above σ²_start).
    pub fn patched(&self, s: &LearnSettings) -> Result<LearnSettings, String> {
        let mut n = *s;
        let p = &mut n.power;
        if let Some(set) = self.reward_set {
            p.episode.reward = RewardWeights::of(set);
        }
        let w = &mut p.episode.reward;
        let slots = [
            &mut w.step,
            &mut w.change,
            &mut w.time,
            &mut w.torque_ankle,
            &mut w.torque_hip,
        ];
        for (slot, v) in slots.into_iter().zip(self.weights) {
            if let Some(v) = v {
                *slot = v;
            }
        }
        if let Some(v) = self.variance_end {
            p.variance_end = v;
        }
        p.batch = self.batch.unwrap_or(p.batch);
        p.elite = self.elite.unwrap_or(p.elite);
        p.iterations = self.iterations.unwrap_or(p.iterations);
        p.episode.horizon = self.horizon.unwrap_or(p.episode.horizon);
        n.trials = self.trials.unwrap_or(n.trials);
        n.validate()
            .map_err(|e| format!("learning settings from the URL ignored: {e}"))?;
        Ok(n)
    }
}

/// The learning keys of a share link, starting with `&`.
pub fn query(s: &LearnSettings) -> String {
    let p = &s.power;
    let w = &p.episode.reward;
    let set = match w.set {
        RewardSet::Listing => "listing",
        RewardSet::Paper => "paper",
    };
    let weights = [w.step, w.change, w.time, w.torque_ankle, w.torque_hip];
    let mut out = format!("&variance_end={:e}&reward={set}", p.variance_end);
    for (k, v) in WEIGHT_KEYS.iter().zip(weights) {
        out.push_str(&format!("&{k}={v}"));
    }
    out.push_str(&format!(
        "&batch={}&elite={}&iterations={}&horizon={}&trials={}",
        p.batch, p.elite, p.iterations, p.episode.horizon, s.trials
    ));
    out
}
