//! # Limit Cycle Lab
//!
//! A reproduction of Feirstein (TU Delft, 2016), *Reinforcement Learning of
//! Potential Fields to achieve Limit-Cycle Walking*. This crate's core has no
//! UI, no clock and no threads, and is deterministic; see `ARCHITECTURE.md`.

// The core's layers, lowest first: a module imports only the layers listed in
// this list before its own (tests/architecture.rs checks it; ARCHITECTURE.md).
pub mod benchmark;
pub mod control;
pub mod gait;
pub mod integrate;
pub mod learn;
pub mod linalg;
pub mod math;
pub mod model;
pub mod sim;
pub mod synthesis;

#[cfg(feature = "app")]
pub mod app;
