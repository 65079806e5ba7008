//! The page's UI around the [`Lab`], on every target: each frame it turns
//! what arrived (commands, picked files, keys) into actions, runs the lab's
//! frame, draws the panels and views, and applies what they asked for. What
//! only a browser can do comes back as [`Effect`]s in the [`FrameEnd`] for
//! the host (the page's `web::App`, or a native test) to carry out. The shell
//! changes the lab only through [`Action`]s and the lab's frame methods.

pub mod announce;
mod frame_end;
mod keys;
mod regions;
mod still;
pub mod zoom;

pub use frame_end::{FAST_FRAME_INTERVAL, FrameEnd, Repaint};

use regions::{egui_rect, region_ui, touch_sized};

use crate::app::lab::Lab;
use crate::app::layout::{self, Plan, Want};
use crate::app::lessons::{LAB_PLOTS, Mode, Plot};
use crate::app::panels::{
    LearnFigures, ResetAllButton, TopBar, keys_ui, lesson_ui, notice_strip_ui, playback_bar_ui,
    side_panel_ui, teacher_notes_ui,
};
use crate::app::record::{Recorder, UiOut};
use crate::app::report;
use crate::app::shown::Shown;
use crate::app::state::{Action, Drawn};
use crate::app::views::{PlotArea, WalkerViewOptions, theme, walker_ui};

/// The page's UI.
pub struct Shell {
    lab: Lab,
    /// The learning run's figures on screen (the lab's controls or the lesson).
    learn_figures: Shown<LearnFigures>,
    top: TopBar,
    reset_all: ResetAllButton,
    plots: PlotArea,
    /// On a narrow screen, the lab's controls sheet is open.
    sheet_open: bool,
    /// The plots on screen, as last told to the lab.
    plots_told: Vec<Plot>,
    /// What the last frame drew (the diagnostics show it).
    last_drawn: Drawn,
    /// Our visuals are on the egui context.
    theme_installed: bool,
    /// A touch screen's pinch.
    pinch: zoom::PinchZoom,
    /// This frame's requests and records.
    out: UiOut,
    /// Said at the end of the next frame ([`FrameEnd::announcements`]).
    announcements: Vec<String>,
    /// What the last frame showed of the events the live region says.
    watch: announce::Watch,
    /// The regions' last drawings, repainted while nobody uses them.
    still: still::StillRegions,
    /// The UI asked for actions in the last frame (applied after it was drawn).
    asked_before: bool,
    /// What ran at the end of the last frame ([`Lab::busy_parts`]).
    busy_before: [bool; 8],
    /// What runs changed in the last frame, after its regions were drawn:
    /// the next frame draws them whole.
    work_changed: bool,
}

impl Shell {
    /// The UI of `lab`.
    pub fn new(lab: Lab) -> Self {
        Self {
            watch: announce::Watch::of(&lab),
            lab,
            learn_figures: Shown::default(),
            top: TopBar::default(),
            reset_all: ResetAllButton::default(),
            plots: PlotArea::default(),
            sheet_open: false,
            plots_told: Vec::new(),
            last_drawn: Drawn::default(),
            theme_installed: false,
            pinch: zoom::PinchZoom::default(),
            out: UiOut::default(),
            announcements: Vec::new(),
            still: still::StillRegions::default(),
            asked_before: false,
            busy_before: [false; 8],
            work_changed: false,
        }
    }

    /// Has `text` said by a screen reader at the end of this frame (or the next).
    pub fn announce(&mut self, text: impl Into<String>) {
        self.announcements.push(text.into());
    }

    /// The lab.
    pub fn lab(&self) -> &Lab {
        &self.lab
    }

    /// The last frame's records for `lcl_status()`.
    pub fn records(&self) -> &Recorder {
        &self.out.rec
    }

    /// Hands the last frame's records to `published` (swapped, so no frame allocates).
    pub fn swap_records(&mut self, published: &mut Recorder) {
        std::mem::swap(&mut self.out.rec, published);
    }

