//! The app's tests, natively, in one harness (one binary to build and
//! link): the logic (actions, checks, parsers, lessons, jobs, the walker),
//! and the real UI through egui_kittest. `cargo test --test app` runs them;
//! every file of this folder is a module here (`tests/architecture.rs`
//! checks it), so a new file cannot be left out.
#![cfg(all(feature = "app", not(target_arch = "wasm32")))]

#[path = "../common/mod.rs"]
mod common;

mod a11y;
mod controllers;
mod cycle_slices;
mod describe;
mod fit_worker;
mod frame_budget;
mod fuzz;
mod layout;
mod lesson_claims;
mod lessons;
mod lessons_ui;
mod logic;
mod overlay_slices;
mod page;
mod palette;
mod still;
mod theme;
mod ui;
mod walker;
