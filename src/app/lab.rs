//! The app's logic without its pictures: the [`AppState`], the [`Resources`]
//! that outlive a reset, [`Lab::apply`] (the one way to change the state) and
//! [`Lab::frame`] (the work of one frame). Plain Rust, tested natively; the
//! browser shell draws it and turns clicks, keys, commands and files into actions.

use crate::app::describe::tables;
use crate::app::jobs::ControlRef;
use crate::app::lessons::{LESSON_COUNT, LessonState, Mode, Plot};
use crate::app::state::{self, Action, AppState, Effect, Resources, share};
use crate::app::update::{files, fit, learning, lessons, model, resets, schedule};
use crate::model::State;

/// The app's state and resources.
#[derive(Debug)]
pub struct Lab {
    /// What "reset all" clears.
    pub state: AppState,
    /// What it keeps.
    pub res: Resources,
    /// Lessons or lab, the open lesson, the tasks done (kept across "reset all").
    pub lessons: LessonState,
}

impl Lab {
    /// A fresh lab on `res`; `error` is a start-up error to show.
    pub fn new(res: Resources, error: Option<String>) -> Self {
        let mut lab = Self {
            state: AppState::default(),
            res,
            lessons: LessonState::default(),
        };
        lab.state.notes.error = error;
        lab
    }

    /// Applies `a` after checking its values (an out-of-range value becomes
    /// the error, and nothing changes); returns what only the browser can do.
    /// One arm per action, no catch-all: a new action that nobody handles
    /// does not compile.
    pub fn apply(&mut self, a: Action) -> Vec<Effect> {
        if let Err(e) = state::check(&a) {
            self.state.notes.error = Some(e);
            return Vec::new();
        }
        let mut effects = Vec::new();
        let (s, res) = (&mut self.state, &self.res);
        match a {
            Action::SetModel { slope, foot_mass } => model::set_model(s, res, slope, foot_mass),
            Action::Preset(case) => model::preset(s, res, case),
            Action::TogglePlay => s.playback.toggle(),
            Action::SetSpeed(v) => s.playback.speed = v,
            Action::OneStride => s.walker.one_stride(),
            Action::ResetWalker => reset_walker(s),
            Action::Push => s.walker.push(s.push_kind, s.push),
            Action::SetPush(v) => s.push = v,
            Action::SetPushKind(kind) => s.push_kind = kind,
            Action::VirtualGravity => resets::go_virtual_gravity(s),
            Action::SetVirtualSlope(v) => resets::set_virtual_slope(s, v),
            Action::SetForm(form) => s.policy.form = form,
            Action::Fit => fit::start_fit_unless_running(s, res),
            Action::Refit => fit::refit(s, res),
            Action::Passive => resets::go_passive(s),
            Action::ResetPolicy => resets::reset_policy(s),
            Action::Learn => learning::start_learning(s, res),
            Action::LearnHere => learning::learn_here(s, res),
            Action::Pause => learning::pause(s),
            Action::ToggleLearn => learning::toggle(s, res),
            Action::OneIteration => learning::one_iteration(s, res),
            Action::SetVariance(v) => s.learning.settings.set_variance(v),
            Action::SetLearnSettings(l) => s.learning.settings = l,
            Action::SetFast(fast) => s.learning.settings.fast = fast,
            Action::SetSeed(seed) => s.learning.settings.seed = seed,
            Action::DismissModelChange => s.notes.model_change = None,
            Action::DismissNotice => s.notes.notice = None,
            Action::FileNote(note) => s.notes.file_note = Some(note),
            Action::AnalyseGait => s.gait.analyse(*s.walker.params()),
            Action::StartBifurcation => s.gait.start_bifurcation(*s.walker.params()),
            Action::MeasureTable => measure_table(s),
            Action::SetLayers(layers) => s.layers = layers,
            Action::ExportPolicy => effects.extend(files::export_policy(s)),
            Action::ExportCurve { csv } => effects.extend(files::export_curve(s, csv)),
            Action::Import(purpose) => effects.push(Effect::PickFile(purpose)),
            Action::FileOpened {
                purpose,
                name,
                bytes,
            } => files::file_opened(s, purpose, &name, &bytes),
            Action::ExportRunCurve { run, csv } => {
                effects.extend(files::export_run_curve(s, run, csv));
            }
            Action::ExportRunPolicy(i) => effects.extend(files::export_run_policy(s, i)),
            Action::UseRunPolicy(i) => files::use_run_policy(s, i),
            Action::RemoveRun(i) => s.learning.runs.remove(i),
            Action::CopyShareLink => effects.push(self.copy_share_link()),
            Action::SetMode(mode) => self.set_mode(mode),
            Action::SetLesson(i) => self.set_lesson(i),
            Action::LessonNext => self.lesson_next(),
            Action::LessonPrev => self.lesson_prev(),
            Action::StartFrom(x) => lessons::start_from(s, &mut self.lessons, x),
            Action::StartFromBasin(x) => lessons::start_from_basin(s, res, &mut self.lessons, x),
            Action::Predict(i) => lessons::predict(s, &mut self.lessons, i),
            Action::ScanBasin => lessons::scan_basin(s, res),
            Action::SetWalkerView(v) => s.walker_view = v,
            Action::SetPortraitSwing(swing) => s.portrait_swing = swing,
            Action::PlotsShown(plots) => self.res.plots_shown = plots,
            Action::ResetAll => self.reset_all(),
            Action::SetTheme(theme) => self.res.prefs.theme = theme,
            Action::SetReducedMotion(reduced) => self.set_reduced_motion(reduced),
            Action::ExportPlotData(plot) => effects.extend(self.export_plot_data(plot)),
        }
        effects
    }

