//! Policy search: PoWER (Kober & Peters 2011) as in the thesis' Section 3 and
//! listing D-3, over the weights of an RBF impedance policy, with the episode
//! reward of `Policy_Eval.m` (docs/conventions.md "Learning").

pub mod curve_file;
pub mod episode;
pub mod noise;
pub mod power;
pub mod power_settings;
pub mod power_update;
pub mod reward;
pub mod split;
pub mod split_run;
pub mod split_setup;
pub mod trials;

pub use curve_file::{CurveFile, CurveFileError, CurveProblem, TrialCurve};
pub use episode::{Episode, EpisodeSettings, rollout};
pub use power::{AdoptError, IterReport, Power};
pub use power_settings::{PowerError, PowerSettings};
pub use reward::{RewardSet, RewardWeights};
