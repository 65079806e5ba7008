//! Settings kept across reloads (the browser's local storage). Restoring them
//! goes through the same actions and checks as the panel, so a stale or
//! tampered entry is ignored value by value and cannot break the page; a
//! share link's query is applied after them and overrides them.

use serde::{Deserialize, Serialize};

use super::action::Action;
use super::app_state::AppState;
use super::learn_settings::LearnSettings;
use super::resources::Preferences;
use super::view::Theme;
use crate::control::PolicyForm;
use crate::learn::PowerSettings;
use crate::sim::DisturbanceKind;

/// Storage key of the settings.
pub const KEY: &str = "limit-cycle-lab/settings/v1";
/// Storage key of the lessons' progress (mode, open lesson, tasks done).
pub const LESSONS_KEY: &str = "limit-cycle-lab/lessons/v1";
/// Storage key of the student's preferences (the theme).
pub const PREFS_KEY: &str = "limit-cycle-lab/prefs/v1";

/// The preferences remembered: the theme a student chose (or had on a first
/// visit, from the browser). Reduced motion is not stored: the browser says
/// it on every visit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct SavedPrefs {
    /// Dark or light.
    pub theme: Theme,
}

impl SavedPrefs {
    /// The preferences of `prefs` worth keeping.
    pub fn of(prefs: &Preferences) -> Self {
        Self { theme: prefs.theme }
    }

    /// The actions that restore them.
    pub fn actions(&self) -> Vec<Action> {
        vec![Action::SetTheme(self.theme)]
    }
}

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
    /// Which velocity a push scales (absent in older stored settings: θ̇).
    #[serde(default)]
    pub push_kind: DisturbanceKind,
    /// The virtual-gravity slope γ_v, rad.
    #[serde(default = "virtual_slope_default")]
    pub virtual_slope: f64,
}

fn one() -> usize {
    1
}

fn virtual_slope_default() -> f64 {
    super::settings::VIRTUAL_SLOPE_DEFAULT
}

impl Saved {
    /// The settings of `s` worth keeping.
    pub fn of(s: &AppState) -> Self {
        let p = s.walker.params();
        let l = &s.learning.settings;
        Self {
            slope: p.slope,
            foot_mass: p.foot_mass,
            param: s.policy.form,
            push: s.push,
            power: l.power,
            seed: l.seed,
            trials: l.trials,
            fast: l.fast,
            push_kind: s.push_kind,
            virtual_slope: s.virtual_slope,
        }
    }

    /// The actions that restore these settings; each is checked when applied.
    pub fn actions(&self) -> Vec<Action> {
        let learn = LearnSettings {
            power: self.power,
            seed: self.seed,
            trials: self.trials,
            fast: self.fast,
        };
        vec![
            Action::SetModel {
                slope: Some(self.slope),
                foot_mass: Some(self.foot_mass),
            },
            Action::SetPush(self.push),
            Action::SetPushKind(self.push_kind),
            Action::SetVirtualSlope(self.virtual_slope),
            Action::SetForm(self.param),
            Action::SetLearnSettings(learn),
        ]
    }
}