    /// One frame in `ui`: `arrived` (commands, files, the host's notes) and
    /// the keys applied, the lab's frame, the UI drawn and its requests applied.
    pub fn frame_ui(&mut self, ui: &mut egui::Ui, mut arrived: Vec<Action>) -> FrameEnd {
        let clock = self.lab.res.clock;
        let frame_start = clock();
        self.lab.frame_started(frame_start);
        self.out.rec.clear();
        self.out.actions.clear();
        let ctx = ui.ctx().clone();
        arrived.extend(keys::key_actions(
            &ctx,
            &self.lab,
            &mut self.top,
            &mut self.plots,
        ));
        let acted = self.asked_before || self.work_changed || !arrived.is_empty();
        let still = (self.still).frame(&ctx, crate::app::a11y::is_tree_frame(&ctx), acted);
        let t = clock();
        let mut effects = self.lab.apply_all(arrived);
        self.out.rec.time("apply", clock() - t);
        self.show_theme(ui);
        self.pinch.frame(&ctx);
        let t = clock();
        self.lab.frame(f64::from(ctx.input(|i| i.stable_dt)));
        self.out.rec.time("lab_frame", clock() - t);
        self.out.rec.time("lab_walker", self.lab.res.frame_ms[0]);
        self.out.rec.time("lab_jobs", self.lab.res.frame_ms[1]);
        self.draw_ui(ui, still);
        self.last_drawn = self.out.rec.drawn;
        let asked = std::mem::take(&mut self.out.actions);
        self.asked_before = !asked.is_empty();
        effects.extend(self.lab.apply_all(asked));
        let said = self.watch.changes(&self.lab);
        self.announcements.extend(said);
        if theme::egui_theme(self.lab.res.prefs.theme) != ctx.theme() {
            // A theme asked for in this frame shows from the next one.
            ctx.request_repaint();
        }
        self.lab.frame_done(frame_start, clock());
        let busy = self.lab.busy_parts();
        self.work_changed = busy != std::mem::replace(&mut self.busy_before, busy);
        let (mut repaint, draw_less) = self.schedule();
        if self.work_changed && repaint == Repaint::OnInput {
            // A job ended in this frame, after the regions were drawn: one
            // more frame shows its result, e.g. a scan's progress bar gone.
            repaint = Repaint::Now;
        }
        FrameEnd {
            effects,
            repaint,
            draw_less,
            announcements: std::mem::take(&mut self.announcements),
        }
    }

    /// The lab's theme on egui, from this frame on (a change asks for the next frame).
    fn show_theme(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        if theme::apply(&ctx, self.lab.res.prefs.theme, &mut self.theme_installed) {
            ui.set_style(ctx.global_style());
            ctx.request_repaint();
        }
    }

    /// The status of the lab and this frame's records, for `lcl_status()`.
    pub fn status(&self) -> crate::app::state::Status {
        report::status(&self.lab)
    }

    /// The layout for this frame.
    fn plan(&self, ui: &egui::Ui) -> Plan {
        let screen = ui.max_rect();
        layout::plan(&Want {
            width: screen.width(),
            height: screen.height(),
            mode: self.lab.lessons.mode,
            plots: self.plot_list(),
            first_plot: self.plots.first,
            sheet_open: self.sheet_open,
        })
    }

