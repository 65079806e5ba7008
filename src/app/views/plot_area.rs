//! The plots the layout placed, each in its own rectangle, and the tab strip
//! when not every plot fits side by side. It keeps the plots' last drawings,
//! the heatmap's texture and which tab the strip starts at; the policy's
//! geometry it draws comes from the lab's overlay job.

use egui::Ui;

use super::basin_plot::basin_plot_ui;
use super::bifurcation_plot::bifurcation_plot_ui;
use super::convergence_plot::{ConvergenceInputs, convergence_plot_ui};
use super::eigen_plot::eigen_plot_ui;
use super::heat_image::HeatTexture;
use super::phase_plot::{PhaseInputs, phase_plot_ui};
use super::plot_cache::PlotCache;
use super::plots::{self, CurveExtras};
use super::portrait::{PortraitInputs, PortraitVar, portrait_ui};
use super::return_map::{ReturnMapInputs, return_map_ui};
use super::stride_plots::{EnergyFacts, energy_plot_ui, torque_plot_ui};
use super::work_plot::work_plot_ui;
use crate::app::jobs::{ControlRef, LearnJob, overlay_box};
use crate::app::lab::Lab;
use crate::app::lessons::{Mode, Plot};
use crate::app::record::UiOut;
use crate::app::state::{Action, Runs};
use crate::control::PolicyForm;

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
    heat: HeatTexture,
    /// The last drawings of the plots that change once a stride or overlay.
    cached: CachedPlots,
    /// The plot the tab strip starts at.
    pub first: usize,
}

impl PlotArea {
    /// The tab strip over `plots`, of which `shown` are on screen from the
    /// first: their tabs are highlighted, and a click brings a plot first.
    pub fn tabs_ui(&mut self, ui: &mut Ui, plots: &[Plot], shown: usize, out: &mut UiOut) {
        let n = plots.len().max(1);
        let first = self.first % n;
        ui.horizontal_wrapped(|ui| {
            for (i, p) in plots.iter().enumerate() {
                let shown = (i + n - first) % n < shown;
                let r = ui.selectable_label(shown, p.label());
                let name = crate::app::record::RectName::Joined("tab_", p.layout_name());
                out.rec.rect(name, r.rect);
                if r.clicked() {
                    self.first = i;
                }
            }
        });
    }

    /// Draws `plot` in the whole of `ui`; requests and counts go to `out`.
    pub fn plot_ui(&mut self, ui: &mut Ui, plot: Plot, lab: &Lab, out: &mut UiOut) {
        let s = &lab.state;
        let drawn = &mut out.rec.drawn;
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
                    basin_plot_ui(ui, points.unwrap_or(&[]), s.walker.start(), height, out);
                if let Some(x) = clicked {
                    out.send(Action::StartFromBasin(x));
                }
            }
            Plot::Field => self.field_ui(ui, lab, height, out),
            Plot::Energy => {
                let facts = energy_facts(lab);
                energy_plot_ui(ui, &mut self.cached.energy, &s.walker, facts, height);
            }
            Plot::Torque => torque_plot_ui(ui, &mut self.cached.torque, &s.walker, height),
            Plot::Convergence => {
                let input = ConvergenceInputs {
                    sim: &s.walker,
                    cycle: s.cycle.last(),
                    height,
                };
                drawn.convergence_points = convergence_plot_ui(ui, input);
            }
            Plot::Eigenvalues => {
                eigen_plot_ui(ui, s.cycle.last(), height);
            }
            Plot::StepWork => {
                let log = &lab.lessons.progress.work_log;
                let has_pf = s
                    .walker
                    .policy()
                    .is_some_and(|p| p.form() == PolicyForm::Pf);
                drawn.work_steps = work_plot_ui(ui, log, has_pf, height);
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
    fn field_ui(&mut self, ui: &mut Ui, lab: &Lab, height: f32, out: &mut UiOut) {
        let s = &lab.state;
        let (lo, hi) = overlay_box(&lab.res.reference_path);
        let overlay = s.overlay.shown(s.walker.policy());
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
        let phase = phase_plot_ui(ui, &mut self.cached.field, input, &mut layers, out);
        if layers != s.layers {
            out.send(Action::SetLayers(layers));
        }
        let drawn = &mut out.rec.drawn;
        drawn.heatmap_tiles = phase.heatmap_tiles;
        drawn.phase_arrows = phase.arrows;
        drawn.contour_lines = phase.contour_segments;
        drawn.trail_points = phase.trail_points;
    }
}

/// What the energy plot's footer says: in a lesson only what it has
/// explained (the field's bound from the potential-field lesson on).
fn energy_facts(lab: &Lab) -> EnergyFacts {
    let s = &lab.state;
    let in_lab = lab.lessons.mode == Mode::Lab;
    let explained = in_lab || lab.lessons.lesson().plots.contains(&Plot::StepWork);
    EnergyFacts {
        work: !matches!(s.walker.control(), ControlRef::Passive),
        budget: explained.then(|| s.overlay.budget(s.walker.policy())),
        names: in_lab,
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
