//! "Reset all", set apart at the playback bar's right end, with a
//! confirmation (it drops the policy and the kept runs).

use egui::{RichText, Ui};

use super::help;
use crate::app::record::UiOut;
use crate::app::state::Action;

/// The button and whether it waits for its confirmation.
#[derive(Debug, Default)]
pub struct ResetAllButton {
    confirming: bool,
}

impl ResetAllButton {
    /// Draws the button (or the question, in a row); a confirmed reset goes to `out`.
    pub fn ui(&mut self, ui: &mut Ui, out: &mut UiOut) {
        if self.confirming {
            // Right to left in the bar: "cancel", "yes", the question.
            if ui.button("cancel").clicked() {
                self.confirming = false;
            }
            let yes = ui.button(RichText::new("yes, reset all").strong());
            out.rec.rect("reset_all_yes", yes.rect);
            if yes.clicked() {
                out.send(Action::ResetAll);
                self.confirming = false;
            }
            ui.label(RichText::new("Reset everything?").small())
                .on_hover_text(help::RESET_ALL_CONFIRM);
        } else {
            let b = ui.button("⟲ reset all").on_hover_text(help::RESET_ALL);
            out.rec.rect("reset_all_button", b.rect);
            if b.clicked() {
                self.confirming = true;
            }
        }
    }
}