    /// The pictures of the open lesson, or of the lab.
    fn plot_list(&self) -> &'static [Plot] {
        match self.lab.lessons.mode {
            Mode::Lessons => self.lab.lessons.lesson().plots,
            Mode::Lab => &LAB_PLOTS[..],
        }
    }

    /// Draws every region of the layout into `self.out`; `still` says
    /// whether the bars, tabs, lesson and controls may repaint their last drawing.
    fn draw_ui(&mut self, ui: &mut egui::Ui, still: still::StillFrame) {
        let plan = self.plan(ui);
        let plot_list = self.plot_list();
        touch_sized(ui, plan.narrow);
        let shown: Vec<Plot> = plan.plots.iter().map(|(p, _)| *p).collect();
        if shown != self.plots_told {
            self.out.send(Action::PlotsShown(shown.clone()));
            self.plots_told.clone_from(&shown);
        }
        let clock = self.lab.res.clock;
        let (lab, out, kept) = (&self.lab, &mut self.out, &mut self.still);
        region_ui(ui, out, clock, plan.top_bar, "top_bar", |ui, out| {
            kept.region_ui(ui, out, still, "top_bar", |ui, out| {
                let sheet =
                    (plan.narrow && lab.lessons.mode == Mode::Lab).then_some(&mut self.sheet_open);
                self.top.ui(ui, lab, sheet, out);
            });
        });
        region_ui(
            ui,
            out,
            clock,
            plan.bottom_bar,
            "playback_bar",
            |ui, out| {
                kept.region_ui(ui, out, still, "playback_bar", |ui, out| {
                    playback_bar_ui(ui, lab, &mut self.reset_all, plan.speed_in_bar, out);
                });
            },
        );
        // The speed slider goes with the lesson or the controls where the bar has no room.
        let with_speed = !plan.speed_in_bar;
        if let Some(r) = plan.lesson {
            region_ui(ui, out, clock, r, "lesson", |ui, out| {
                kept.region_ui(ui, out, still, "lesson", |ui, out| {
                    lesson_ui(ui, lab, with_speed, &mut self.learn_figures, out);
                });
            });
        }
        if let Some(r) = plan.controls {
            let drawn = &self.last_drawn;
            region_ui(ui, out, clock, r, "controls", |ui, out| {
                kept.region_ui(ui, out, still, "controls", |ui, out| {
                    side_panel_ui(ui, lab, with_speed, &mut self.learn_figures, drawn, out);
                });
            });
        }
        region_ui(ui, out, clock, plan.walker, "walker", |ui, out| {
            notice_strip_ui(ui, lab, out);
            let v = lab.state.walker_view;
            let options = WalkerViewOptions {
                mark_angles: v.mark_angles,
                exaggerate_slope: v.exaggerate_slope,
            };
            walker_ui(ui, &lab.state.walker, report::controller_name(lab), options);
        });
        if let Some(r) = plan.tabs {
            region_ui(ui, out, clock, r, "plot_tabs", |ui, out| {
                kept.region_ui(ui, out, still, "plot_tabs", |ui, out| {
                    self.plots.tabs_ui(ui, plot_list, plan.plots.len(), out);
                });
            });
        }
        let (lab, out) = (&self.lab, &mut self.out);
        for (plot, r) in &plan.plots {
            region_ui(ui, out, clock, *r, plot.layout_name(), |ui, out| {
                self.plots.plot_ui(ui, *plot, lab, out);
            });
        }
        if let (Some(first), Some(last)) = (plan.plots.first(), plan.plots.last()) {
            let (first, last) = (first.1, last.1);
            let all = layout::Rect::new(first.x, first.y, last.right() - first.x, first.h);
            out.rec.rect("plots", egui_rect(all));
        }
        keys_ui(ui.ctx(), &mut self.top.help_open);
        teacher_notes_ui(ui.ctx(), &mut self.top.notes_open);
    }

    /// When to draw next: now while something runs, later in "learn fast,
    /// draw less" with web workers (10 frames/s leave the CPU to them).
    fn schedule(&self) -> (Repaint, bool) {
        let s = &self.lab.state;
        let draw_less = s.learning.settings.fast
            && s.learning
                .job
                .as_ref()
                .is_some_and(|l| l.workers() > 0 && l.is_running());
        let repaint = if draw_less {
            Repaint::After(FAST_FRAME_INTERVAL)
        } else if self.lab.is_busy() {
            Repaint::Now
        } else {
            Repaint::OnInput
        };
        (repaint, draw_less)
    }
}
