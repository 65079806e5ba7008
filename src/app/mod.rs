//! The browser app (eframe/egui, wasm32 only).
//!
//! For now a placeholder page: a title, a note that the full app is under
//! construction, and the result of one passive step of the core computed at
//! startup, to show that the core runs in the page. The web entry point
//! (canvas lookup, panic hook, exported functions) is in [`web`].

mod web;

pub use web::{lcl_status, start};

use crate::control::Passive;
use crate::model::{State, Swm};
use crate::sim::{self, StepOptions, StepOutcome};

/// The page title, also shown as the heading.
pub const TITLE: &str = "Limit Cycle Lab";

/// The placeholder app.
pub struct App {
    /// One line describing the passive step from the thesis' x0.
    core_check: String,
}

impl App {
    /// Called once by eframe before the first frame.
    pub fn new(_cc: &eframe::CreationContext<'_>) -> Self {
        Self {
            core_check: core_check(),
        }
    }

    /// The text of the core check line (for tests).
    pub fn core_check_text(&self) -> &str {
        &self.core_check
    }
}

/// Simulates one passive step of the reference model from the thesis' start
/// state and describes the result in one line.
pub fn core_check() -> String {
    let outcome = sim::step(
        &Swm::reference(),
        &Passive,
        State::THESIS_X0,
        &StepOptions::default(),
    );
    describe(&outcome)
}

fn describe(outcome: &Result<StepOutcome, sim::SimError>) -> String {
    match outcome {
        Ok(StepOutcome::HeelStrike(hs)) => format!(
            "step time {:.4} s, energy {:.4} J",
            hs.step_time, hs.energy_start
        ),
        Ok(StepOutcome::Fall(fall)) => format!(
            "fell after {:.4} s ({}), energy {:.4} J",
            fall.time,
            fall.reason.as_str(),
            fall.energy_start
        ),
        Err(err) => format!("the core step failed: {err}"),
    }
}

impl eframe::App for App {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        egui::CentralPanel::default().show(ui, |ui| {
            ui.heading(TITLE);
            ui.label("The full app is under construction.");
            ui.add_space(8.0);
            ui.label("Core check, one passive step from the thesis' x0:");
            ui.monospace(&self.core_check);
        });
    }

    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut *self)
    }
}
