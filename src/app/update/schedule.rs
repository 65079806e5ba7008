//! The frame's jobs, advanced by one scheduler in priority order: the fit,
//! learning, the basin scan, the bifurcation diagram, the cycle and the
//! attractor (while shown or a lesson's task needs them), and the policy's
//! overlay (while a plot draws it). Each is a [`crate::job::Job`] stepped
//! with what is left of the frame's [`FRAME_BUDGET_MS`] (at least one unit
//! of work each, so none starves), within its own cap; learning has its own
//! budget, which in "learn fast, draw less" is most of a slow frame.

use super::{fit, learning, lessons};
use crate::app::jobs::{FRAME_BUDGET_MS, overlay_box};
use crate::app::lessons::{LessonState, Plot};
use crate::app::state::{AppState, Resources};
use crate::job::{Budget, Job};

/// The cycle's and the attractor's share of a frame, ms.
pub const CYCLE_BUDGET_MS: f64 = 2.0;
/// The overlay's and its PF budget scan's share of a frame, ms: a small
/// part, so that a frame carrying a slice is hardly longer than one without.
pub const OVERLAY_BUDGET_MS: f64 = 0.1;

/// This frame's slices of every job that has work.
pub fn run_jobs(s: &mut AppState, res: &mut Resources, lessons_state: &LessonState) {
    let frame = Budget::from_now(res.clock, FRAME_BUDGET_MS);
    fit::fit_frame(s, res, &frame);
    learning::learn_frame(s, res);
    lessons::scan_frame(s, res, &frame);
    if let Some(b) = &mut s.gait.bifurcation {
        let _ = b.step((), &frame);
    }
    let cycle_shown = res.plots_shown.iter().any(|p| p.needs_cycle());
    let cycle_budget = frame.capped(CYCLE_BUDGET_MS);
    lessons::refresh_cycle(s, lessons_state, cycle_shown, &cycle_budget);
    if overlay_shown(res) {
        let (lo, hi) = overlay_box(&res.reference_path);
        let budget = frame.capped(OVERLAY_BUDGET_MS);
        (s.overlay).advance(s.walker.policy(), lo, hi, res.clock, &budget);
    }
}

/// A plot on screen draws the policy's overlay: the (θ, φ) field, or the
/// energy plot's PF budget.
pub fn overlay_shown(res: &Resources) -> bool {
    (res.plots_shown.iter()).any(|p| matches!(p, Plot::Field | Plot::Energy))
}
