//! "Reset all", set apart at the panel's end, with a confirmation (it drops
//! the policy and the kept runs).

use egui::{RichText, Ui};

use super::help;
use crate::app::state::Action;

/// The button and whether it waits for its confirmation.
#[derive(Debug, Default)]
pub struct ResetAllButton {
    confirming: bool,
}

impl ResetAllButton {
    /// Draws the button (or the question); a confirmed reset goes to `actions`.
    pub fn ui(&mut self, ui: &mut Ui, actions: &mut Vec<Action>) {
        ui.separator();
        if self.confirming {
            ui.label(RichText::new(help::RESET_ALL_CONFIRM).small());
            ui.horizontal(|ui| {
                if ui.button("yes, reset all").clicked() {
                    actions.push(Action::ResetAll);
                    self.confirming = false;
                }
                if ui.button("cancel").clicked() {
                    self.confirming = false;
                }
            });
        } else if ui
            .button("reset all")
            .on_hover_text(help::RESET_ALL)
            .clicked()
        {
            self.confirming = true;
        }
    }
}
