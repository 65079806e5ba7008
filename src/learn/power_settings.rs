//! The settings of a PoWER run (thesis Section 5.1, listing D-3-1) and their limits.

use serde::{Deserialize, Serialize};

use crate::learn::episode::EpisodeSettings;

/// Settings that make no learning run.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PowerError {
    /// The elite does not fit in the batch, or one of them is 0.
    #[error("need 1 ≤ elite ({elite}) ≤ batch ({batch})")]
    Elite {
        /// Best episodes kept.
        elite: usize,
        /// Episodes per iteration.
        batch: usize,
    },
    /// An episode of no steps.
    #[error("horizon must be at least 1")]
    ZeroHorizon,
    /// A count beyond its limit ([`MAX_BATCH`], [`MAX_ITERATIONS`], [`MAX_HORIZON`]).
    #[error("{name} must be at most {max}, got {got}")]
    TooLarge {
        /// The setting.
        name: &'static str,
        /// Its limit.
        max: usize,
        /// Its value.
        got: usize,
    },
    /// A variance that is negative, NaN or infinite.
    #[error("{name} must be a finite non-negative number, got {value}")]
    Variance {
        /// The setting.
        name: &'static str,
        /// Its value.
        value: f64,
    },
}

/// Most episodes per batch [`PowerSettings::validate`] accepts (the thesis uses 100).
pub const MAX_BATCH: usize = 100_000;
/// Most iterations per run (the thesis uses 30).
pub const MAX_ITERATIONS: usize = 1_000_000;
/// Most steps per episode (the thesis uses 10).
pub const MAX_HORIZON: usize = 10_000;

/// Every setting of a learning run. Files refuse unknown keys.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PowerSettings {
    /// Perturbed episodes per iteration (100).
    pub batch: usize,
    /// Best episodes kept for the update (10).
    pub elite: usize,
    /// Iterations I.
    pub iterations: usize,
    /// σ² at iteration 0.
    pub variance_start: f64,
    /// σ² at iteration I.
    pub variance_end: f64,
    /// Episode length, start, reward and tolerances.
    pub episode: EpisodeSettings,
}

/// No `Default`: a run's settings are chosen for a purpose, so each purpose
/// has its named constructor ([`PowerSettings::paper`], [`PowerSettings::teaching`]).
impl PowerSettings {
    /// The paper's slope-modified settings (thesis Section 6, listing D-3):
    /// 100 perturbed episodes, the 10 best kept, 30 iterations, σ² from 1e-6
    /// to 1e-11, episodes of H = 10 steps. What `lcl reproduce` uses, to
    /// reproduce Table 1 (the sweep found this σ² makes the fitted
    /// slope-modified policies worse, RESULTS.md).
    pub fn paper() -> Self {
        Self {
            batch: 100,
            elite: 10,
            iterations: 30,
            variance_start: 1e-6,
            variance_end: 1e-11,
            episode: EpisodeSettings::default(),
        }
    }

    /// The page's and the examples' settings, chosen from `lcl sweep`
    /// (assets/sweep.json, RESULTS.md): the paper's but σ² from 1e-8 to
    /// 1e-13, which improves the fitted policy in all four case/form rows.
    pub fn teaching() -> Self {
        Self {
            variance_start: 1e-8,
            variance_end: 1e-13,
            ..Self::paper()
        }
    }

    /// σ² of iteration i (1-based), linear from start to end.
    pub fn variance(&self, i: usize) -> f64 {
        let f = (i as f64 / self.iterations.max(1) as f64).min(1.0);
        // Same line as σ²_s + (σ²_e − σ²_s)·f, written to hit both endpoints exactly.
        self.variance_start * (1.0 - f) + self.variance_end * f
    }

    /// Checks the settings, naming the bad one.
    pub fn validate(&self) -> Result<(), PowerError> {
        if self.batch == 0 || self.elite == 0 || self.elite > self.batch {
            return Err(PowerError::Elite {
                elite: self.elite,
                batch: self.batch,
            });
        }
        if self.episode.horizon == 0 {
            return Err(PowerError::ZeroHorizon);
        }
        for (name, got, max) in [
            ("batch", self.batch, MAX_BATCH),
            ("iterations", self.iterations, MAX_ITERATIONS),
            ("horizon", self.episode.horizon, MAX_HORIZON),
        ] {
            if got > max {
                return Err(PowerError::TooLarge { name, max, got });
            }
        }
        for (name, value) in [
            ("variance_start", self.variance_start),
            ("variance_end", self.variance_end),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(PowerError::Variance { name, value });
            }
        }
        Ok(())
    }
}
