//! How each action changes the state, one concern per file: the model, the
//! fit, learning, a run's record, resets and files. `Lab::apply` dispatches
//! every [`Action`](crate::app::state::Action) to one of these functions;
//! [`schedule`] advances the jobs a frame.

pub mod files;
pub mod fit;
pub mod learning;
pub mod lessons;
pub mod model;
pub mod resets;
pub mod runs;
pub mod schedule;
