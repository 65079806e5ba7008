//! Settings kept across reloads (eframe persistence, the browser's local
//! storage). A share link's query overrides them; a stored value that no longer
//! passes the panel's checks is ignored, so a stale entry cannot break the page.

use serde::{Deserialize, Serialize};

use super::{App, checks, learn_settings};
use crate::control::PolicyForm;
use crate::learn::PowerSettings;
use crate::model::SwmParams;

/// Storage key.
const KEY: &str = "limit-cycle-lab/settings/v1";

/// What is remembered.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Saved {
    /// Slope γ, rad.
    pub slope: f64,
    /// Foot mass m_f, kg.
    pub foot_mass: f64,
    /// Form for the next fit.
    pub param: PolicyForm,
    /// Push magnitude.
    pub push: f64,
    /// PoWER settings of the next learning run.
    pub power: PowerSettings,
    /// Exploration seed.
    pub seed: u64,
    /// Trials per learning run (absent in older stored settings).
    #[serde(default = "one")]
    pub trials: usize,
    /// "Learn fast, draw less".
    #[serde(default)]
    pub fast: bool,
}

fn one() -> usize {
    1
}

/// The stored settings, if any and readable.
pub fn load(storage: Option<&dyn eframe::Storage>) -> Option<Saved> {
    storage.and_then(|s| eframe::get_value::<Saved>(s, KEY))
}

/// Stores the settings.
pub fn store(storage: &mut dyn eframe::Storage, saved: &Saved) {
    eframe::set_value(storage, KEY, saved);
}

impl App {
    /// Applies stored settings that still pass the panel's checks.
    pub(super) fn restore(&mut self, saved: Saved) {
        let model_ok =
            checks::slope(saved.slope).is_ok() && checks::foot_mass(saved.foot_mass).is_ok();
        if model_ok {
            self.set_params(SwmParams::with_slope_and_foot_mass(
                saved.slope,
                saved.foot_mass,
            ));
        }
        if saved.push.is_finite() && saved.push.abs() < 1.0 {
            self.settings.push = saved.push;
        }
        self.settings.param = saved.param;
        if saved.power.validate().is_ok() && checks::variance(saved.power.variance_start).is_ok() {
            self.learn_settings.power = saved.power;
        }
        self.learn_settings.seed = saved.seed;
        self.learn_settings.trials = saved.trials.clamp(1, learn_settings::MAX_TRIALS);
        self.learn_settings.fast = saved.fast;
    }

    pub(super) fn saved(&self) -> Saved {
        let p = self.sim.params();
        Saved {
            slope: p.slope,
            foot_mass: p.foot_mass,
            param: self.settings.param,
            push: self.settings.push,
            power: self.learn_settings.power,
            seed: self.learn_settings.seed,
            trials: self.learn_settings.trials,
            fast: self.learn_settings.fast,
        }
    }
}
