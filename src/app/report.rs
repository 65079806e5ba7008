//! What the app reports about itself: the `lcl_status()` snapshot built from
//! the lab at the end of every frame, and the diagnostics' one-line summaries.

use crate::app::jobs::{ControlRef, FitJob, LearnJob};
use crate::app::lab::Lab;
use crate::app::lessons::{LESSON_COUNT, Mode};
use crate::app::state::{
    AppState, CycleStatus, Drawn, LessonStatus, Status, WalkerStatus, case_of,
};

/// The "drawn" line of the diagnostics.
pub fn drawn_line(d: &Drawn) -> String {
    format!(
        "drawn: {} arrows, {} contour segments, {} trail points, {} curve points",
        d.phase_arrows, d.contour_lines, d.trail_points, d.curve_points
    )
}

/// Where learning runs, for the diagnostics.
pub fn learning_line(lab: &Lab) -> String {
    match (&lab.state.learning.job, &lab.res.workers) {
        (Some(job), _) if job.workers() > 0 => format!("learning: {}", job.pace()),
        (_, Some(pool)) if pool.failure().is_none() => {
            let n = pool.count();
            let ready = if pool.is_ready() { "ready" } else { "loading" };
            format!(
                "learning: {n} web worker{} {ready}",
                if n == 1 { "" } else { "s" }
            )
        }
        _ => "learning: in slices of the page's frames (no web workers)".to_owned(),
    }
}

/// The controller's name: "passive", "pf", "unconstrained" or "virtual-gravity".
pub fn controller_name(lab: &Lab) -> &'static str {
    match lab.state.walker.control() {
        ControlRef::Passive => "passive",
        ControlRef::Policy(p) => p.form().as_str(),
        ControlRef::VirtualGravity(_) => "virtual-gravity",
    }
}

/// The status of `lab` now (the layout is added by the page).
pub fn status(lab: &Lab) -> Status {
    let s = &lab.state;
    let p = s.walker.params();
    let learn = s.learning.job.as_ref();
    let sim = &s.walker;
    let lesson = (lab.lessons.mode == Mode::Lessons).then(|| {
        let l = lab.lessons.lesson();
        LessonStatus {
            index: lab.lessons.index,
            count: LESSON_COUNT,
            id: l.id.to_owned(),
            title: l.title.to_owned(),
            task_done: lab.lessons.is_done(lab.lessons.index),
            prediction: lab.lessons.prediction(),
        }
    });
    Status {
        ready: true,
        mode: lab.lessons.mode.as_str().to_owned(),
        lesson,
        first_frame_ms: lab.res.frames.first_frame_ms(),
        case: case_of(p).as_str().to_owned(),
        param: controller_name(lab).to_owned(),
        slope: p.slope,
        foot_mass: p.foot_mass,
        variance: s.learning.settings.variance(),
        share_link: lab.share_url(),
        playing: s.playback.playing,
        learning: learn.is_some_and(LearnJob::is_running),
        iteration: learn.map_or(0, |l| l.iteration().0),
        last_return: learn.map(|l| l.returns().0),
        best_return: learn.map(|l| l.returns().1),
        fitting: s.policy.fit.as_ref().map(FitJob::progress),
        basin_scan: s.scan.as_ref().map(|j| j.progress()),
        walker: WalkerStatus {
            steps: sim.steps(),
            fallen: sim.is_fallen(),
            fall_reason: sim.fallen().map(str::to_owned),
            time: sim.time(),
        },
        error: s
            .notes
            .error
            .clone()
            .or_else(|| sim.error().map(str::to_owned)),
        frames: lab.res.frames.count(),
        frame_ms_p95: lab.res.frames.p95(),
        work_ms_p95: lab.res.frames.work_p95(),
        work_ms_max: lab.res.frames.work_max(),
        wasm_memory_bytes: 0,
        wasm_heap_bytes: 0,
        work_parts_ms: Default::default(),
        drawn: Default::default(),
        notice: s.notes.notice.clone(),
        file_note: s.notes.file_note.clone(),
        model_change: s
            .notes
            .model_change
            .as_ref()
            .map(|c| c.verdict.as_str().to_owned()),
        earlier_runs: s.learning.runs.list().len(),
        trials: learn.map_or(0, LearnJob::trial_count),
        power_iteration_ms: learn.and_then(LearnJob::iteration_ms),
        workers: learn.map_or(0, LearnJob::workers),
        learn_worker_heap_bytes: learn.and_then(LearnJob::worker_heap_bytes),
        workers_note: learn.and_then(|l| l.note().map(str::to_owned)),
        episodes_last_frame: learn.map(|l| l.load().0),
        layout: Default::default(),
        plot_bounds: Default::default(),
        cycle: cycle_status(s),
        theme: lab.res.prefs.theme.as_str().to_owned(),
        reduced_motion: lab.res.prefs.reduced_motion,
        zoom_factor: 1.0,
    }
}

/// The cycle's verdict, once both the cycle and the attractor are current.
pub fn cycle_status(s: &AppState) -> Option<CycleStatus> {
    let current = |working: bool, current: bool| !working && current;
    if !current(s.cycle.is_working(), s.cycle.is_current())
        || !current(s.attractor.is_working(), s.attractor.is_current())
    {
        return None;
    }
    let fp = &s.cycle.last()?.fixed_point;
    Some(CycleStatus {
        period: s.attractor.last()?.period,
        stable: fp.stable(),
        max_abs_eigenvalue: fp.spectral_radius,
    })
}
