//! The side panel and its sections: controls, learning settings, files,
//! analysis, share link, "reset all" and diagnostics. Each section reads the
//! lab and sends [`Action`]s; the few that keep state of their own (the
//! "reset all" confirmation) are structs with a `ui` method.

mod analysis;
mod bars;
mod basin;
mod controls;
mod diagnostics;
mod files;
mod gait;
mod help;
mod learn_settings;
mod lesson;
mod lesson_controls;
mod lesson_question;
mod lesson_teacher;
mod model;
mod model_change;
mod overlays;
mod reset_all;
mod run_figures;
mod share;
mod swipe_slider;
mod table;

use crate::app::lab::Lab;
use crate::app::record::UiOut;
use crate::app::shown::Shown;
use crate::app::state::Drawn;

pub use bars::{TopBar, playback_bar_ui};
pub use lesson::lesson_ui;
pub use overlays::{keys_ui, teacher_notes_ui};
pub use reset_all::ResetAllButton;
pub use run_figures::LearnFigures;

/// The lab's controls: every section of the dashboard, scrolled, with the
/// speed slider `with_speed` and the run's figures as `shown`; the requests
/// go to `out`.
pub fn side_panel_ui(
    ui: &mut egui::Ui,
    lab: &Lab,
    with_speed: bool,
    shown: &mut Shown<LearnFigures>,
    drawn: &Drawn,
    out: &mut UiOut,
) {
    out.rec.rect("controls", ui.max_rect());
    egui::ScrollArea::vertical()
        .auto_shrink([false, false])
        .show(ui, |ui| {
            // Only what the scroll area shows counts as on screen.
            out.rec.set_clip(ui.clip_rect());
            sections_ui(ui, lab, with_speed, shown, drawn, out);
        });
}

fn sections_ui(
    ui: &mut egui::Ui,
    lab: &Lab,
    with_speed: bool,
    shown: &mut Shown<LearnFigures>,
    drawn: &Drawn,
    out: &mut UiOut,
) {
    // The controls' captions need no text selection (egui's per-label
    // selection state is a tenth of their cost); the sections below keep it.
    ui.scope(|ui| {
        ui.style_mut().interaction.selectable_labels = false;
        controls::controls_ui(ui, lab, with_speed, shown, out);
        learn_settings::learn_settings_ui(ui, &lab.state.learning.settings, out);
    });
    ui.separator();
    files::files_section_ui(ui, lab, out);
    ui.separator();
    analysis::analysis_sections_ui(ui, lab, out);
    ui.separator();
    share::share_ui(ui, lab.state.notes.share_link.as_deref(), out);
    ui.separator();
    diagnostics::diagnostics_ui(ui, lab, drawn, out);
}

/// The notice about ignored link settings, as a strip; "dismiss" closes it.
pub fn notice_strip_ui(ui: &mut egui::Ui, lab: &Lab, out: &mut UiOut) {
    if let Some(notice) = &lab.state.notes.notice {
        share::notice_ui(ui, notice, out);
    }
}
