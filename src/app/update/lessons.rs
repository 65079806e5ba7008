//! Lessons and the lab: the scenario a lesson sets up when it opens, the
//! evidence for its task each frame, and starting the walker from a chosen
//! state or scanning the basin for the lesson on Fig. 2.

use crate::app::jobs::{ControlRef, ScanJob};
use crate::app::lessons::{Lesson, LessonState, Mode, Start, progress::Observation};
use crate::app::state::{Action, AppState, Resources, WalkerView, case_of};
use crate::job::{Budget, Job, Progress};
use crate::model::State;

/// The cycle's and the attractor's work per frame, ms.
pub const CYCLE_BUDGET_MS: f64 = 2.0;

/// The actions that set up `lesson`, given the state now: its model, its
/// controller, how the walker is drawn, and the walker playing from x0.
pub fn scenario(lesson: &Lesson, s: &AppState) -> Vec<Action> {
    let sc = lesson.scenario;
    let mut out = vec![Action::Preset(sc.case)];
    let keeps = sc.start == Start::Keep && case_of(s.walker.params()) == sc.case;
    if !keeps {
        out.push(Action::Passive);
    }
    out.push(Action::SetWalkerView(WalkerView {
        mark_angles: sc.mark_angles,
        exaggerate_slope: sc.exaggerate_slope,
    }));
    out.push(Action::ResetWalker);
    if !s.playback.playing {
        out.push(Action::TogglePlay);
    }
    out
}

/// What else opening a lesson starts: the bifurcation diagram of the
/// stability lesson, the basin scan of the basin lesson.
pub fn lesson_extras(lesson: &Lesson, s: &AppState, res: &Resources) -> Vec<Action> {
    use crate::app::lessons::Plot;
    let mut out = Vec::new();
    if lesson.plots.contains(&Plot::Bifurcation) && s.gait.bifurcation.is_none() {
        out.push(Action::StartBifurcation);
    }
    if lesson.plots.contains(&Plot::Basin) && res.training.is_none() && s.scan.is_none() {
        out.push(Action::ScanBasin);
    }
    out
}

/// Starts the walker from `start` on its model and controller.
pub fn start_from(s: &mut AppState, lessons: &mut LessonState, start: State) {
    match s.walker.start_from(start) {
        Ok(()) => lessons.progress.started_from(),
        Err(e) => s.notes.error = Some(e),
    }
}

/// Starts the basin scan unless the training data is there or a scan runs.
pub fn scan_basin(s: &mut AppState, res: &Resources) {
    if res.training.is_some() || s.scan.is_some() || s.policy.fit.is_some() {
        return;
    }
    match ScanJob::start() {
        Ok(job) => s.scan = Some(job),
        Err(e) => s.notes.error = Some(format!("basin scan: {e}")),
    }
}

/// The basin scan's step within `budget`; its data becomes the fits' training data.
pub fn scan_frame(s: &mut AppState, res: &mut Resources, budget: &Budget) {
    if let Some(job) = &mut s.scan
        && let Progress::Done(data) = job.step((), budget)
    {
        res.training = Some(data);
        s.scan = None;
    }
}

/// Keeps the cycle and the attractor up to date while a picture shows them
/// or the open lesson's task needs them (the limit cycle, stability and
/// basin lessons); otherwise they cost nothing. Their strides stop when
/// `budget` runs out (at least one stride each), and go on next frame.
pub fn refresh_cycle(s: &mut AppState, lessons: &LessonState, shown: bool, budget: &Budget) {
    let task_needs = lessons.mode == Mode::Lessons && (1..=3).contains(&lessons.index);
    if !(shown || task_needs) {
        return;
    }
    let (model, control) = (*s.walker.model(), s.walker.control());
    s.cycle.get_within(&model, control, budget);
    if shown || lessons.index == 2 {
        s.attractor.get_within(&model, control, budget);
    }
}

/// In the stability lesson a fall (steep slopes from x0) restarts the walker
/// near the current model's period-one fixed point, so its strides keep
/// drawing the return map's staircase towards the attractor.
pub fn keep_walking(s: &mut AppState, lessons: &LessonState) {
    if lessons.mode != Mode::Lessons || lessons.lesson().id != "stability" || !s.walker.is_fallen()
    {
        return;
    }
    if let Some(x) = s.cycle.last().map(|c| c.fixed_point.state) {
        let near = State {
            theta_dot: x.theta_dot * (1.0 - 1e-3),
            ..x
        };
        if s.walker.start_from(near).is_err() {
            s.notes.error = Some("could not restart the walker on the cycle".into());
        }
    }
}

/// The evidence for the open lesson's task this frame.
pub fn observe(lessons: &mut LessonState, s: &AppState) {
    if lessons.mode != Mode::Lessons {
        return;
    }
    let p = s.walker.params();
    let job = s.learning.job.as_ref();
    let o = Observation {
        slope: p.slope,
        foot_mass: p.foot_mass,
        form: s.walker.policy().map(|p| p.form()),
        virtual_gravity: matches!(s.walker.control(), ControlRef::VirtualGravity(_)),
        steps: s.walker.steps(),
        fallen: s.walker.is_fallen(),
        heel_strikes: s.walker.heel_strikes(),
        last_push_stride: s.walker.last_push_stride(),
        fixed_point: s.cycle.last().map(|c| c.fixed_point.state),
        attractor_period: s.attractor.last().and_then(|a| a.period),
        energy_max: s.walker.stride().map(|st| st.energy_max),
        returns: job.and_then(|j| {
            j.curve()
                .first()
                .map(|c| (c.noise_free_return, j.returns().1))
        }),
    };
    let index = lessons.index;
    if lessons.progress.observe(index, &o) && !lessons.is_done(index) {
        lessons.mark_done();
    }
}
