//! The side panel (controls, learning settings, files, analysis, share,
//! diagnostics) and the bottom panel of plots. They read the app's state and
//! return what the user asked for; the app applies it.

use super::controls::{Action, PanelView};
use super::files_panel::FileAction;
use super::learn_job::LearnJob;
use super::{
    App, analysis_sections, controls, files_panel, frame_stats, learn_settings, model_change,
    model_controls, phase_plot, plots, runs, share, status,
};

/// A panel frame without its fill. The canvas is cleared to the panel colour
/// (`App::clear_color`), so a filled panel would paint a second full-size
/// layer every frame: on software rendering (no GPU) a large share of the frame.
pub(super) fn unfilled(frame: egui::Frame) -> egui::Frame {
    frame.fill(egui::Color32::TRANSPARENT)
}

/// The bottom panel's plots, left to right (names in `lcl_status().layout`).
const PLOT_NAMES: [&str; 4] = ["phase_plot", "energy_plot", "torque_plot", "learning_plot"];

/// Smallest height of each plot in the bottom panel, px.
pub const PLOT_HEIGHT: f32 = 190.0;
/// Largest plot height, px.
const MAX_PLOT_HEIGHT: f32 = 400.0;
/// Share of the window's height the plots take (the walker gets the rest).
const PLOT_SHARE: f32 = 0.4;

/// What the side panel asked for this frame.
pub struct SideOutput {
    pub actions: Vec<Action>,
    pub file_actions: Vec<FileAction>,
    pub change_choice: Option<model_change::Choice>,
}

impl App {
    /// The notice bar and the left side panel.
    pub(super) fn side_panel_ui(&mut self, ui: &mut egui::Ui) -> SideOutput {
        let drawn_line = self.drawn_line();
        let learning_line = self.learning_line();
        let (case, learned) = (self.case(), self.learn.is_some());
        let view = PanelView {
            params: *self.sim.params(),
            controller: self.controller_name(),
            fitting: self.fit.as_ref().map(|f| (f.stage(), f.progress())),
            fit_note: self.fit_note.as_deref(),
            can_reset_policy: self.can_reset_policy(),
            learn: self.learn_view(),
            error: self.error.as_deref(),
        };
        let share_now = self.share_url();
        if let Some(notice) = &self.notice {
            let mut keep = true;
            egui::Panel::top("notice")
                .frame(unfilled(egui::Frame::side_top_panel(ui.style())))
                .show(ui, |ui| keep = share::notice_ui(ui, notice));
            if !keep {
                self.notice = None;
            }
        }
        let mut actions = Vec::new();
        let mut file_actions = Vec::new();
        let mut change_choice = None;
        let controls = egui::Panel::left("controls")
            .frame(unfilled(egui::Frame::side_top_panel(ui.style())))
            .resizable(false)
            .exact_size(300.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    let change = self.model_change.as_ref();
                    let after_model = |ui: &mut egui::Ui| {
                        if let Some(change) = change {
                            egui::Frame::group(ui.style()).show(ui, |ui| {
                                change_choice = model_change::model_change_ui(ui, change);
                            });
                        }
                    };
                    actions = controls::controls_ui(
                        ui,
                        &view,
                        &mut self.playback,
                        &mut self.settings,
                        after_model,
                    );
                    learn_settings::learn_settings_ui(ui, &mut self.learn_settings);
                    ui.separator();
                    file_actions = files_panel::files_panel_ui(
                        ui,
                        &files_panel::FilesView {
                            has_policy: self.sim.policy().is_some(),
                            has_curve: self.learn.is_some(),
                            note: self.file_note.as_deref(),
                            runs: &self.runs,
                        },
                    );
                    ui.separator();
                    analysis_sections::analysis_sections_ui(
                        ui,
                        analysis_sections::Sections {
                            fit: self.fit.as_ref(),
                            training: self.training.as_ref(),
                            gait: &mut self.gait,
                            table: &mut self.table,
                            sim: &self.sim,
                            case,
                            learned,
                        },
                    );
                    ui.separator();
                    share::share_ui(ui, move || share_now, &mut self.share_link);
                    model_controls::reset_all_ui(ui, &mut actions);
                    ui.separator();
                    frame_stats::diagnostics_ui(ui, &self.frames, &drawn_line, &learning_line);
                });
            });
        status::record_rect("controls", controls.response.rect);
        SideOutput {
            actions,
            file_actions,
            change_choice,
        }
    }

    /// The bottom panel of plots.
    pub(super) fn plots_panel_ui(&mut self, ui: &mut egui::Ui) {
        // The phase plot is a thesis figure: on a tall window it gets room.
        let height =
            (PLOT_SHARE * ui.available_height() - 40.0).clamp(PLOT_HEIGHT, MAX_PLOT_HEIGHT);
        let plots_panel = egui::Panel::bottom("plots")
            .frame(unfilled(egui::Frame::side_top_panel(ui.style())))
            .resizable(false)
            .exact_size(height + 40.0)
            .show(ui, |ui| {
                let (lo, hi) = self.phase_range;
                let extras = runs::curve_extras(self.learn.as_ref(), &self.runs);
                let overlay = self.overlay.get(self.sim.policy(), lo, hi);
                let mut drawn = status::Drawn::default();
                ui.columns(4, |cols| {
                    let input = phase_plot::PhaseInputs {
                        sim: &self.sim,
                        reference: &self.reference_path,
                        overlay,
                        range: (lo, hi),
                        height,
                    };
                    let phase = phase_plot::phase_plot_ui(&mut cols[0], input, &mut self.layers);
                    drawn.heatmap_tiles = phase.heatmap_tiles;
                    drawn.phase_arrows = phase.arrows;
                    drawn.contour_lines = phase.contour_segments;
                    drawn.trail_points = phase.trail_points;
                    plots::energy_plot_ui(
                        &mut cols[1],
                        &self.sim,
                        overlay.and_then(|o| o.pf_budget),
                        height,
                    );
                    plots::torque_plot_ui(&mut cols[2], &self.sim, height);
                    let curve = self.learn.as_ref().map_or(&[][..], LearnJob::curve);
                    drawn.curve_points =
                        plots::learning_plot_ui(&mut cols[3], curve, extras, height);
                    for (name, col) in PLOT_NAMES.iter().zip(cols.iter()) {
                        status::record_rect(name, col.min_rect());
                    }
                });
                self.drawn = drawn;
            });
        status::record_rect("plots", plots_panel.response.rect);
    }
}
