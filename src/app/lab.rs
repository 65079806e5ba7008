//! The app's logic without its pictures: the [`AppState`], the [`Resources`]
//! that outlive a reset, [`Lab::apply`] (the one way to change the state) and
//! [`Lab::frame`] (the work of one frame). Plain Rust, tested natively; the
//! browser shell draws it and turns clicks, keys, commands and files into actions.

use crate::app::jobs::ControlRef;
use crate::app::lessons::{LESSON_COUNT, LessonState, Mode};
use crate::app::state::{self, Action, AppState, Effect, Resources, share};
use crate::app::update::{files, fit, learning, lessons, model, resets};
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
    pub fn apply(&mut self, a: Action) -> Vec<Effect> {
        if let Err(e) = state::check(&a) {
            self.state.notes.error = Some(e);
            return Vec::new();
        }
        match a {
            Action::SetModel { .. }
            | Action::Preset(_)
            | Action::TogglePlay
            | Action::SetSpeed(_)
            | Action::OneStride
            | Action::ResetWalker
            | Action::Push
            | Action::SetPush(_)
            | Action::SetPushKind(_)
            | Action::VirtualGravity
            | Action::SetVirtualSlope(_) => self.apply_walker(a),
            Action::ExportPolicy
            | Action::ExportCurve { .. }
            | Action::Import(_)
            | Action::FileOpened { .. }
            | Action::ExportRunCurve { .. }
            | Action::ExportRunPolicy(_)
            | Action::UseRunPolicy(_)
            | Action::RemoveRun(_)
            | Action::CopyShareLink => return self.apply_files(a),
            Action::SetMode(_)
            | Action::SetLesson(_)
            | Action::LessonNext
            | Action::LessonPrev
            | Action::StartFrom(_)
            | Action::StartFromBasin(_)
            | Action::Predict(_)
            | Action::ScanBasin
            | Action::SetWalkerView(_)
            | Action::SetPortraitSwing(_)
            | Action::ResetAll => self.apply_lessons(a),
            _ => self.apply_policy(a),
        }
        Vec::new()
    }

    /// The model, the walker and its playback.
    fn apply_walker(&mut self, a: Action) {
        let (s, res) = (&mut self.state, &self.res);
        match a {
            Action::SetModel { slope, foot_mass } => model::set_model(s, res, slope, foot_mass),
            Action::Preset(case) => model::preset(s, res, case),
            Action::TogglePlay => s.playback.toggle(),
            Action::SetSpeed(v) => s.playback.speed = v,
            Action::OneStride => s.walker.one_stride(),
            Action::ResetWalker => {
                // Back to x0 whatever start was chosen, so a fall never sticks.
                if let Err(e) = s.walker.start_from(State::THESIS_X0) {
                    s.notes.error = Some(e);
                }
            }
            Action::Push => s.walker.push(s.push_kind, s.push),
            Action::SetPushKind(kind) => s.push_kind = kind,
            Action::VirtualGravity => resets::go_virtual_gravity(s),
            Action::SetVirtualSlope(v) => resets::set_virtual_slope(s, v),
            Action::SetPush(v) => s.push = v,
            _ => {}
        }
    }

    /// The controller, learning, analysis and notices.
    fn apply_policy(&mut self, a: Action) {
        let (s, res) = (&mut self.state, &self.res);
        match a {
            Action::SetForm(form) => s.policy.form = form,
            Action::Fit if s.policy.fit.is_none() => fit::start_fit(s, res),
            Action::Refit => {
                s.notes.model_change = None;
                fit::start_fit(s, res);
            }
            Action::Passive => resets::go_passive(s),
            Action::ResetPolicy => resets::reset_policy(s),
            Action::Learn => learning::start_learning(s, res),
            Action::LearnHere => {
                s.notes.model_change = None;
                learning::start_learning(s, res);
            }
            Action::Pause => learning::pause(s),
            Action::ToggleLearn => learning::toggle(s, res),
            Action::OneIteration => learning::one_iteration(s, res),
            Action::SetVariance(v) => s.learning.settings.set_variance(v),
            Action::SetLearnSettings(l) => s.learning.settings = l,
            Action::SetFast(fast) => s.learning.settings.fast = fast,
            Action::SetSeed(seed) => s.learning.settings.seed = seed,
            Action::DismissModelChange => s.notes.model_change = None,
            Action::DismissNotice => s.notes.notice = None,
            Action::AnalyseGait => s.gait.analyse(*s.walker.params()),
            Action::StartBifurcation => {
                s.gait.bifurcation = Some(crate::app::jobs::Bifurcation::start(*s.walker.params()));
            }
            Action::MeasureTable => measure_table(s),
            Action::SetLayers(layers) => s.layers = layers,
            _ => {}
        }
    }

    /// Lessons, the lab, and what the lessons' pictures need.
    fn apply_lessons(&mut self, a: Action) {
        let (s, res) = (&mut self.state, &self.res);
        match a {
            Action::SetMode(mode) => {
                self.lessons.mode = mode;
                if mode == Mode::Lessons {
                    self.apply(Action::SetLesson(self.lessons.index));
                }
            }
            Action::SetLesson(i) => {
                self.lessons.index = i;
                self.lessons.progress = Default::default();
                if self.lessons.mode == Mode::Lessons {
                    let lesson = self.lessons.lesson();
                    let setup = lessons::scenario(lesson, &self.state);
                    self.apply_all(setup);
                    let extras = lessons::lesson_extras(lesson, &self.state, &self.res);
                    self.apply_all(extras);
                }
            }
            Action::LessonNext if self.lessons.index + 1 < LESSON_COUNT => {
                self.apply(Action::SetLesson(self.lessons.index + 1));
            }
            // The end of the track points to the Lab.
            Action::LessonNext => {
                self.apply(Action::SetMode(Mode::Lab));
            }
            Action::LessonPrev if self.lessons.index > 0 => {
                self.apply(Action::SetLesson(self.lessons.index - 1));
            }
            Action::StartFrom(x) => lessons::start_from(s, &mut self.lessons, x),
            Action::StartFromBasin(x) => lessons::start_from_basin(s, res, &mut self.lessons, x),
            Action::Predict(i) => lessons::predict(s, &mut self.lessons, i),
            Action::ScanBasin => lessons::scan_basin(s, res),
            Action::SetWalkerView(v) => s.walker_view = v,
            Action::SetPortraitSwing(swing) => s.portrait_swing = swing,
            Action::ResetAll => {
                self.state = AppState::default();
                // A fresh lesson, the same one: the tasks done are kept.
                if self.lessons.mode == Mode::Lessons {
                    self.apply(Action::SetLesson(self.lessons.index));
                }
            }
            _ => {}
        }
    }

    /// Files, downloads and the share link.
    fn apply_files(&mut self, a: Action) -> Vec<Effect> {
        let s = &mut self.state;
        let effect = match a {
            Action::ExportPolicy => files::export_policy(s),
            Action::ExportCurve { csv } => files::export_curve(s, csv),
            Action::Import(purpose) => Some(Effect::PickFile(purpose)),
            Action::FileOpened {
                purpose,
                name,
                bytes,
            } => {
                files::file_opened(s, purpose, &name, &bytes);
                None
            }
            Action::ExportRunCurve { run, csv } => files::export_run_curve(s, run, csv),
            Action::ExportRunPolicy(i) => files::export_run_policy(s, i),
            Action::UseRunPolicy(i) => {
                files::use_run_policy(s, i);
                None
            }
            Action::RemoveRun(i) => {
                s.learning.runs.remove(i);
                None
            }
            Action::CopyShareLink => {
                let link = self.share_url();
                self.state.notes.share_link = Some(link.clone());
                Some(Effect::CopyText(link))
            }
            _ => None,
        };
        effect.into_iter().collect()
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
        fit::fit_frame(s, res);
        learning::learn_frame(s, res);
        let t2 = clock();
        res.frame_ms = [t1 - t0, t2 - t1];
        lessons::scan_frame(s, res);
        s.gait.work();
        lessons::refresh_cycle(s, &self.lessons, res.cycle_shown, clock);
        lessons::keep_walking(s, &self.lessons);
        lessons::observe(&mut self.lessons, &self.state, clock);
    }

    /// True while something runs that needs the next frame soon.
    pub fn is_busy(&self) -> bool {
        let s = &self.state;
        s.playback.playing
            || s.policy.fit.is_some()
            || s.learning.job.as_ref().is_some_and(|l| l.is_busy())
            || s.gait.bifurcation.as_ref().is_some_and(|b| b.is_running())
            || s.scan.is_some()
            || s.cycle.is_working()
            || s.attractor.is_working()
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
