//! Changing the walker's model (slider, preset, link, command). With a
//! policy (thesis Section 6: a policy fitted for one model may not walk on
//! another) the learning run ends and is kept among the earlier runs, the
//! walker re-runs from x0, and the notice says whether the policy still walks.

use super::fit::start_fit;
use super::runs::retire_learning;
use crate::app::state::{AppState, ModelChange, Resources, Verdict, check_policy};
use crate::model::{Case, SwmParams};

/// New slope and/or foot mass (checked before), over the current model.
pub fn set_model(s: &mut AppState, res: &Resources, slope: Option<f64>, foot_mass: Option<f64>) {
    let p = *s.walker.params();
    let q = SwmParams::with_slope_and_foot_mass(
        slope.unwrap_or(p.slope),
        foot_mass.unwrap_or(p.foot_mass),
    );
    change_model(s, res, q);
}

/// A thesis case: its model, and the walker back to x0.
pub fn preset(s: &mut AppState, res: &Resources, case: Case) {
    if let Some(p) = case.params() {
        change_model(s, res, p);
        s.walker.reset();
    }
}

/// Applies model `p`; with a policy, ends and keeps the learning run, re-runs
/// the walker and checks the policy on the new model (next frame).
pub fn change_model(s: &mut AppState, res: &Resources, p: SwmParams) {
    if p == *s.walker.params() {
        return;
    }
    let was_learning = s.learning.job.as_ref().is_some_and(|l| l.is_running());
    let had_policy = s.walker.policy().is_some() || s.learning.job.is_some();
    // Retire first: the kept run is labelled with the model it learned on.
    let kept = retire_learning(s);
    if let Err(e) = s.walker.set_params(p) {
        s.notes.error = Some(format!("model: {e}"));
        return;
    }
    s.notes.error = None;
    if s.policy.fit.is_some() {
        // A fit in progress was for the old model: fit for the new one.
        start_fit(s, res);
    }
    if had_policy && s.walker.policy().is_some() {
        let before = s.notes.model_change.take();
        s.walker.reset();
        s.notes.model_change = Some(ModelChange {
            verdict: Verdict::Pending,
            kept_run: kept || before.as_ref().is_some_and(|c| c.kept_run),
            stopped_learning: was_learning || before.as_ref().is_some_and(|c| c.stopped_learning),
        });
    }
}

/// Checks a pending verdict (once per change, on the frame after it).
pub fn check_model_change(s: &mut AppState) {
    if let Some(change) = &mut s.notes.model_change
        && change.verdict == Verdict::Pending
    {
        change.verdict = match s.walker.policy() {
            Some(policy) => check_policy(s.walker.model(), policy),
            None => Verdict::Error("no policy".into()),
        };
    }
}
