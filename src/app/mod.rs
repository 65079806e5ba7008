//! The browser app (eframe/egui, wasm32 only).
//!
//! One walker ([`walker_sim`]) played back in the central panel
//! ([`walker_view`]), the controls on the left ([`controls`]), plots at the
//! bottom ([`plots`]), fitting and learning run in slices per frame
//! ([`fit_job`], [`learn_job`]). The web entry point (canvas lookup, panic
//! hook, exported functions) is in [`web`]; [`status`] feeds `lcl_status()`.
//! The app holds no physics: every number comes from the core.

mod analysis_sections;
mod basin_panel;
mod checks;
mod command;
mod controls;
mod fit_job;
mod frame_stats;
mod gait_panel;
mod help;
mod jobs;
mod learn_job;
mod learn_settings;
mod overlay;
mod persist;
mod phase_plot;
mod playback;
mod plots;
mod publish;
mod remote;
mod share;
mod status;
mod stride;
mod table_panel;
mod walker_sim;
mod walker_view;
mod web;

pub use web::{lcl_command, lcl_status, start};

use controls::{Action, PanelSettings, PanelView};
use fit_job::FitJob;
use frame_stats::FrameStats;
use learn_job::LearnJob;
use learn_settings::LearnSettings;
use overlay::OverlayCache;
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
    learn_settings: LearnSettings,
    /// The passive reference step in (θ, φ), for the phase plot.
    reference_path: Vec<[f64; 2]>,
    training: Option<TrainingData>,
    fit: Option<FitJob>,
    fit_note: Option<String>,
    learn: Option<LearnJob>,
    error: Option<String>,
    /// The phase plot's box and the policy overlay cached over it.
    phase_range: ([f64; 2], [f64; 2]),
    overlay: OverlayCache,
    show_basis: bool,
    frames: FrameStats,
    drawn: status::Drawn,
    /// Why some URL settings were ignored, until dismissed.
    notice: Option<String>,
    /// The last share link shown.
    share_link: Option<String>,
    /// `autostart=learn`: learn once the first fit is done.
    autostart_learn: bool,
    /// Gait analysis and the bifurcation diagram.
    gait: gait_panel::GaitPanel,
    /// Table 1 rows measured so far.
    table: table_panel::TablePanel,
}

impl App {
    /// Called once by eframe before the first frame.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        cc.egui_ctx.set_theme(egui::Theme::Dark);
        command::set_context(cc.egui_ctx.clone());
        let (reference_path, error): (Vec<[f64; 2]>, _) = match TrainingData::start() {
            Ok((_, path)) => (path, None),
            Err(e) => (Vec::new(), Some(format!("reference gait: {e}"))),
        };
        let phase_range = phase_plot::phase_range(&reference_path);
        let mut app = Self {
            sim: WalkerSim::new(Swm::reference(), State::THESIS_X0),
            playback: Playback::default(),
            settings: PanelSettings::default(),
            learn_settings: LearnSettings::default(),
            reference_path,
            training: None,
            fit: None,
            fit_note: None,
            learn: None,
            error,
            phase_range,
            overlay: OverlayCache::default(),
            show_basis: false,
            frames: FrameStats::default(),
            drawn: status::Drawn::default(),
            notice: None,
            share_link: None,
            autostart_learn: false,
            gait: gait_panel::GaitPanel::default(),
            table: table_panel::TablePanel::default(),
        };
        if let Some(saved) = persist::load(cc.storage) {
            app.restore(saved);
        }
        // The share link's query overrides what was stored.
        app.apply_query(&web::location_search());
        app
    }

    /// The walker (for browser tests).
    pub fn walker(&self) -> &WalkerSim {
        &self.sim
    }

    pub(super) fn case(&self) -> Case {
        let p = self.sim.params();
        Case::THESIS
            .into_iter()
            .find(|c| c.params().is_some_and(|q| q == *p))
            .unwrap_or(Case::Custom)
    }

    pub(super) fn controller_name(&self) -> &'static str {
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
        let (space, s, l) = ctx.input(|i| {
            (
                i.key_pressed(egui::Key::Space),
                i.key_pressed(egui::Key::S),
                i.key_pressed(egui::Key::L),
            )
        });
        if l {
            self.toggle_learn();
        }
        if space {
            self.playback.toggle();
        }
        if s {
            self.sim.one_stride();
        }
    }
}

