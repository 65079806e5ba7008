//! # Limit Cycle Lab
//!
//! A reproduction of Feirstein (TU Delft, 2016), *Reinforcement Learning of
//! Potential Fields to achieve Limit-Cycle Walking*: the Simplest Walking
//! Model (Section 4.1, Appendix B), its limit cycles, RBF impedance policies
//! in the unconstrained and the potential-field form (Section 2), their
//! least-squares fit (Section 4.2, Appendix C) and PoWER (Section 3). The
//! core has no UI, no clock and no threads, and is deterministic: the same
//! input gives the same bits natively and on wasm32. See `ARCHITECTURE.md`.
//!
//! ## Quick start
//!
//! ```
//! use limit_cycle_lab::prelude::*;
//!
//! // The passive walker on the thesis' reference slope, γ = 0.004 rad, from
//! // its start state x0, at the thesis' tolerances (Section 5.1).
//! let model = Swm::reference();
//! let options = StepOptions::default();
//! let w = walk(&model, &Passive, WalkSpec::new(State::THESIS_X0, 10), &options)?;
//! assert!(w.walked() && w.steps.len() == 10);
//!
//! // It walks into the period-one gait, a stable limit cycle: all |λ| < 1.
//! let near = w.final_state().unwrap_or(State::THESIS_X0);
//! let gait = find_fixed_point(&model, &Passive, near, &options)?;
//! assert!(gait.stable(), "spectral radius {}", gait.spectral_radius);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! `examples/` go further: `passive_gait` (the fixed point and its
//! eigenvalues), `fit_and_walk` (a fitted potential field walks on flat
//! ground) and `learn` (a seeded PoWER run).
#![warn(missing_docs)]

// The core's layers, lowest first: a module imports only the layers listed in
// this list before its own (tests/architecture.rs checks it; ARCHITECTURE.md):
// job, math, linalg, model, integrate, sim, gait, control, synthesis,
// benchmark, learn, prelude.
pub mod benchmark;
pub mod control;
pub mod gait;
pub mod integrate;
pub mod job;
pub mod learn;
pub mod linalg;
pub mod math;
pub mod model;
pub mod prelude;
pub mod sim;
pub mod synthesis;

#[cfg(feature = "app")]
#[allow(missing_docs)]
pub mod app;
