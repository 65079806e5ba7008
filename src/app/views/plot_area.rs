//! The plots the layout placed, each in its own rectangle, and the tab strip
//! when not every plot fits side by side. It keeps the policy's drawing
//! geometry cached between frames and which tab the strip starts at.

use egui::Ui;

use super::basin_plot::basin_plot_ui;
use super::bifurcation_plot::bifurcation_plot_ui;
use super::heat_image::HeatTexture;
use super::phase_plot::{PhaseInputs, phase_plot_ui, phase_range};
use super::plot_cache::PlotCache;
use super::plots::{self, CurveExtras};
use super::portrait::{PortraitInputs, PortraitVar, portrait_ui};
use super::return_map::{ReturnMapInputs, return_map_ui};
use super::stride_plots::{energy_plot_ui, torque_plot_ui};
use crate::app::jobs::LearnJob;
use crate::app::jobs::OverlayCache;
use crate::app::lab::Lab;
use crate::app::lessons::Plot;
use crate::app::state::{Action, Drawn, Runs};

/// The plots drawn from their last shapes while unchanged ([`PlotCache`]).
#[derive(Debug, Default)]
struct CachedPlots {
    field: PlotCache,
    energy: PlotCache,
    torque: PlotCache,
}

/// The plots' shared state.
#[derive(Debug, Default)]
pub struct PlotArea {
    overlay: OverlayCache,
    heat: HeatTexture,
    /// The last drawings of the plots that change once a stride or overlay.
    cached: CachedPlots,
    /// The plot the tab strip starts at.
    pub first: usize,
}

impl PlotArea {
    /// This frame's slice of the policy's overlay, when one of `shown`
    /// draws it (the (θ, φ) field, or the energy plot's PF budget); true
    /// while it has more to do (the next frame should come soon).
    pub fn prepare(&mut self, lab: &Lab, shown: &[Plot]) -> bool {
        if !shown
            .iter()
            .any(|p| matches!(p, Plot::Field | Plot::Energy))
        {
            return false;
        }
        let (lo, hi) = phase_range(&lab.res.reference_path);
        let policy = lab.state.walker.policy();
        self.overlay.advance(policy, lo, hi, lab.res.clock);
        self.overlay.is_working()
    }

    /// The tab strip over `plots`: a click brings that plot first.
    pub fn tabs_ui(&mut self, ui: &mut Ui, plots: &[Plot]) {
        ui.horizontal_wrapped(|ui| {
            for (i, p) in plots.iter().enumerate() {
                let shown = i == self.first % plots.len().max(1);
                let r = ui.selectable_label(shown, p.label());
                let name = crate::app::web::status::RectName::Joined("tab_", p.layout_name());
                crate::app::web::status::record_rect(name, r.rect);
                if r.clicked() {
                    self.first = i;
                }
            }
        });
    }

    /// Draws `plot` in the whole of `ui`; requests go to `actions`, counts to `drawn`.
    pub fn plot_ui(
        &mut self,
        ui: &mut Ui,
        plot: Plot,
        lab: &Lab,
        actions: &mut Vec<Action>,
        drawn: &mut Drawn,
    ) {
        let s = &lab.state;
        // Each plot's own height below its title row.
        let height = ui.available_height() - ui.spacing().interact_size.y - 8.0;
        match plot {
            Plot::Portrait => {
                let var = if s.portrait_swing {
                    PortraitVar::Swing
                } else {
                    PortraitVar::Stance
                };
                let input = PortraitInputs {
                    sim: &s.walker,
                    cycle: s.cycle.last(),
                    var,
                    height,
                };
                drawn.portrait_points = portrait_ui(ui, input);
            }
            Plot::ReturnMap => {
                let input = ReturnMapInputs {
                    sim: &s.walker,
                    cycle: s.cycle.last(),
                    attractor: s.attractor.last(),
                    height,
                };
                drawn.return_map_points = return_map_ui(ui, input);
            }
            Plot::Bifurcation => {
                bifurcation_plot_ui(
                    ui,
                    s.gait.bifurcation.as_ref(),
                    s.walker.params().slope,
                    height,
                );
            }
            Plot::Basin => {
                let scanned = s.scan.as_ref().map(|j| j.scanned());
                let points = scanned.or(lab.res.training.as_ref().map(|t| t.points.as_slice()));
                let (_, clicked) =
                    basin_plot_ui(ui, points.unwrap_or(&[]), s.walker.start(), height);
                if let Some(x) = clicked {
                    actions.push(Action::StartFromBasin(x));
                }
            }
            Plot::Field => self.field_ui(ui, lab, height, actions, drawn),
            Plot::Energy => {
                let budget = self.overlay.budget(s.walker.policy());
                energy_plot_ui(ui, &mut self.cached.energy, &s.walker, budget, height);
            }
            Plot::Torque => torque_plot_ui(ui, &mut self.cached.torque, &s.walker, height),
            // Lesson 3's and 6's new plots: their drawing is still to come.
            Plot::Convergence | Plot::Eigenvalues | Plot::StepWork => {
                ui.label(plot.label());
            }
            Plot::Learning => {
                let job = s.learning.job.as_ref();
                let curve = job.map_or(&[][..], LearnJob::curve);
                let extras = curve_extras(job, &s.learning.runs);
                drawn.curve_points = plots::learning_plot_ui(ui, curve, extras, height);
            }
        }
    }

    /// The (θ, φ) plane with the policy's τ(q) arrows and ψ contours.
    fn field_ui(
        &mut self,
        ui: &mut Ui,
        lab: &Lab,
        height: f32,
        actions: &mut Vec<Action>,
        drawn: &mut Drawn,
    ) {
        let s = &lab.state;
        let (lo, hi) = phase_range(&lab.res.reference_path);
        let overlay = self.overlay.shown(s.walker.policy());
        let heat = overlay
            .filter(|_| s.layers.heatmap)
            .and_then(|o| self.heat.get(ui.ctx(), o));
        let input = PhaseInputs {
            sim: &s.walker,
            reference: &lab.res.reference_path,
            overlay,
            range: (lo, hi),
            height,
            heat,
        };
        let mut layers = s.layers;
        let phase = phase_plot_ui(ui, &mut self.cached.field, input, &mut layers);
        if layers != s.layers {
            actions.push(Action::SetLayers(layers));
        }
        drawn.heatmap_tiles = phase.heatmap_tiles;
        drawn.phase_arrows = phase.arrows;
        drawn.contour_lines = phase.contour_segments;
        drawn.trail_points = phase.trail_points;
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
