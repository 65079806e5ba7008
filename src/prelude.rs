//! What a typical program needs, in one import: `use limit_cycle_lab::prelude::*;`.
//!
//! The model and its cases, one step and a walk, the gait's fixed point,
//! the two policy forms, the fit of Section 4.2 and PoWER (Section 3).

pub use crate::control::{Policy, PolicyForm};
pub use crate::gait::{FixedPoint, find_fixed_point, passive_gait, robustness};
pub use crate::integrate::Tolerances;
pub use crate::learn::{IterReport, Power, PowerSettings};
pub use crate::model::{Case, State, Swm, SwmParams};
pub use crate::sim::{
    Controller, Passive, Push, StepOptions, StepOutcome, Walk, WalkSpec, step, walk,
};
pub use crate::synthesis::policy_file::PolicyFile;
pub use crate::synthesis::{FitReport, FitSettings, TrainingData, fit_policy};
