//! Learning with PoWER (thesis Section 3): starting, pausing and stepping a
//! run, its slice of each frame, and retiring a run into the earlier runs so
//! nothing learned is dropped silently.

use super::fit::start_fit;
use super::runs::retire_learning;
use crate::app::jobs::LearnJob;
use crate::app::state::{AppState, Resources};
use crate::job::{Budget, Job, Progress};

/// Starts learning unless it runs already. Without a policy it fits one of
/// the selected form first; during a fit, it starts once the fit is done.
/// After a model change: learning on the new model from the current policy.
pub fn learn_here(s: &mut AppState, res: &Resources) {
    s.notes.model_change = None;
    start_learning(s, res);
}

pub fn start_learning(s: &mut AppState, res: &Resources) {
    if s.learning.job.as_ref().is_some_and(LearnJob::is_running) {
        return;
    }
    if s.learning.job.as_ref().is_some_and(LearnJob::is_finished) {
        // A finished run is kept; a new one starts from the walker's policy.
        retire_learning(s);
    }
    if s.policy.fit.is_none() && s.walker.policy().is_none() && s.learning.job.is_none() {
        start_fit(s, res);
    }
    if s.policy.fit.is_some() {
        s.learning.autostart = true;
        return;
    }
    if ensure_learner(s, res)
        && let Some(job) = &mut s.learning.job
    {
        job.set_running(true);
    }
}

/// Pauses learning.
pub fn pause(s: &mut AppState) {
    if let Some(job) = &mut s.learning.job {
        job.set_running(false);
    }
}

/// Starts or pauses learning (the button, key L).
pub fn toggle(s: &mut AppState, res: &Resources) {
    match &mut s.learning.job {
        Some(job) if job.is_running() => job.set_running(false),
        _ => start_learning(s, res),
    }
}

/// Finishes one PoWER iteration now; the walker takes the updated policy.
pub fn one_iteration(s: &mut AppState, res: &Resources) {
    if ensure_learner(s, res)
        && let Some(job) = &mut s.learning.job
        && job.one_iteration(res.clock).is_some()
    {
        s.walker.set_policy(Some(job.policy().clone()));
    }
}

/// Creates the learner from the walker's policy if there is none; false without a policy.
fn ensure_learner(s: &mut AppState, res: &Resources) -> bool {
    if s.learning.job.is_some() {
        return true;
    }
    // A fit ends any run and is about to replace the policy.
    if s.policy.fit.is_some() {
        return false;
    }
    let Some(policy) = s.walker.policy().cloned() else {
        return false;
    };
    let l = s.learning.settings;
    // A pool that failed to load stays unused; the page learns itself.
    let workers = res.workers.clone().filter(|w| w.failure().is_none());
    match LearnJob::new(
        *s.walker.model(),
        policy,
        l.power,
        l.seed,
        l.trials,
        workers,
    ) {
        Ok(job) => {
            s.learning.job = Some(job);
            true
        }
        Err(e) => {
            s.notes.error = Some(format!("learning: {e}"));
            false
        }
    }
}

/// One frame of learning; the walker takes each updated policy. A learn
/// request made during a fit starts once the fit gave a policy.
pub fn learn_frame(s: &mut AppState, res: &Resources) {
    if s.learning.autostart && s.policy.fit.is_none() {
        s.learning.autostart = false;
        if s.walker.policy().is_some() {
            start_learning(s, res);
        }
    }
    let fast = s.learning.settings.fast;
    let interval = res.frames.last_interval();
    if let Some(job) = &mut s.learning.job {
        // The checkbox applies at once, also to a running job.
        job.budget.fast = fast;
        job.note_interval(interval);
        let budget = Budget::from_now(res.clock, job.learn_ms());
        if let Progress::Done(Some(_)) = job.step(res.clock, &budget) {
            s.walker.set_policy(Some(job.policy().clone()));
        }
    }
}
