//! The app's state and the one way to change it: [`AppState`] (what "reset
//! all" clears), [`Action`] (every request, from any source), the checks of
//! every setting ([`settings`], [`check`]), and the parsers that turn a
//! command, a link or stored settings into actions. Plain Rust: it compiles
//! and is tested natively.

mod action;
mod app_state;
mod check;
pub mod command;
pub mod keys;
mod learn_settings;
mod model_change;
pub mod persist;
mod resources;
mod runs;
pub mod settings;
pub mod share;
mod share_learn;
mod status;
mod table;
mod view;

pub use action::{Action, Effect, FilePurpose};
pub use app_state::{AppState, LearningState, Notes, PolicyState, Provenance};
pub use check::check;
pub use learn_settings::LearnSettings;
pub use model_change::{CHECK_STEPS, ModelChange, Verdict, check_policy};
pub use resources::{Preferences, Resources};
pub use runs::{MAX_RUNS, Run, Runs, label};
pub use share_learn::LearnPatch;
pub use status::{CycleStatus, Drawn, LessonStatus, Status, WalkerStatus};
pub use table::{Measured, Row, RowKey, TableRows};
pub use view::{PhaseLayers, Theme, WalkerView};

use crate::model::{Case, SwmParams};

/// The thesis case with exactly these parameters, else `Custom`.
pub fn case_of(p: &SwmParams) -> Case {
    Case::THESIS
        .into_iter()
        .find(|c| c.params().is_some_and(|q| q == *p))
        .unwrap_or(Case::Custom)
}
