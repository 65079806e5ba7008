//! The side panel and its sections: controls, learning settings, files,
//! analysis, share link, "reset all" and diagnostics. Each section reads the
//! lab and sends [`Action`]s; the few that keep state of their own (the
//! "reset all" confirmation) are structs with a `ui` method.

mod analysis;
mod basin;
mod controls;
mod diagnostics;
mod files;
mod gait;
mod help;
mod learn_settings;
mod model;
mod model_change;
mod reset_all;
mod share;
mod table;

use crate::app::lab::Lab;
use crate::app::report::{drawn_line, learning_line};
use crate::app::state::Action;
use crate::app::web::status::record_rect;

/// Width of the side panel, px.
const SIDE_WIDTH: f32 = 300.0;

/// A panel frame without its fill. The canvas is cleared to the panel colour
/// (`App::clear_color`), so a filled panel would paint a second full-size
/// layer every frame: on software rendering (no GPU) a large share of the frame.
pub fn unfilled(frame: egui::Frame) -> egui::Frame {
    frame.fill(egui::Color32::TRANSPARENT)
}

/// The notice bar and the left side panel.
#[derive(Debug, Default)]
pub struct SidePanel {
    reset_all: reset_all::ResetAllButton,
}

impl SidePanel {
    /// Draws the notice bar (if there is a notice) and the side panel; the
    /// requests go to `actions`.
    pub fn ui(&mut self, ui: &mut egui::Ui, lab: &Lab, actions: &mut Vec<Action>) {
        if let Some(notice) = &lab.state.notes.notice {
            egui::Panel::top("notice")
                .frame(unfilled(egui::Frame::side_top_panel(ui.style())))
                .show(ui, |ui| share::notice_ui(ui, notice, actions));
        }
        let controls = egui::Panel::left("controls")
            .frame(unfilled(egui::Frame::side_top_panel(ui.style())))
            .resizable(false)
            .exact_size(SIDE_WIDTH)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.sections_ui(ui, lab, actions));
            });
        record_rect("controls", controls.response.rect);
    }

    fn sections_ui(&mut self, ui: &mut egui::Ui, lab: &Lab, actions: &mut Vec<Action>) {
        controls::controls_ui(ui, lab, actions);
        learn_settings::learn_settings_ui(ui, &lab.state.learning.settings, actions);
        ui.separator();
        files::files_section_ui(ui, lab, actions);
        ui.separator();
        analysis::analysis_sections_ui(ui, lab, actions);
        ui.separator();
        share::share_ui(ui, lab.state.notes.share_link.as_deref(), actions);
        self.reset_all.ui(ui, actions);
        ui.separator();
        diagnostics::diagnostics_ui(
            ui,
            &lab.res.frames,
            &drawn_line(&lab.res.drawn),
            &learning_line(lab),
        );
    }
}
