//! The plots the layout placed, each in its own rectangle, and the tab strip
//! when not every plot fits side by side. It keeps the plots' last drawings,
//! the heatmap's texture, which tab the strip starts at and each plot's text
//! alternative (refreshed at most once a second); the policy's geometry it
//! draws comes from the lab's overlay job. Each plot also offers its data
//! as a CSV table.

use std::collections::BTreeMap;

use egui::{Rect, Role, Sense, Ui, WidgetInfo, vec2};

use super::basin_plot::basin_plot_ui;
use super::bifurcation_plot::bifurcation_plot_ui;
use super::convergence_plot::{ConvergenceInputs, convergence_plot_ui};
use super::eigen_plot::eigen_plot_ui;
use super::heat_image::HeatTexture;
use super::phase_plot::{PhaseInputs, phase_plot_ui};
use super::plot_cache::PlotCache;
use super::plot_key::KEY_ROW_RESERVE;
use super::plots::{self, CurveExtras};
use super::portrait::{PortraitInputs, PortraitVar, portrait_ui};
use super::return_map::{ReturnMapInputs, return_map_ui};
use super::stride_plots::{EnergyFacts, energy_plot_ui, torque_plot_ui};
use super::work_plot::work_plot_ui;
use crate::app::describe;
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
    learning: PlotCache,
}

/// Seconds between two refreshes of a plot's text alternative: a screen
/// reader would read a name that changes every frame over and over.
pub const DESCRIPTION_REFRESH_S: f64 = 1.0;

/// The plots' shared state.
#[derive(Debug, Default)]
pub struct PlotArea {
    heat: HeatTexture,
    /// The last drawings of the plots that change once a stride or overlay.
    cached: CachedPlots,
    /// The plot the tab strip starts at.
    pub first: usize,
    /// Each plot's sentence and when it was made (egui's clock, s).
    descriptions: BTreeMap<Plot, (f64, String)>,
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

    /// Draws `plot` in the whole of `ui`, named in the accessibility tree by
    /// its text alternative, with its "data (CSV)" button in the top right;
    /// requests and counts go to `out`.
    pub fn plot_ui(&mut self, ui: &mut Ui, plot: Plot, lab: &Lab, out: &mut UiOut) {
        let region = ui.max_rect();
        self.description_ui(ui, region, plot, lab);
        self.drawing_ui(ui, plot, lab, out);
        csv_button_ui(ui, region, plot, out);
    }

    /// `plot`'s text alternative as an image's name over `region` (before
    /// the plot, which stays on top for the pointer).
    fn description_ui(&mut self, ui: &mut Ui, region: Rect, plot: Plot, lab: &Lab) {
        let now = ui.input(|i| i.time);
        let stale = (self.descriptions.get(&plot))
            .is_none_or(|(at, _)| now - at >= DESCRIPTION_REFRESH_S || now < *at);
        if stale {
            let text = describe::describe(plot, &lab.state, &lab.res, &lab.lessons);
            self.descriptions.insert(plot, (now, text));
        }
        let text = self.descriptions.get(&plot).map_or("", |d| d.1.as_str());
        let id = ui.scope_id().with(("plot_text", plot.layout_name()));
        let r = ui.interact(region, id, Sense::hover());
        r.widget_info(|| WidgetInfo::labeled(Role::Image, true, text));
    }

    /// Draws `plot` itself.
    fn drawing_ui(&mut self, ui: &mut Ui, plot: Plot, lab: &Lab, out: &mut UiOut) {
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
                let cache = &mut self.cached.learning;
                drawn.curve_points = plots::learning_plot_ui(ui, cache, curve, extras, height);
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

/// The "data (CSV)" button in `region`'s top right, where the plot's key
/// row leaves room ([`KEY_ROW_RESERVE`]).
fn csv_button_ui(ui: &mut Ui, region: Rect, plot: Plot, out: &mut UiOut) {
    let size = vec2(KEY_ROW_RESERVE - 4.0, ui.spacing().interact_size.y);
    let rect = Rect::from_min_size(region.right_top() - vec2(size.x, 0.0), size);
    let b = ui
        .put(rect, egui::Button::new("CSV").small())
        .on_hover_text("Download the data this plot draws as a CSV table.")
        .accessible_name(format!("data (CSV) of the {} plot", plot.label()));
    out.rec.rect(
        crate::app::record::RectName::Joined("csv_", plot.layout_name()),
        b.rect,
    );
    if b.clicked() {
        out.send(Action::ExportPlotData(plot));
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