impl eframe::App for App {
    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        persist::store(storage, &self.saved());
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        self.frames.tick(web::now_ms());
        self.drain_commands();
        self.keyboard(&ctx);
        let dt = f64::from(ctx.input(|i| i.stable_dt));
        self.sim.advance(self.playback.sim_dt(dt));
        self.work();
        // A learn request made during a fit (URL autostart, `lcl_command`): now,
        // if the fit gave a policy.
        if self.autostart_learn && self.fit.is_none() {
            self.autostart_learn = false;
            if self.sim.policy().is_some() {
                self.start_learning();
            }
        }

        let drawn_line = self.drawn_line();
        let (case, learned) = (self.case(), self.learn.is_some());
        let view = PanelView {
            params: *self.sim.params(),
            controller: self.controller_name(),
            fitting: self.fit.as_ref().map(FitJob::progress),
            fit_note: self.fit_note.as_deref(),
            learn: self.learn_view(),
            error: self.error.as_deref(),
        };
        let share_now = self.share_url();
        if let Some(notice) = &self.notice {
            let mut keep = true;
            egui::Panel::top("notice").show(ui, |ui| keep = share::notice_ui(ui, notice));
            if !keep {
                self.notice = None;
            }
        }
        let mut actions = Vec::new();
        egui::Panel::left("controls")
            .resizable(false)
            .exact_size(300.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    actions =
                        controls::controls_ui(ui, &view, &mut self.playback, &mut self.settings);
                    learn_settings::learn_settings_ui(ui, &mut self.learn_settings);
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
                    ui.separator();
                    frame_stats::diagnostics_ui(ui, &self.frames, &drawn_line);
                });
            });
        egui::Panel::bottom("plots")
            .resizable(false)
            .exact_size(PLOT_HEIGHT + 40.0)
            .show(ui, |ui| {
                let (lo, hi) = self.phase_range;
                let overlay = self.overlay.get(self.sim.policy(), lo, hi);
                let mut drawn = status::Drawn::default();
                ui.columns(4, |cols| {
                    let input = phase_plot::PhaseInputs {
                        sim: &self.sim,
                        reference: &self.reference_path,
                        overlay,
                        range: (lo, hi),
                        height: PLOT_HEIGHT,
                    };
                    let phase =
                        phase_plot::phase_plot_ui(&mut cols[0], input, &mut self.show_basis);
                    drawn.phase_arrows = phase.arrows;
                    drawn.contour_lines = phase.contour_segments;
                    drawn.trail_points = phase.trail_points;
                    plots::energy_plot_ui(&mut cols[1], &self.sim, PLOT_HEIGHT);
                    plots::torque_plot_ui(&mut cols[2], &self.sim, PLOT_HEIGHT);
                    let curve = self.learn.as_ref().map_or(&[][..], LearnJob::curve);
                    drawn.curve_points = plots::learning_plot_ui(&mut cols[3], curve, PLOT_HEIGHT);
                });
                self.drawn = drawn;
            });
        egui::CentralPanel::default().show(ui, |ui| {
            walker_view::walker_ui(ui, &self.sim, self.controller_name());
        });
        for a in actions {
            self.apply(a);
        }

        self.publish_status();
        let gait_busy = self.gait.work();
        let busy = gait_busy
            || self.fit.is_some()
            || self.learn.as_ref().is_some_and(LearnJob::is_running);
        if self.playback.playing || busy {
            ctx.request_repaint();
        }
    }

    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut *self)
    }
}
