//! "Reset policy": the walker back on the policy of the last fit or import,
//! before any learning; the learning run so far is kept among the earlier
//! runs. ("Reset all" is `AppState::default()`.)

use super::runs::retire_learning;
use crate::app::state::AppState;
use crate::control::Policy;

/// Whether "reset policy" has something to do.
pub fn can_reset_policy(s: &AppState) -> bool {
    // Runs every frame: compare form and weights, not the shared basis.
    let same = |p: &Policy, b: &Policy| p.form() == b.form() && p.weights() == b.weights();
    match (&s.policy.base, s.walker.policy()) {
        (None, _) => false,
        (Some((b, _)), Some(p)) => s.learning.job.is_some() || !same(p, b),
        (Some(_), None) => true,
    }
}

/// The walker goes back to the last fit's or import's policy and provenance.
pub fn reset_policy(s: &mut AppState) {
    let Some((base, provenance)) = s.policy.base.clone() else {
        return;
    };
    s.learning.autostart = false;
    retire_learning(s);
    s.notes.model_change = None;
    s.policy.form = base.form();
    s.walker.set_policy(Some(base));
    s.walker.reset();
    s.policy.provenance = provenance;
}

/// The passive walker: no controller (the learning run is kept).
pub fn go_passive(s: &mut AppState) {
    retire_learning(s);
    s.walker.set_policy(None);
    s.notes.model_change = None;
}
