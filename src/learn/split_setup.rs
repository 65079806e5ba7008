//! What a participant of a split PoWER run needs to build its copy of the
//! trials ([`crate::learn::split`]), as JSON: sent by the page to each web
//! worker. The policy travels as a policy file, whose round trip is lossless.

use serde::{Deserialize, Serialize};

use crate::control::Policy;
use crate::learn::PowerError;
use crate::learn::PowerSettings;
use crate::learn::split::SplitError;
use crate::learn::split_run::{SplitRun, new_trials};
use crate::model::{ModelError, Swm};
use crate::synthesis::policy_file::{PolicyFile, PolicyFileError};

/// Why a setup message builds no participant.
#[derive(Debug, thiserror::Error)]
pub enum SetupError {
    /// Not JSON of a setup (serde's message names the field).
    #[error("bad worker setup: {0}")]
    Syntax(#[source] serde_json::Error),
    /// The policy in the setup is not usable.
    #[error(transparent)]
    Policy(#[from] PolicyFileError),
    /// The policy file's model is out of range.
    #[error("model: {0}")]
    Model(#[from] ModelError),
    /// The learning settings make no run.
    #[error(transparent)]
    Power(#[from] PowerError),
    /// The index or the trials do not fit.
    #[error(transparent)]
    Split(#[from] SplitError),
}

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
    pub fn build(text: &str) -> Result<(Self, SplitRun), SetupError> {
        let setup: SplitSetup = serde_json::from_str(text).map_err(SetupError::Syntax)?;
        let policy = setup.policy.policy()?;
        let model = Swm::new(setup.policy.model)?;
        let trials = new_trials(model, &policy, setup.settings, setup.seed, setup.trials)?;
        let run = SplitRun::new(trials, setup.index, setup.count)?;
        Ok((setup, run))
    }
}
