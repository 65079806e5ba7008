//! Placeholder for the phase portrait (θ, θ̇); replaced by the views branch.

use egui::Ui;
use egui_plot::{PlotPoints, Points};

use super::plots::small_plot;
use crate::app::walker::WalkerSim;

/// The walker's current (θ, θ̇) or (φ, φ̇); returns the points drawn.
pub fn portrait_ui(ui: &mut Ui, sim: &WalkerSim, swing: bool, height: f32) -> usize {
    let x = sim.current_state();
    let p = if swing {
        [x.phi, x.phi_dot]
    } else {
        [x.theta, x.theta_dot]
    };
    ui.label("phase portrait");
    small_plot("portrait", height - 24.0).show(ui, |plot| {
        plot.points(Points::new("now", PlotPoints::from(vec![p])).radius(4.0));
    });
    1
}
