//! What the app reports about itself: the `lcl_status()` snapshot written
//! at the end of every frame, and the "drawn" line of the diagnostics.

use super::fit_job::FitJob;
use super::learn_job::LearnJob;
use super::{App, status};

impl App {
    pub(super) fn drawn_line(&self) -> String {
        let d = &self.drawn;
        format!(
            "drawn: {} arrows, {} contour segments, {} trail points, {} curve points",
            d.phase_arrows, d.contour_lines, d.trail_points, d.curve_points
        )
    }

    /// Where learning runs, for the diagnostics.
    pub(super) fn learning_line(&self) -> String {
        match (&self.learn, &self.workers) {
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

    pub(super) fn publish_status(&self) {
        let p = self.sim.params();
        let learn = self.learn.as_ref();
        status::publish(status::Status {
            ready: true,
            first_frame_ms: self.frames.first_frame_ms(),
            case: self.case().as_str().to_owned(),
            param: self.controller_name().to_owned(),
            slope: p.slope,
            foot_mass: p.foot_mass,
            variance: self.learn_settings.variance(),
            share_link: self.share_url(),
            playing: self.playback.playing,
            learning: learn.is_some_and(LearnJob::is_running),
            iteration: learn.map_or(0, |l| l.iteration().0),
            last_return: learn.map(|l| l.returns().0),
            best_return: learn.map(|l| l.returns().1),
            fitting: self.fit.as_ref().map(FitJob::progress),
            walker: status::WalkerStatus {
                steps: self.sim.steps(),
                fallen: self.sim.is_fallen(),
                fall_reason: self.sim.fallen().map(str::to_owned),
                time: self.sim.time(),
            },
            error: self
                .error
                .clone()
                .or_else(|| self.sim.error().map(str::to_owned)),
            frame_ms_p95: self.frames.p95(),
            work_ms_p95: self.frames.work_p95(),
            drawn: self.drawn,
            notice: self.notice.clone(),
            file_note: self.file_note.clone(),
            model_change: self
                .model_change
                .as_ref()
                .map(|c| c.verdict.as_str().to_owned()),
            earlier_runs: self.runs.list().len(),
            trials: learn.map_or(0, LearnJob::trial_count),
            power_iteration_ms: learn.and_then(LearnJob::iteration_ms),
            workers: learn.map_or(0, LearnJob::workers),
            workers_note: learn.and_then(|l| l.note().map(str::to_owned)),
            episodes_last_frame: learn.map(|l| l.load().0),
            layout: status::take_layout(),
        });
    }
}