    /// Lessons or the lab; opening the lessons opens the lesson where the student was.
    fn set_mode(&mut self, mode: Mode) {
        self.lessons.mode = mode;
        if mode == Mode::Lessons {
            self.apply(Action::SetLesson(self.lessons.index));
        }
    }

    /// Opens lesson `i` with its scenario (in lessons mode); with reduced
    /// motion the walker keeps still until Play.
    fn set_lesson(&mut self, i: usize) {
        self.lessons.index = i;
        self.lessons.progress = Default::default();
        if self.lessons.mode == Mode::Lessons {
            let lesson = self.lessons.lesson();
            let mut setup = lessons::scenario(lesson, &self.state);
            if self.res.prefs.reduced_motion {
                setup.retain(|a| *a != Action::TogglePlay);
            }
            self.apply_all(setup);
            let extras = lessons::lesson_extras(lesson, &self.state, &self.res);
            self.apply_all(extras);
        }
    }

    /// The next lesson; the end of the track points to the Lab.
    fn lesson_next(&mut self) {
        if self.lessons.index + 1 < LESSON_COUNT {
            self.apply(Action::SetLesson(self.lessons.index + 1));
        } else {
            self.apply(Action::SetMode(Mode::Lab));
        }
    }

    /// The previous lesson, if there is one.
    fn lesson_prev(&mut self) {
        if self.lessons.index > 0 {
            self.apply(Action::SetLesson(self.lessons.index - 1));
        }
    }

    /// Everything back to a fresh page's state; a fresh lesson, the same one
    /// (the tasks done are kept).
    fn reset_all(&mut self) {
        self.state = AppState::default();
        self.set_reduced_motion(self.res.prefs.reduced_motion);
        if self.lessons.mode == Mode::Lessons {
            self.apply(Action::SetLesson(self.lessons.index));
        }
    }

    /// Reduced motion on or off; on, the walker stops until Play.
    fn set_reduced_motion(&mut self, reduced: bool) {
        self.res.prefs.reduced_motion = reduced;
        if reduced {
            self.state.playback.playing = false;
        }
    }

    /// The data `plot` draws as a CSV download (the learning curve's own
    /// file for the learning plot); the file note says what was saved or why not.
    fn export_plot_data(&mut self, plot: Plot) -> Option<Effect> {
        if plot == Plot::Learning {
            return files::export_curve(&mut self.state, true);
        }
        match tables::table(plot, &self.state, &self.res, &self.lessons) {
            Ok(t) => {
                let note = format!("saved {} ({} bytes)", t.file_name, t.text.len());
                self.state.notes.file_note = Some(note);
                Some(Effect::Download {
                    file_name: t.file_name,
                    mime: "text/csv",
                    text: t.text,
                })
            }
            Err(why) => {
                self.state.notes.file_note = Some(why);
                None
            }
        }
    }

