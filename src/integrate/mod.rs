//! An adaptive Dormand–Prince 5(4) integrator with dense output and event
//! location, written for this project.
//!
//! Why not a crate: the ODE crates we checked either locate events only to the
//! step grid or with a few fixed bisections (too coarse for a heel strike that
//! sets the next step's state), or pull in dependencies that do not build
//! cleanly for wasm32. Ours follows MATLAB's `ode45` step-size control, because
//! the thesis' results come from `ode45`, and locates events with the Illinois
//! method on the 4th-order dense output of Hairer, Nørsett & Wanner.

pub mod crossing;
mod dense;
mod dopri5;
pub mod events;
mod tableau;
mod tolerances;

pub use dense::DenseStep;
pub use dopri5::{IntegrationError, Outcome, Stats, integrate};
pub use tolerances::Tolerances;
