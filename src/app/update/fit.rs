//! Fitting the initial policy (thesis Section 2 and 4.2) in slices: starting
//! a fit, advancing it each frame, and handing the fitted policy to the walker.

use super::runs::retire_learning;
use crate::app::jobs::FitJob;
use crate::app::state::{AppState, Resources, case_of};
use crate::job::{Budget, Job, Progress};
use crate::synthesis::FitSettings;
use crate::synthesis::provenance::fit_provenance;

/// Starts a fit of the selected form for the walker's model (a fit in
/// progress starts over); ends and keeps a learning run.
/// Fits unless a fit is running (the button, key F).
pub fn start_fit_unless_running(s: &mut AppState, res: &Resources) {
    if s.policy.fit.is_none() {
        start_fit(s, res);
    }
}

/// After a model change: a new fit for the new model (the notice closes).
pub fn refit(s: &mut AppState, res: &Resources) {
    start_fit(s, res);
}

/// Starts a fit of the selected form on the walker's model (the notice closes).
pub fn start_fit(s: &mut AppState, res: &Resources) {
    retire_learning(s);
    s.notes.model_change = None;
    match FitJob::start(*s.walker.params(), s.policy.form, res.training.is_some()) {
        Ok(job) => {
            s.policy.fit = Some(job);
            s.policy.fit_note = None;
        }
        Err(e) => s.notes.error = Some(format!("fit: {e}")),
    }
}

/// The fit's step within `budget`: the fitted policy goes on the walker,
/// with its provenance, and becomes the policy "reset policy" returns to.
pub fn fit_frame(s: &mut AppState, res: &mut Resources, budget: &Budget) {
    let Some(job) = &mut s.policy.fit else {
        return;
    };
    let Progress::Done((result, data)) = job.step(res.training.as_ref(), budget) else {
        return;
    };
    if data.is_some() {
        res.training = data;
    }
    s.policy.fit = None;
    match result {
        Ok(report) => {
            s.policy.fit_note = Some(format!(
                "fitted {} on {} samples, rms error {:.2e} / {:.2e} N·m",
                report.policy.form().as_str(),
                report.n_samples,
                report.rms_error[0],
                report.rms_error[1]
            ));
            s.walker.set_policy(Some(report.policy));
            s.walker.reset();
            if let Some(data) = &res.training {
                let case = case_of(s.walker.params());
                s.policy.provenance = fit_provenance(case, &FitSettings::default(), data);
            }
            keep_base_policy(s);
        }
        Err(e) => s.notes.error = Some(format!("fit: {e}")),
    }
}

/// Remembers the walker's policy and provenance (just fitted or imported).
pub fn keep_base_policy(s: &mut AppState) {
    s.policy.base = s
        .walker
        .policy()
        .map(|p| (p.clone(), s.policy.provenance.clone()));
}
