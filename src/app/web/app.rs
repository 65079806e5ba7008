//! The eframe app in the page: the [`Shell`] with the browser around it.
//! Before the first frame it restores stored settings, reads the URL and
//! starts the web workers; each frame it hands the shell what arrived
//! (commands, picked files, notes of failed effects), carries out the
//! effects only the browser can, publishes the status and schedules the next frame.

use std::rc::Rc;

use super::page::{location_base, location_search, now_ms};
use super::{commands, files, media, status, worker_pool, zoom};
use crate::app::jobs::WorkerLink;
use crate::app::lab::Lab;
use crate::app::lessons::LessonState;
use crate::app::shell::{FrameEnd, Repaint, Shell};
use crate::app::startup;
use crate::app::state::persist::{KEY, LESSONS_KEY, PREFS_KEY, Saved, SavedPrefs};
use crate::app::state::{Action, Effect, Resources};

/// The app in the page.
pub struct App {
    shell: Shell,
    /// The page's workers, also held by the lab's resources (to set their wake-up).
    workers: Option<Rc<worker_pool::WorkerPool>>,
    /// Notes of effects that failed, applied on the next frame.
    failed: Vec<Action>,
    /// For waking the app from callbacks (file dialog) and copying text.
    ctx: egui::Context,
}

impl App {
    /// Called once by eframe before the first frame: the student's
    /// preferences (stored, else the browser's), stored settings, then the
    /// URL's, then the web workers.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        cc.egui_ctx.add_plugin(super::a11y_plugin::A11yPlugin);
        commands::set_context(cc.egui_ctx.clone());
        let (mut res, error) = Resources::new(now_ms);
        res.base_url = location_base();
        let mut lab = Lab::new(res, error);
        let prefs = cc
            .storage
            .and_then(|s| eframe::get_value::<SavedPrefs>(s, PREFS_KEY));
        startup::prefer(&mut lab, prefs, media::browser_prefs());
        if let Some(saved) = cc.storage.and_then(|s| eframe::get_value::<Saved>(s, KEY)) {
            startup::restore(&mut lab, &saved);
        }
        let stored = cc
            .storage
            .and_then(|s| eframe::get_value::<LessonState>(s, LESSONS_KEY));
        let opened = startup::start(&mut lab, stored, &location_search());
        let workers = start_workers(opened.workers, &cc.egui_ctx);
        lab.set_workers(workers.clone().map(|w| w as Rc<dyn WorkerLink>));
        Self {
            shell: Shell::new(lab),
            workers,
            failed: Vec::new(),
            ctx: cc.egui_ctx.clone(),
        }
    }

    /// The lab (for browser tests).
    pub fn lab(&self) -> &Lab {
        self.shell.lab()
    }

    /// Does what only the browser can; a failure is noted for the next frame.
    fn carry_out(&mut self, effect: Effect) {
        let failed = match effect {
            Effect::Download {
                file_name,
                mime,
                text,
            } => files::download(&file_name, mime, &text)
                .err()
                .map(|e| format!("could not save {file_name}: {e}")),
            Effect::PickFile(purpose) => {
                let ctx = self.ctx.clone();
                files::pick_json(purpose, move || ctx.request_repaint())
                    .err()
                    .map(|e| format!("could not open the file dialog: {e}"))
            }
            Effect::CopyText(text) => {
                self.ctx.copy_text(text);
                None
            }
        };
        if let Some(note) = failed {
            self.failed.push(Action::FileNote(note));
            self.ctx.request_repaint();
        }
    }

    /// Asks for the next frame as the shell wants it.
    fn schedule(&self, end: &FrameEnd) {
        if let Some(pool) = &self.workers {
            pool.set_wake_on_share(!end.draw_less);
        }
        match end.repaint {
            Repaint::Now => self.ctx.request_repaint(),
            Repaint::After(d) => self.ctx.request_repaint_after(d),
            Repaint::OnInput => {}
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
        let lab = self.shell.lab();
        eframe::set_value(storage, KEY, &Saved::of(&lab.state));
        eframe::set_value(storage, LESSONS_KEY, &lab.lessons);
        eframe::set_value(storage, PREFS_KEY, &SavedPrefs::of(&lab.res.prefs));
    }

    /// The browser zooms for Ctrl+wheel and a trackpad's pinch; egui must not too.
    fn raw_input_hook(&mut self, _ctx: &egui::Context, raw_input: &mut egui::RawInput) {
        zoom::keep_from_egui(raw_input);
    }

    /// The panels' colour: the regions paint no background of their own, so
    /// no second full-size layer is painted each frame (on software rendering,
    /// without a GPU, a large share of the frame).
    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        visuals.panel_fill.to_normalized_gamma_f32()
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let mut arrived = commands::drain();
        arrived.extend(files::take_picked());
        arrived.append(&mut self.failed);
        if !arrived.is_empty() {
            super::a11y_plugin::tree_next_frame();
        }
        let end = self.shell.frame_ui(ui, arrived);
        super::a11y_plugin::announce(&end.announcements);
        for effect in end.effects.iter().cloned() {
            self.carry_out(effect);
        }
        let mut now = self.shell.status();
        now.zoom_factor = self.ctx.zoom_factor();
        status::publish(now, &mut self.shell);
        self.schedule(&end);
    }

    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut *self)
    }
}
