//! The bottom panel of plots, left to right: the phase plot (θ, φ) with the
//! policy's field, the stride's energy and torques, and the learning curve.
//! It keeps the policy's drawing geometry cached between frames.

use super::overlay::OverlayCache;
use super::phase_plot::{PhaseInputs, phase_plot_ui, phase_range};
use super::plots::{self, CurveExtras};
use crate::app::jobs::LearnJob;
use crate::app::lab::Lab;
use crate::app::state::{Action, Drawn, Runs};
use crate::app::web::status::record_rect;

/// The plots' names in `lcl_status().layout`, left to right.
const PLOT_NAMES: [&str; 4] = ["phase_plot", "energy_plot", "torque_plot", "learning_plot"];
/// Smallest height of each plot, px.
const PLOT_HEIGHT: f32 = 190.0;
/// Largest plot height, px.
const MAX_PLOT_HEIGHT: f32 = 400.0;
/// Share of the window's height the plots take (the walker gets the rest).
const PLOT_SHARE: f32 = 0.4;

/// The bottom panel and its cached geometry.
#[derive(Debug, Default)]
pub struct PlotsPanel {
    overlay: OverlayCache,
}

impl PlotsPanel {
    /// Draws the plots; a layer checkbox change goes to `actions`. Returns what was drawn.
    pub fn ui(&mut self, ui: &mut egui::Ui, lab: &Lab, actions: &mut Vec<Action>) -> Drawn {
        // The phase plot is a thesis figure: on a tall window it gets room.
        let height =
            (PLOT_SHARE * ui.available_height() - 40.0).clamp(PLOT_HEIGHT, MAX_PLOT_HEIGHT);
        let s = &lab.state;
        let (lo, hi) = phase_range(&lab.res.reference_path);
        let mut drawn = Drawn::default();
        let panel = egui::Panel::bottom("plots")
            .frame(crate::app::panels::unfilled(egui::Frame::side_top_panel(
                ui.style(),
            )))
            .resizable(false)
            .exact_size(height + 40.0)
            .show(ui, |ui| {
                let overlay = self.overlay.get(s.walker.policy(), lo, hi);
                ui.columns(4, |cols| {
                    let input = PhaseInputs {
                        sim: &s.walker,
                        reference: &lab.res.reference_path,
                        overlay,
                        range: (lo, hi),
                        height,
                    };
                    let mut layers = s.layers;
                    let phase = phase_plot_ui(&mut cols[0], input, &mut layers);
                    if layers != s.layers {
                        actions.push(Action::SetLayers(layers));
                    }
                    drawn.heatmap_tiles = phase.heatmap_tiles;
                    drawn.phase_arrows = phase.arrows;
                    drawn.contour_lines = phase.contour_segments;
                    drawn.trail_points = phase.trail_points;
                    let budget = overlay.and_then(|o| o.pf_budget);
                    plots::energy_plot_ui(&mut cols[1], &s.walker, budget, height);
                    plots::torque_plot_ui(&mut cols[2], &s.walker, height);
                    let job = s.learning.job.as_ref();
                    let curve = job.map_or(&[][..], LearnJob::curve);
                    let extras = curve_extras(job, &s.learning.runs);
                    drawn.curve_points =
                        plots::learning_plot_ui(&mut cols[3], curve, extras, height);
                    for (name, col) in PLOT_NAMES.iter().zip(cols.iter()) {
                        record_rect(name, col.min_rect());
                    }
                });
            });
        record_rect("plots", panel.response.rect);
        drawn
    }
}

/// The learning plot's band (trials of the current run) and the earlier runs.
fn curve_extras<'a>(learn: Option<&LearnJob>, runs: &'a Runs) -> CurveExtras<'a> {
    let band = learn.filter(|l| l.trial_count() > 1).map(|l| {
        let returns: Vec<Vec<f64>> = l.trial_curves().into_iter().map(|t| t.returns).collect();
        crate::learn::trials::mean_std(&returns)
    });
    let earlier = runs
        .list()
        .iter()
        .map(|r| (r.label.as_str(), r.curve.mean.as_slice()))
        .collect();
    CurveExtras { band, earlier }
}