    /// The share link, shown and offered to the clipboard.
    fn copy_share_link(&mut self) -> Effect {
        let link = self.share_url();
        self.state.notes.share_link = Some(link.clone());
        Effect::CopyText(link)
    }

    /// Applies every action of `actions`, in order; returns their effects.
    pub fn apply_all(&mut self, actions: impl IntoIterator<Item = Action>) -> Vec<Effect> {
        actions.into_iter().flat_map(|a| self.apply(a)).collect()
    }

    /// One frame's work, `dt_s` seconds of wall time after the last: the
    /// model-change check, the walker's playback, and a slice of fitting,
    /// learning and the bifurcation diagram.
    pub fn frame(&mut self, dt_s: f64) {
        let (s, res) = (&mut self.state, &mut self.res);
        let clock = res.clock;
        let t0 = clock();
        model::check_model_change(s);
        s.walker.advance(s.playback.sim_dt(dt_s));
        let t1 = clock();
        schedule::run_jobs(s, res, &self.lessons);
        let t2 = clock();
        res.frame_ms = [t1 - t0, t2 - t1];
        lessons::keep_walking(s, &self.lessons);
        lessons::observe(&mut self.lessons, &self.state, self.res.clock);
    }

    /// The web workers learning runs on (set once, before the first frame).
    pub fn set_workers(&mut self, workers: Option<std::rc::Rc<dyn crate::app::jobs::WorkerLink>>) {
        self.res.workers = workers;
    }

    /// Notes that a frame started at `now_ms` (the frame statistics).
    pub fn frame_started(&mut self, now_ms: f64) {
        self.res.frames.tick(now_ms);
    }

    /// Notes that the frame that started at `start_ms` ended its work at `end_ms`.
    pub fn frame_done(&mut self, start_ms: f64, end_ms: f64) {
        self.res.frames.work_done(start_ms, end_ms);
    }

    /// True while something runs that needs the next frame soon.
    pub fn is_busy(&self) -> bool {
        self.busy_parts().iter().any(|b| *b)
    }

    /// What runs: playback, the fit, learning, the bifurcation diagram, the
    /// basin scan, the cycle, the attractor, the shown overlay. A change
    /// shows in the panels (a figure's progress gives way to its result).
    pub fn busy_parts(&self) -> [bool; 8] {
        let s = &self.state;
        [
            s.playback.playing,
            s.policy.fit.is_some(),
            s.learning.job.as_ref().is_some_and(|l| l.is_busy()),
            s.gait.bifurcation.as_ref().is_some_and(|b| b.is_running()),
            s.scan.is_some(),
            s.cycle.is_working(),
            s.attractor.is_working(),
            s.overlay.is_working() && schedule::overlay_shown(&self.res),
        ]
    }

    /// The share link of the current settings: the open lesson in lessons
    /// mode, every setting in the lab.
    pub fn share_url(&self) -> String {
        match self.lessons.mode {
            Mode::Lessons => format!("{}?lesson={}", self.res.base_url, self.lessons.index),
            Mode::Lab => share::share_url(&self.state, &self.res.base_url) + "&mode=lab",
        }
    }
}

/// The walker back to x0 whatever start was chosen, so a fall never sticks.
fn reset_walker(s: &mut AppState) {
    if let Err(e) = s.walker.start_from(State::THESIS_X0) {
        s.notes.error = Some(e);
    }
}

/// Measures Table 1's criteria of the walker's controller: its policy or virtual gravity.
fn measure_table(s: &mut AppState) {
    let learned = s.learning.job.is_some();
    let case = state::case_of(s.walker.params());
    match s.walker.control() {
        ControlRef::Policy(p) => s.table.measure(s.walker.model(), case, p, learned),
        ControlRef::VirtualGravity(v) => s.table.measure_virtual_gravity(s.walker.model(), case, v),
        ControlRef::Passive => {}
    }
}
