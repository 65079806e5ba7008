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
mod export;
mod files;
mod files_panel;
mod fit_job;
mod frame_budget;
mod frame_stats;
mod gait_panel;
mod help;
mod jobs;
mod learn_job;
mod learn_remote;
mod learn_settings;
mod learn_trial;
mod model_change;
mod model_controls;
mod overlay;
mod panels;
mod persist;
mod phase_plot;
mod playback;
mod plots;
mod publish;
mod remote;
mod resets;
mod runs;
mod share;
mod share_learn;
mod status;
mod stride;
mod table_panel;
mod walker_sim;
mod walker_view;
mod web;
mod worker_entry;
mod worker_pool;

pub use web::{lcl_command, lcl_status, start};
pub use worker_entry::{
    WorkerMessage, lcl_worker_compute, lcl_worker_receive, lcl_worker_setup, lcl_worker_target,
};

use controls::{Action, PanelSettings};
use fit_job::FitJob;
use frame_stats::FrameStats;
use learn_job::LearnJob;
use learn_settings::LearnSettings;
use overlay::OverlayCache;
use playback::Playback;
use walker_sim::WalkerSim;

use crate::model::{Case, State, Swm, SwmParams};
use crate::synthesis::TrainingData;

/// Frame interval of "learn fast, draw less" while web workers learn.
const FAST_FRAME_INTERVAL: std::time::Duration = std::time::Duration::from_millis(100);

/// The page title, also shown as the heading.
pub const TITLE: &str = "Limit Cycle Lab";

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
    layers: phase_plot::PhaseLayers,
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
    /// For waking the app from callbacks (file dialog).
    ctx: egui::Context,
    /// The policy of the last fit or import and its provenance, for "reset policy".
    base_policy: Option<(
        crate::control::Policy,
        serde_json::Map<String, serde_json::Value>,
    )>,
    /// Where the walker's policy came from (written into exports).
    policy_provenance: serde_json::Map<String, serde_json::Value>,
    /// The last export/import message.
    file_note: Option<String>,
    /// Earlier learning runs, kept for the plot and export.
    runs: runs::Runs,
    /// The notice after a slope or foot-mass change.
    model_change: Option<model_change::ModelChange>,
    /// `workers=N` from the URL (None: [`worker_pool::default_count`]).
    worker_count: Option<usize>,
    /// The web workers learning runs on (None: the page learns itself).
    workers: Option<std::rc::Rc<worker_pool::WorkerPool>>,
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
            layers: phase_plot::PhaseLayers::default(),
            frames: FrameStats::default(),
            drawn: status::Drawn::default(),
            notice: None,
            share_link: None,
            autostart_learn: false,
            gait: gait_panel::GaitPanel::default(),
            table: table_panel::TablePanel::default(),
            ctx: cc.egui_ctx.clone(),
            base_policy: None,
            policy_provenance: serde_json::Map::new(),
            file_note: None,
            runs: runs::Runs::default(),
            model_change: None,
            worker_count: None,
            workers: None,
        };
        if let Some(saved) = persist::load(cc.storage) {
            app.restore(saved);
        }
        // The share link's query overrides what was stored.
        app.apply_query(&web::location_search());
        app.start_workers();
        app
    }

    /// The walker (for browser tests).
    pub fn walker(&self) -> &WalkerSim {
        &self.sim
    }

    pub(super) fn case(&self) -> Case {
        case_of(self.sim.params())
    }

    pub(super) fn controller_name(&self) -> &'static str {
        self.sim.policy().map_or("passive", |p| p.form().as_str())
    }

    fn apply(&mut self, action: Action) {
        match action {
            Action::SetParams(p) => self.change_model(p),
            Action::Preset(case) => {
                if let Some(p) = case.params() {
                    self.change_model(p);
                    self.sim.reset();
                }
            }
            Action::OneStride => self.sim.one_stride(),
            Action::Reset => self.sim.reset(),
            Action::Push(mag) => self.sim.push(mag),
            Action::Fit(param) => self.start_fit(param),
            Action::Passive => {
                self.retire_learning();
                self.sim.set_policy(None);
                self.model_change = None;
            }
            Action::ResetPolicy => self.reset_policy(),
            Action::ResetAll => self.reset_all(),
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

/// The thesis case with exactly these parameters, else `Custom`.
fn case_of(p: &SwmParams) -> Case {
    Case::THESIS
        .into_iter()
        .find(|c| c.params().is_some_and(|q| q == *p))
        .unwrap_or(Case::Custom)
}

impl eframe::App for App {
    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        persist::store(storage, &self.saved());
    }

    /// The panels' colour: the panels then paint no background of their own
    /// (see `panels::unfilled`).
    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        visuals.panel_fill.to_normalized_gamma_f32()
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        let frame_start = web::now_ms();
        self.frames.tick(frame_start);
        self.drain_commands();
        self.take_picked_file();
        self.check_model_change();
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

        let side = self.side_panel_ui(ui);
        self.plots_panel_ui(ui);
        let walker = egui::CentralPanel::default()
            .frame(panels::unfilled(egui::Frame::central_panel(ui.style())))
            .show(ui, |ui| {
                walker_view::walker_ui(ui, &self.sim, self.controller_name());
            });
        status::record_rect("walker", walker.response.rect);
        for a in side.actions {
            self.apply(a);
        }
        for a in side.file_actions {
            self.apply_file_action(a);
        }
        if let Some(c) = side.change_choice {
            self.choose_after_model_change(c);
        }

        self.frames.work_done(frame_start, web::now_ms());
        self.publish_status();
        let gait_busy = self.gait.work();
        let busy =
            gait_busy || self.fit.is_some() || self.learn.as_ref().is_some_and(LearnJob::is_busy);
        // "Learn fast, draw less" with web workers: 10 frames/s leave the CPU to them.
        let draw_less = self.learn_settings.fast
            && self
                .learn
                .as_ref()
                .is_some_and(|l| l.workers() > 0 && l.is_running());
        if let Some(pool) = &self.workers {
            pool.set_wake_on_share(!draw_less);
        }
        if draw_less {
            ctx.request_repaint_after(FAST_FRAME_INTERVAL);
        } else if self.playback.playing || busy {
            ctx.request_repaint();
        }
    }

    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut *self)
    }
}
