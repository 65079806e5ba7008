//! "Reset policy": the walker back on the policy of the last fit or import,
//! before any learning; the learning run so far is kept among the earlier
//! runs. ("Reset all" is `AppState::default()`.)

use super::runs::retire_learning;
use crate::app::jobs::ControlRef;
use crate::app::state::AppState;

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

/// A fit under way or a learning run waiting for it would replace the
/// controller the student just chose: both are dropped.
fn drop_pending_policy(s: &mut AppState) {
    s.policy.fit = None;
    s.learning.autostart = false;
    retire_learning(s);
    s.notes.model_change = None;
}

/// The passive walker: no controller (the learning run is kept).
pub fn go_passive(s: &mut AppState) {
    drop_pending_policy(s);
    s.walker.set_policy(None);
}

/// Virtual gravity at `s.virtual_slope` as the controller (a learning run is
/// retired); the walker starts again from x0.
pub fn go_virtual_gravity(s: &mut AppState) {
    drop_pending_policy(s);
    match s.walker.set_virtual_gravity(s.virtual_slope) {
        Ok(()) => s.walker.reset(),
        Err(e) => s.notes.error = Some(format!("virtual gravity: {e}")),
    }
}

/// The virtual slope γ_v (checked by [`crate::app::state::check`]); when
/// virtual gravity is in use it applies from the walker's next stride.
pub fn set_virtual_slope(s: &mut AppState, v: f64) {
    s.virtual_slope = v;
    if matches!(s.walker.control(), ControlRef::VirtualGravity(_))
        && let Err(e) = s.walker.set_virtual_gravity(v)
    {
        s.notes.error = Some(format!("virtual gravity: {e}"));
    }
}
