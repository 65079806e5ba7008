//! Lessons and the lab: the scenario a lesson sets up when it opens, the
//! evidence for its task and its question each frame, answering the
//! question, and starting the walker from a chosen state or a cell of the
//! basin scanned for the lesson on Fig. 2.

use crate::app::jobs::{ControlRef, ScanJob};
use crate::app::lessons::progress::{ChosenStart, Observation};
use crate::app::lessons::{Lesson, LessonState, Mode, Plot, Start};
use crate::app::state::{Action, AppState, Resources, WalkerView, case_of};
use crate::job::{Budget, Job, Progress};
use crate::model::State;
use crate::synthesis::training::{BasinPoint, ScanGrid};

/// The cycle's and the attractor's work per frame, ms.
pub const CYCLE_BUDGET_MS: f64 = 2.0;

/// The actions that set up `lesson`, given the state now: its model, its
/// controller and form, how the walker is drawn, and the walker playing
/// from x0 (a reset starts from x0 whatever start an earlier lesson chose).
pub fn scenario(lesson: &Lesson, s: &AppState) -> Vec<Action> {
    let sc = lesson.scenario;
    let mut out = vec![Action::Preset(sc.case)];
    let keeps = sc.start == Start::Keep && case_of(s.walker.params()) == sc.case;
    if !keeps {
        out.push(Action::Passive);
    }
    out.extend(sc.form.map(Action::SetForm));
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
    start_chosen(
        s,
        lessons,
        ChosenStart {
            state: start,
            cell: None,
        },
    );
}

fn start_chosen(s: &mut AppState, lessons: &mut LessonState, chosen: ChosenStart) {
    match s.walker.start_from(chosen.state) {
        Ok(()) => lessons.progress.started_from(chosen),
        Err(e) => s.notes.error = Some(e),
    }
}

/// The scanned cell nearest to `x` if `x` lies on the scan's slice
/// (φ = 2θ, dφ/dt = 0) within half a grid step of it in θ and dθ/dt.
pub fn nearest_cell(points: &[BasinPoint], x: State) -> Option<BasinPoint> {
    let on_slice = (x.phi - 2.0 * x.theta).abs() <= 1e-12 && x.phi_dot == 0.0;
    let grid = ScanGrid::default();
    let cells = |p: &BasinPoint| {
        let a = (p.theta - x.theta).abs() / grid.theta[2];
        let b = (p.theta_dot - x.theta_dot).abs() / grid.theta_dot[2];
        a.max(b)
    };
    let best = points
        .iter()
        .filter(|p| cells(p).is_finite())
        .min_by(|p, q| cells(p).total_cmp(&cells(q)))?;
    (on_slice && cells(best) <= 0.5 + 1e-9).then_some(*best)
}

/// Starts the walker from the basin map's cell nearest to the click `x`
/// (its own scanned state, so a green cell converges as in the scan), or
/// from `x` itself where no scanned cell is that near.
pub fn start_from_basin(s: &mut AppState, res: &Resources, lessons: &mut LessonState, x: State) {
    let scanned = s.scan.as_ref().map(|j| j.scanned());
    let points = scanned.or(res.training.as_ref().map(|t| t.points.as_slice()));
    let cell = points.and_then(|p| nearest_cell(p, x));
    let state = cell.map_or(x, |c| State::on_section(c.theta, c.theta_dot, 0.0));
    start_chosen(s, lessons, ChosenStart { state, cell });
}

/// Answers the open lesson's question with choice `i`.
pub fn predict(s: &mut AppState, lessons: &mut LessonState, i: usize) {
    let result = if lessons.mode == Mode::Lessons {
        lessons.choose(i)
    } else {
        Err("there is no question in the lab: open a lesson first".to_owned())
    };
    if let Err(e) = result {
        s.notes.error = Some(e);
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
/// showing where the walker settles.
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

/// The evidence for the open lesson's task and question this frame (the
/// step-work log within [`CYCLE_BUDGET_MS`] on `clock` where the lesson
/// shows it).
pub fn observe(lessons: &mut LessonState, s: &AppState, clock: fn() -> f64) {
    if lessons.mode != Mode::Lessons {
        return;
    }
    if lessons.lesson().plots.contains(&Plot::StepWork) {
        let budget = Budget::from_now(clock, CYCLE_BUDGET_MS);
        lessons.progress.work_log.observe(&s.walker, &budget);
    }
    let p = s.walker.params();
    let job = s.learning.job.as_ref();
    let cycle = s.cycle.last().filter(|_| s.cycle.is_current());
    let attractor = s.attractor.last().filter(|_| s.attractor.is_current());
    let o = Observation {
        slope: p.slope,
        foot_mass: p.foot_mass,
        form: s.walker.policy().map(|p| p.form()),
        virtual_gravity: matches!(s.walker.control(), ControlRef::VirtualGravity(_)),
        steps: s.walker.steps(),
        fallen: s.walker.is_fallen(),
        fall_reason: s.walker.fallen(),
        heel_strikes: s.walker.heel_strikes(),
        last_push_stride: s.walker.last_push_stride(),
        fixed_point: cycle.map(|c| c.fixed_point.state),
        fixed_point_stable: cycle.map(|c| c.fixed_point.stable()),
        attractor_period: attractor.and_then(|a| a.period),
        returns: job.and_then(|j| {
            j.curve()
                .first()
                .map(|c| (c.noise_free_return, j.returns().1))
        }),
        iterations: job.map_or(0, |j| j.iteration().0),
    };
    let index = lessons.index;
    if lessons.progress.observe(index, &o) && !lessons.is_done(index) {
        lessons.mark_done();
    }
    if lessons.progress.revealed(index) {
        lessons.reveal();
    }
}
