//! The eframe app: the [`Lab`] drawn in the browser. Each frame it turns what
//! arrived (commands, picked files, keys) into actions, runs the lab's frame,
//! draws the panels and views, applies what they asked for, carries out the
//! effects only the browser can (downloads, the file dialog, the clipboard),
//! and publishes the status.

use std::rc::Rc;

mod keys;
mod regions;

use regions::{egui_rect, region_ui, touch_sized};

use crate::app::jobs::WorkerLink;
use crate::app::lab::Lab;
use crate::app::layout::{self, Plan, Want};
use crate::app::lessons::{LAB_PLOTS, LessonState, Mode, Plot};
use crate::app::panels::{
    LearnFigures, ResetAllButton, TopBar, keys_ui, lesson_ui, notice_strip_ui, playback_bar_ui,
    side_panel_ui, teacher_notes_ui,
};
use crate::app::shown::Shown;
use crate::app::state::persist::{KEY, LESSONS_KEY, Saved};
use crate::app::state::{Action, Drawn, Effect, Resources};
use crate::app::views::{PlotArea, WalkerViewOptions, walker_ui};
use crate::app::web::page::{location_base, location_search, now_ms};
use crate::app::web::{commands, files, status, worker_pool};
use crate::app::{report, startup};

/// Frame interval of "learn fast, draw less" while web workers learn.
const FAST_FRAME_INTERVAL: std::time::Duration = std::time::Duration::from_millis(100);

/// The app in the page.
pub struct App {
    lab: Lab,
    /// The learning run's figures on screen (the lab's controls or the lesson).
    learn_figures: Shown<LearnFigures>,
    top: TopBar,
    reset_all: ResetAllButton,
    plots: PlotArea,
    /// On a narrow screen, the lab's controls sheet is open.
    sheet_open: bool,
    /// The plots' overlay has more slices to build or scan.
    overlay_working: bool,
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
            startup::restore(&mut lab, &saved);
        }
        let stored = cc
            .storage
            .and_then(|s| eframe::get_value::<LessonState>(s, LESSONS_KEY));
        let opened = startup::start(&mut lab, stored, &location_search());
        let workers = start_workers(opened.workers, &cc.egui_ctx);
        lab.res.workers = workers.clone().map(|w| w as Rc<dyn WorkerLink>);
        Self {
            lab,
            learn_figures: Shown::default(),
            top: TopBar::default(),
            reset_all: ResetAllButton::default(),
            plots: PlotArea::default(),
            sheet_open: false,
            overlay_working: false,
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

    /// The layout for this frame.
    fn plan(&self, ui: &egui::Ui) -> Plan {
        let screen = ui.max_rect();
        let plots = match self.lab.lessons.mode {
            Mode::Lessons => self.lab.lessons.lesson().plots,
            Mode::Lab => &LAB_PLOTS[..],
        };
        layout::plan(&Want {
            width: screen.width(),
            height: screen.height(),
            mode: self.lab.lessons.mode,
            plots,
            first_plot: self.plots.first,
            sheet_open: self.sheet_open,
        })
    }

    /// Draws every region of the layout; returns what they asked for.
    fn draw_ui(&mut self, ui: &mut egui::Ui) -> Vec<Action> {
        let mut actions = Vec::new();
        let plan = self.plan(ui);
        touch_sized(ui, plan.narrow);
        self.lab.res.cycle_shown = plan
            .plots
            .iter()
            .any(|(p, _)| matches!(p, Plot::Portrait | Plot::ReturnMap));
        let lab = &self.lab;
        region_ui(ui, plan.top_bar, "top_bar", |ui| {
            let sheet =
                (plan.narrow && lab.lessons.mode == Mode::Lab).then_some(&mut self.sheet_open);
            self.top.ui(ui, lab, sheet, &mut actions);
        });
        region_ui(ui, plan.bottom_bar, "playback_bar", |ui| {
            playback_bar_ui(
                ui,
                lab,
                &mut self.reset_all,
                plan.speed_in_bar,
                &mut actions,
            );
        });
        // The speed slider goes with the lesson or the controls where the bar has no room.
        let with_speed = !plan.speed_in_bar;
        if let Some(r) = plan.lesson {
            region_ui(ui, r, "lesson", |ui| {
                lesson_ui(ui, lab, with_speed, &mut self.learn_figures, &mut actions)
            });
        }
        if let Some(r) = plan.controls {
            region_ui(ui, r, "controls", |ui| {
                side_panel_ui(ui, lab, with_speed, &mut self.learn_figures, &mut actions);
            });
        }
        region_ui(ui, plan.walker, "walker", |ui| {
            notice_strip_ui(ui, lab, &mut actions);
            let v = lab.state.walker_view;
            let options = WalkerViewOptions {
                mark_angles: v.mark_angles,
                exaggerate_slope: v.exaggerate_slope,
            };
            walker_ui(ui, &lab.state.walker, report::controller_name(lab), options);
        });
        let mut drawn = Drawn::default();
        if let Some(r) = plan.tabs {
            let plots = match lab.lessons.mode {
                Mode::Lessons => lab.lessons.lesson().plots,
                Mode::Lab => &LAB_PLOTS[..],
            };
            region_ui(ui, r, "plot_tabs", |ui| self.plots.tabs_ui(ui, plots));
        }
        let shown: Vec<Plot> = plan.plots.iter().map(|(p, _)| *p).collect();
        let t = now_ms();
        self.overlay_working = self.plots.prepare(&self.lab, &shown);
        status::record_time("overlay", now_ms() - t);
        let lab = &self.lab;
        for (plot, r) in &plan.plots {
            region_ui(ui, *r, plot.layout_name(), |ui| {
                self.plots.plot_ui(ui, *plot, lab, &mut actions, &mut drawn);
            });
        }
        if !plan.plots.is_empty() {
            let first = plan.plots[0].1;
            let last = plan.plots[plan.plots.len() - 1].1;
            let all = layout::Rect::new(first.x, first.y, last.right() - first.x, first.h);
            status::record_rect("plots", egui_rect(all));
        }
        keys_ui(ui.ctx(), &mut self.top.help_open);
        teacher_notes_ui(ui.ctx(), &mut self.top.notes_open);
        self.lab.res.drawn = drawn;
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
        } else if self.lab.is_busy() || self.overlay_working {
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
        eframe::set_value(storage, LESSONS_KEY, &self.lab.lessons);
    }

    /// The panels' colour: the regions paint no background of their own, so
    /// no second full-size layer is painted each frame (on software rendering,
    /// without a GPU, a large share of the frame).
    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        visuals.panel_fill.to_normalized_gamma_f32()
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        let frame_start = now_ms();
        self.lab.res.frames.tick(frame_start);
        let mut arrived = commands::drain();
        arrived.extend(files::take_picked());
        arrived.extend(keys::key_actions(
            &ctx,
            &self.lab,
            &mut self.top,
            &mut self.plots,
        ));
        let t = now_ms();
        self.apply(arrived);
        status::record_time("apply", now_ms() - t);
        let t = now_ms();
        self.lab.frame(f64::from(ctx.input(|i| i.stable_dt)));
        status::record_time("lab_frame", now_ms() - t);
        status::record_time("lab_walker", self.lab.res.frame_ms[0]);
        status::record_time("lab_jobs", self.lab.res.frame_ms[1]);
        let asked = self.draw_ui(ui);
        self.apply(asked);
        self.lab.res.frames.work_done(frame_start, now_ms());
        status::publish(report::status(&self.lab));
        self.schedule(&ctx);
    }

    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut *self)
    }
}
