//! The browser app (eframe/egui, wasm32 only).
//!
//! One walker ([`walker_sim`]) played back in the central panel
//! ([`walker_view`]), the controls on the left ([`controls`]), plots at the
//! bottom ([`plots`]), fitting and learning run in slices per frame
//! ([`fit_job`], [`learn_job`]). The web entry point (canvas lookup, panic
//! hook, exported functions) is in [`web`]; [`status`] feeds `lcl_status()`.
//! The app holds no physics: every number comes from the core.

mod controls;
mod fit_job;
mod help;
mod jobs;
mod learn_job;
mod playback;
mod plots;
mod status;
mod stride;
mod walker_sim;
mod walker_view;
mod web;

pub use web::{lcl_status, start};

use controls::{Action, PanelSettings, PanelView};
use fit_job::FitJob;
use learn_job::LearnJob;
use playback::Playback;
use walker_sim::WalkerSim;

use crate::control::Case;
use crate::control::initial::TrainingData;
use crate::model::{State, Swm, SwmParams};

/// The page title, also shown as the heading.
pub const TITLE: &str = "Limit Cycle Lab";

/// Height of each plot in the bottom panel, px.
const PLOT_HEIGHT: f32 = 190.0;

/// The app.
pub struct App {
    sim: WalkerSim,
    playback: Playback,
    settings: PanelSettings,
    /// The passive reference step in (θ, φ), for the phase plot.
    reference_path: Vec<[f64; 2]>,
    training: Option<TrainingData>,
    fit: Option<FitJob>,
    fit_note: Option<String>,
    learn: Option<LearnJob>,
    error: Option<String>,
}

impl App {
    /// Called once by eframe before the first frame.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        cc.egui_ctx.set_theme(egui::Theme::Dark);
        let (reference_path, error) = match TrainingData::start() {
            Ok((_, path)) => (path, None),
            Err(e) => (Vec::new(), Some(format!("reference gait: {e}"))),
        };
        Self {
            sim: WalkerSim::new(Swm::reference(), State::THESIS_X0),
            playback: Playback::default(),
            settings: PanelSettings::default(),
            reference_path,
            training: None,
            fit: None,
            fit_note: None,
            learn: None,
            error,
        }
    }

    /// The walker (for browser tests).
    pub fn walker(&self) -> &WalkerSim {
        &self.sim
    }

    fn case(&self) -> Case {
        let p = self.sim.params();
        Case::THESIS
            .into_iter()
            .find(|c| c.params().is_some_and(|q| q == *p))
            .unwrap_or(Case::Custom)
    }

    fn controller_name(&self) -> &'static str {
        self.sim.policy().map_or("passive", |p| p.param().as_str())
    }

    fn apply(&mut self, action: Action) {
        match action {
            Action::SetParams(p) => self.set_params(p),
            Action::Preset(case) => {
                if let Some(p) = case.params() {
                    self.set_params(p);
                    self.sim.reset();
                }
            }
            Action::OneStride => self.sim.one_stride(),
            Action::Reset => self.sim.reset(),
            Action::Push(mag) => self.sim.push(mag),
            Action::Fit(param) => self.start_fit(param),
            Action::Passive => {
                self.learn = None;
                self.sim.set_policy(None);
            }
            Action::ToggleLearn => self.toggle_learn(),
            Action::OneIteration => self.one_iteration(),
        }
    }

    fn set_params(&mut self, p: SwmParams) {
        match self.sim.set_params(p) {
            Ok(()) => self.error = None,
            Err(e) => self.error = Some(format!("model: {e}")),
        }
    }

    fn keyboard(&mut self, ctx: &egui::Context) {
        if ctx.egui_wants_keyboard_input() {
            return;
        }
        let (space, s) =
            ctx.input(|i| (i.key_pressed(egui::Key::Space), i.key_pressed(egui::Key::S)));
        if space {
            self.playback.toggle();
        }
        if s {
            self.sim.one_stride();
        }
    }

    fn publish_status(&self) {
        let p = self.sim.params();
        let learn = self.learn.as_ref();
        status::publish(status::Status {
            ready: true,
            case: self.case().as_str().to_owned(),
            param: self.controller_name().to_owned(),
            slope: p.slope,
            foot_mass: p.foot_mass,
            playing: self.playback.playing,
            learning: learn.is_some_and(LearnJob::is_running),
            iteration: learn.map_or(0, |l| l.iteration().0),
            last_return: learn.map(|l| l.returns().0),
            best_return: learn.map(|l| l.returns().1),
            fitting: self.fit.as_ref().map(FitJob::progress),
            walker: status::WalkerStatus {
                steps: self.sim.steps(),
                fallen: self.sim.is_fallen(),
                fall_reason: self.sim.fallen().map(str::to_owned),
                time: self.sim.time(),
            },
            error: self
                .error
                .clone()
                .or_else(|| self.sim.error().map(str::to_owned)),
        });
    }
}

impl eframe::App for App {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        self.keyboard(&ctx);
        let dt = f64::from(ctx.input(|i| i.stable_dt));
        self.sim.advance(self.playback.sim_dt(dt));
        self.work();

        let view = PanelView {
            params: *self.sim.params(),
            controller: self.controller_name(),
            fitting: self.fit.as_ref().map(FitJob::progress),
            fit_note: self.fit_note.as_deref(),
            learn: self.learn_view(),
            error: self.error.as_deref(),
        };
        let mut actions = Vec::new();
        egui::Panel::left("controls")
            .resizable(false)
            .exact_size(300.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    actions =
                        controls::controls_ui(ui, &view, &mut self.playback, &mut self.settings);
                });
            });
        egui::Panel::bottom("plots")
            .resizable(false)
            .exact_size(PLOT_HEIGHT + 40.0)
            .show(ui, |ui| {
                ui.columns(4, |cols| {
                    plots::phase_plot_ui(
                        &mut cols[0],
                        &self.sim,
                        &self.reference_path,
                        PLOT_HEIGHT,
                    );
                    plots::energy_plot_ui(&mut cols[1], &self.sim, PLOT_HEIGHT);
                    plots::torque_plot_ui(&mut cols[2], &self.sim, PLOT_HEIGHT);
                    let curve = self.learn.as_ref().map_or(&[][..], LearnJob::curve);
                    plots::learning_plot_ui(&mut cols[3], curve, PLOT_HEIGHT);
                });
            });
        egui::CentralPanel::default().show(ui, |ui| {
            walker_view::walker_ui(ui, &self.sim, self.controller_name());
        });
        for a in actions {
            self.apply(a);
        }

        self.publish_status();
        let busy = self.fit.is_some() || self.learn.as_ref().is_some_and(LearnJob::is_running);
        if self.playback.playing || busy {
            ctx.request_repaint();
        }
    }

    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut *self)
    }
}
