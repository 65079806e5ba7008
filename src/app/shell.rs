//! The eframe app: the [`Lab`] drawn in the browser. Each frame it turns what
//! arrived (commands, picked files, keys) into actions, runs the lab's frame,
//! draws the panels and views, applies what they asked for, carries out the
//! effects only the browser can (downloads, the file dialog, the clipboard),
//! and publishes the status.

use std::rc::Rc;

use crate::app::jobs::WorkerLink;
use crate::app::lab::Lab;
use crate::app::panels::{SidePanel, unfilled};
use crate::app::report;
use crate::app::state::persist::{KEY, Saved};
use crate::app::state::{Action, Effect, Resources};
use crate::app::views::{PlotsPanel, WalkerViewOptions, walker_ui};
use crate::app::web::page::{location_base, location_search, now_ms};
use crate::app::web::{commands, files, status, worker_pool};

/// Frame interval of "learn fast, draw less" while web workers learn.
const FAST_FRAME_INTERVAL: std::time::Duration = std::time::Duration::from_millis(100);

/// The app in the page.
pub struct App {
    lab: Lab,
    side: SidePanel,
    plots: PlotsPanel,
    /// The page's workers, also held by the lab's resources (to set their wake-up).
    workers: Option<Rc<worker_pool::WorkerPool>>,
    /// For waking the app from callbacks (file dialog) and copying text.
    ctx: egui::Context,
}

impl App {
    /// Called once by eframe before the first frame: stored settings, then
    /// the URL's, then the web workers.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        cc.egui_ctx.set_theme(egui::Theme::Dark);
        commands::set_context(cc.egui_ctx.clone());
        let (mut res, error) = Resources::new(now_ms);
        res.base_url = location_base();
        let mut lab = Lab::new(res, error);
        if let Some(saved) = cc.storage.and_then(|s| eframe::get_value::<Saved>(s, KEY)) {
            lab.restore(&saved);
        }
        let startup = lab.apply_query(&location_search());
        let workers = start_workers(startup.workers, &cc.egui_ctx);
        lab.res.workers = workers.clone().map(|w| w as Rc<dyn WorkerLink>);
        Self {
            lab,
            side: SidePanel::default(),
            plots: PlotsPanel::default(),
            workers,
            ctx: cc.egui_ctx.clone(),
        }
    }

    /// The lab (for browser tests).
    pub fn lab(&self) -> &Lab {
        &self.lab
    }

    /// Applies `actions` and carries out their effects.
    fn apply(&mut self, actions: Vec<Action>) {
        for effect in self.lab.apply_all(actions) {
            self.carry_out(effect);
        }
    }

    /// Does what only the browser can.
    fn carry_out(&mut self, effect: Effect) {
        let notes = &mut self.lab.state.notes;
        match effect {
            Effect::Download {
                file_name,
                mime,
                text,
            } => {
                if let Err(e) = files::download(&file_name, mime, &text) {
                    notes.file_note = Some(format!("could not save {file_name}: {e}"));
                }
            }
            Effect::PickFile(purpose) => {
                let ctx = self.ctx.clone();
                if let Err(e) = files::pick_json(purpose, move || ctx.request_repaint()) {
                    notes.file_note = Some(format!("could not open the file dialog: {e}"));
                }
            }
            Effect::CopyText(text) => self.ctx.copy_text(text),
        }
    }

    /// Actions from the keyboard: space plays/pauses, S one stride, L learn/pause.
    fn keys(ctx: &egui::Context) -> Vec<Action> {
        if ctx.egui_wants_keyboard_input() {
            return Vec::new();
        }
        ctx.input(|i| {
            [
                (egui::Key::L, Action::ToggleLearn),
                (egui::Key::Space, Action::TogglePlay),
                (egui::Key::S, Action::OneStride),
            ]
            .into_iter()
            .filter(|(k, _)| i.key_pressed(*k))
            .map(|(_, a)| a)
            .collect()
        })
    }

    /// Draws the panels and the walker; returns what they asked for.
    fn draw_ui(&mut self, ui: &mut egui::Ui) -> Vec<Action> {
        let mut actions = Vec::new();
        self.side.ui(ui, &self.lab, &mut actions);
        self.lab.res.drawn = self.plots.ui(ui, &self.lab, &mut actions);
        let walker = egui::CentralPanel::default()
            .frame(unfilled(egui::Frame::central_panel(ui.style())))
            .show(ui, |ui| {
                walker_ui(
                    ui,
                    &self.lab.state.walker,
                    report::controller_name(&self.lab),
                    WalkerViewOptions::default(),
                );
            });
        status::record_rect("walker", walker.response.rect);
        actions
    }

    /// Asks for the next frame: now while something runs, later in "learn
    /// fast, draw less" with web workers (10 frames/s leave the CPU to them).
    fn schedule(&self, ctx: &egui::Context) {
        let s = &self.lab.state;
        let draw_less = s.learning.settings.fast
            && s.learning
                .job
                .as_ref()
                .is_some_and(|l| l.workers() > 0 && l.is_running());
        if let Some(pool) = &self.workers {
            pool.set_wake_on_share(!draw_less);
        }
        if draw_less {
            ctx.request_repaint_after(FAST_FRAME_INTERVAL);
        } else if self.lab.is_busy() {
            ctx.request_repaint();
        }
    }
}

/// Starts the learning workers (`workers=0` in the URL: none); without them
/// the page learns in slices of its own frames.
fn start_workers(count: Option<usize>, ctx: &egui::Context) -> Option<Rc<worker_pool::WorkerPool>> {
    let count = count.unwrap_or_else(worker_pool::default_count);
    if count == 0 {
        return None;
    }
    let ctx = ctx.clone();
    match worker_pool::WorkerPool::spawn(count, move || ctx.request_repaint()) {
        Ok(pool) => Some(Rc::new(pool)),
        Err(e) => {
            log::info!("learning runs in the page: {e}");
            None
        }
    }
}

impl eframe::App for App {
    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        eframe::set_value(storage, KEY, &Saved::of(&self.lab.state));
    }

    /// The panels' colour: the panels then paint no background of their own
    /// (see `panels::unfilled`).
    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        visuals.panel_fill.to_normalized_gamma_f32()
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        let frame_start = now_ms();
        self.lab.res.frames.tick(frame_start);
        let mut arrived = commands::drain();
        arrived.extend(files::take_picked());
        arrived.extend(Self::keys(&ctx));
        self.apply(arrived);
        self.lab.frame(f64::from(ctx.input(|i| i.stable_dt)));
        let asked = self.draw_ui(ui);
        self.apply(asked);
        self.lab.res.frames.work_done(frame_start, now_ms());
        let mut now = report::status(&self.lab);
        now.layout = status::take_layout();
        status::publish(now);
        self.schedule(&ctx);
    }

    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut *self)
    }
}
