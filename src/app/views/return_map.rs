//! Placeholder for the return map; replaced by the views branch.

use egui::Ui;

use super::plots::small_plot;
use crate::app::walker::WalkerSim;

/// θ at one heel strike against the next; returns the points drawn.
pub fn return_map_ui(ui: &mut Ui, _sim: &WalkerSim, height: f32) -> usize {
    ui.label("return map");
    small_plot("return_map", height - 24.0).show(ui, |_| {});
    1
}
