//! The side panel's analysis sections: the basin of attraction, gait
//! analysis, and Table 1.

use super::basin::basin_section_ui;
use super::gait::gait_section_ui;
use super::table::table_section_ui;
use crate::app::lab::Lab;
use crate::app::record::UiOut;

/// Draws the three sections.
pub fn analysis_sections_ui(ui: &mut egui::Ui, lab: &Lab, out: &mut UiOut) {
    let s = &lab.state;
    let scanned = s
        .policy
        .fit
        .as_ref()
        .and_then(|f| f.scanned())
        .or(s.scan.as_ref().map(|j| j.scanned()));
    let points = scanned.or(lab.res.training.as_ref().map(|t| t.points.as_slice()));
    basin_section_ui(ui, points.unwrap_or(&[]), s.walker.start(), out);
    gait_section_ui(ui, &s.gait, s.walker.params().slope, out);
    table_section_ui(ui, &s.table, !s.walker.control().is_passive(), out);
}
