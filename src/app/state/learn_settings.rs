//! The settings of the next learning run (thesis Section 3, PoWER): the
//! exploration variance schedule, batch, elite, iterations, horizon, trials,
//! seed and reward weights, and their checks.

use super::settings::{
    self, BATCH_MAX, DEFAULT_SEED, HORIZON_MAX, ITERATIONS_MAX, MAX_TRIALS, SEED_MAX,
    VARIANCE_DROP, VARIANCE_END_MIN,
};
use crate::learn::PowerSettings;

/// What the next learning run uses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LearnSettings {
    /// PoWER settings (σ² schedule, batch, elite, episode).
    pub power: PowerSettings,
    /// Seed of the exploration noise (trial t uses seed + t).
    pub seed: u64,
    /// Seeded trials run side by side (mean ± std band).
    pub trials: usize,
    /// "Learn fast, draw less": most of each frame goes to rollouts.
    pub fast: bool,
}

impl Default for LearnSettings {
    fn default() -> Self {
        let mut s = Self {
            power: PowerSettings::teaching(),
            seed: DEFAULT_SEED,
            trials: 1,
            fast: false,
        };
        s.set_variance(s.power.variance_start);
        s
    }
}

impl LearnSettings {
    /// σ²_start.
    pub fn variance(&self) -> f64 {
        self.power.variance_start
    }

    /// Sets σ²_start and σ²_end = σ²_start / [`VARIANCE_DROP`].
    pub fn set_variance(&mut self, v: f64) {
        self.power.variance_start = v;
        self.power.variance_end = v / VARIANCE_DROP;
    }

    /// Checks every setting against its range (one place: the panel, the URL,
    /// stored settings and commands all arrive here), and PoWER's own rules.
    pub fn validate(&self) -> Result<(), String> {
        let p = &self.power;
        settings::variance(p.variance_start)?;
        let hi = p.variance_start.max(VARIANCE_END_MIN);
        if !(p.variance_end.is_finite() && (VARIANCE_END_MIN..=hi).contains(&p.variance_end)) {
            return Err(format!(
                "variance_end {} must be in {}…{} (σ² falls over a run, from variance {})",
                settings::readable(p.variance_end),
                settings::readable(VARIANCE_END_MIN),
                settings::readable(hi),
                settings::readable(p.variance_start)
            ));
        }
        settings::whole("batch", p.batch, 1, BATCH_MAX)?;
        settings::whole("elite", p.elite, 1, p.batch)?;
        settings::whole("iterations", p.iterations, 1, ITERATIONS_MAX)?;
        settings::whole("horizon", p.episode.horizon, 1, HORIZON_MAX)?;
        settings::whole("trials", self.trials, 1, MAX_TRIALS)?;
        if self.seed > SEED_MAX {
            return Err(format!(
                "seed {} is not a whole number in 0..={SEED_MAX}",
                self.seed
            ));
        }
        let w = &p.episode.reward;
        for (name, v) in [
            ("r_step", w.step),
            ("r_change", w.change),
            ("r_time", w.time),
            ("r_ankle", w.torque_ankle),
            ("r_hip", w.torque_hip),
        ] {
            settings::weight(name, v)?;
        }
        p.validate().map_err(|e| e.to_string())
    }
}
