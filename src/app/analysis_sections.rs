//! The side panel's analysis sections: the basin of attraction, gait analysis,
//! and Table 1.

use super::basin_panel::basin_panel_ui;
use super::fit_job::FitJob;
use super::gait_panel::{GaitPanel, gait_panel_ui};
use super::table_panel::{TablePanel, table_panel_ui};
use super::walker_sim::WalkerSim;
use crate::model::Case;
use crate::synthesis::TrainingData;

/// What the sections read and keep.
pub struct Sections<'a> {
    pub fit: Option<&'a FitJob>,
    pub training: Option<&'a TrainingData>,
    pub gait: &'a mut GaitPanel,
    pub table: &'a mut TablePanel,
    pub sim: &'a WalkerSim,
    pub case: Case,
    /// Whether the walker's policy came from learning (Table 1's "learned" row).
    pub learned: bool,
}

/// Draws the three sections.
pub fn analysis_sections_ui(ui: &mut egui::Ui, s: Sections<'_>) {
    let scanned = s.fit.and_then(FitJob::scanned);
    let points = scanned.or(s.training.map(|t| t.points.as_slice()));
    basin_panel_ui(ui, points.unwrap_or(&[]), scanned.is_some());
    gait_panel_ui(ui, s.gait, *s.sim.params());
    table_panel_ui(
        ui,
        s.table,
        s.sim.model(),
        s.case,
        s.sim.policy(),
        s.learned,
    );
}
