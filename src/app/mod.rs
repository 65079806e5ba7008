//! The browser app: a teaching page on the thesis' walker.
//!
//! The logic is plain Rust and compiles natively (`cargo test` runs it):
//! [`state`] holds the [`state::AppState`] and the one [`state::Action`] enum,
//! [`lab`] applies actions and runs each frame, [`update`] says how each action
//! changes the state, [`walker`] plays the walker back, [`jobs`] fits and
//! learns in slices. Only the pictures and the browser glue are wasm32-only:
//! the [`shell`](crate::app) draws the [`panels`](crate::app) and
//! [`views`](crate::app), and `web` connects to the page. The app holds no
//! physics: every number comes from the core.

pub mod a11y;
pub mod describe;
pub mod frame_stats;
pub mod jobs;
pub mod lab;
pub mod layout;
pub mod lessons;
pub mod palette;
pub mod palette_lessons;
pub mod report;
pub mod shown;
pub mod startup;
pub mod state;
pub mod update;
pub mod walker;

pub mod panels;
pub mod record;
pub mod shell;
pub mod views;
#[cfg(target_arch = "wasm32")]
mod web;

#[cfg(target_arch = "wasm32")]
pub use web::App;
#[cfg(target_arch = "wasm32")]
pub use web::{
    lcl_command, lcl_status, lcl_worker_completed, lcl_worker_compute, lcl_worker_receive,
    lcl_worker_setup, lcl_worker_target, start,
};

/// The page title, also shown as the heading.
pub const TITLE: &str = "Limit Cycle Lab";
