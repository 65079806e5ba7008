//! # Limit Cycle Lab
//!
//! A reproduction of Feirstein (TU Delft, 2016), *Reinforcement Learning of
//! Potential Fields to achieve Limit-Cycle Walking*. This crate's core has no
//! UI, no clock and no threads, and is deterministic; see `ARCHITECTURE.md`.

pub mod analysis;
pub mod control;
pub mod integrate;
pub mod learn;
pub mod linalg;
pub mod math;
pub mod model;
pub mod sim;

#[cfg(all(feature = "app", target_arch = "wasm32"))]
pub mod app;
