//! What a participant of a split PoWER run needs to build its copy of the
//! trials ([`crate::learn::split`]), as JSON: sent by the page to each web
//! worker. The policy travels as a policy file, whose round trip is lossless.

use serde::{Deserialize, Serialize};

use crate::control::Policy;
use crate::learn::PowerSettings;
use crate::learn::split::{SplitRun, new_trials};
use crate::model::Swm;
use crate::synthesis::policy_file::PolicyFile;

/// A participant's setup.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SplitSetup {
    /// Which run this is (messages of older runs are ignored).
    pub generation: u32,
    /// This participant's index.
    pub index: usize,
    /// Participants computing shares.
    pub count: usize,
    /// The initial policy and the model it learns on (`model`).
    pub policy: PolicyFile,
    /// Learning settings.
    pub settings: PowerSettings,
    /// Trial t uses seed + t.
    pub seed: u64,
    /// Trials.
    pub trials: usize,
}

/// What a run starts from, the same for every participant.
#[derive(Clone, Copy, Debug)]
pub struct RunStart<'a> {
    /// The model the run learns on.
    pub model: &'a Swm,
    /// The initial policy.
    pub initial: &'a Policy,
    /// Learning settings.
    pub settings: PowerSettings,
    /// Trial t uses seed + t.
    pub seed: u64,
    /// Trials.
    pub trials: usize,
}

impl SplitSetup {
    /// The setup of participant `index` of `count` for run `generation`.
    pub fn new(generation: u32, index: usize, count: usize, start: &RunStart<'_>) -> Self {
        Self {
            generation,
            index,
            count,
            policy: PolicyFile::new(start.initial, *start.model.params(), serde_json::Map::new()),
            settings: start.settings,
            seed: start.seed,
            trials: start.trials,
        }
    }

    /// JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }

    /// Parses a setup and builds the participant; errors name what is wrong.
    pub fn build(text: &str) -> Result<(Self, SplitRun), String> {
        let setup: SplitSetup =
            serde_json::from_str(text).map_err(|e| format!("bad worker setup: {e}"))?;
        let policy = setup.policy.policy()?;
        let model = Swm::new(setup.policy.model).map_err(|e| format!("model: {e}"))?;
        let trials = new_trials(model, &policy, setup.settings, setup.seed, setup.trials)?;
        let run = SplitRun::new(trials, setup.index, setup.count)?;
        Ok((setup, run))
    }
}
