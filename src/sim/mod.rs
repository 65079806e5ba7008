//! Simulation of single steps and walks of the SWM: stance phase by the
//! Dormand–Prince integrator, heel-strike detection, impact and leg swap, and
//! the fall conditions of docs/conventions.md.

mod controller;
mod energy_range;
mod options;
mod outcome;
mod stance;
mod step;
mod walk;

pub use controller::{Controller, Passive};
pub use options::StepOptions;
pub use outcome::{Fall, FallReason, HeelStrike, Sample, SimError, StepOutcome};
pub use step::step;
pub use walk::{
    DisturbanceKind, Push, UnknownDisturbance, Walk, WalkSpec, apply_disturbance,
    apply_disturbance_to, walk,
};
