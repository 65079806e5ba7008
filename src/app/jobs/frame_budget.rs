//! How long one frame may learn: ¾ of 8 ms, which leaves room for drawing at
//! 60 fps, or in "learn fast, draw less" mode three times what the rest of a
//! frame takes (at least 45 ms, at most 200 ms), so learning gets most of
//! each frame (about 70 %) even where drawing is slow. Learning then runs
//! episodes until that time is spent (at least one), looking at the clock
//! after each.

/// A frame's work budget, ms: leaves room for drawing at 60 fps.
pub const FRAME_BUDGET_MS: f64 = 8.0;
/// Least learning work per frame in "learn fast, draw less" mode, ms.
pub const FAST_BUDGET_MS: f64 = 45.0;
/// Most learning work per frame in fast mode, ms (reached only where drawing
/// is slow, e.g. software rendering; the page still answers within it).
pub const FAST_MAX_BUDGET_MS: f64 = 200.0;
/// Fast mode's budget as a share of the frame interval if learning used all of it.
const FAST_SHARE: f64 = 0.75;
/// The share of the budget learning aims at: an episode may overrun the
/// deadline, and the rest of the frame needs its share.
const LEARN_SHARE: f64 = 0.75;
/// A longer rest of a frame (a hidden tab, a stall) counts as this much, ms,
/// so that one long gap does not hold the fast budget at its cap for seconds.
const MAX_OTHER_SAMPLE_MS: f64 = 100.0;

/// A frame's learning time and what it follows.
#[derive(Clone, Debug, Default)]
pub struct FrameBudget {
    /// "Learn fast, draw less".
    pub fast: bool,
    last_ms: f64,
    last_episodes: usize,
    /// Smoothed time per frame not spent learning (frame interval minus the
    /// previous frame's learning), ms.
    other_ms: Option<f64>,
}

impl FrameBudget {
    /// Episodes the last frame ran and its learning time, ms.
    pub fn last_frame(&self) -> (usize, f64) {
        (self.last_episodes, self.last_ms)
    }

    /// Records the time since the previous frame began, ms (it spans that
    /// frame's learning and everything else: UI, drawing, the browser).
    pub fn note_interval(&mut self, interval_ms: f64) {
        let other = interval_ms - self.last_ms;
        if other.is_finite() && other >= 0.0 {
            let other = other.min(MAX_OTHER_SAMPLE_MS);
            self.other_ms = Some(self.other_ms.map_or(other, |o| 0.8 * o + 0.2 * other));
        }
    }

    /// The frame's budget, ms: [`FRAME_BUDGET_MS`], or in fast mode what
    /// gives learning [`FAST_SHARE`] of the frame, within its floor and cap.
    pub fn budget_ms(&self) -> f64 {
        if !self.fast {
            return FRAME_BUDGET_MS;
        }
        let other = self.other_ms.unwrap_or(0.0);
        (other * FAST_SHARE / (1.0 - FAST_SHARE)).clamp(FAST_BUDGET_MS, FAST_MAX_BUDGET_MS)
    }

    /// How long this frame may learn, ms: ¾ of [`Self::budget_ms`].
    pub fn learn_ms(&self) -> f64 {
        LEARN_SHARE * self.budget_ms()
    }

    /// Records that this frame ran `ran` episodes in `elapsed_ms` (bad
    /// timings count as none).
    pub fn ran(&mut self, elapsed_ms: f64, ran: usize) {
        self.last_ms = if elapsed_ms.is_finite() {
            elapsed_ms.max(0.0)
        } else {
            0.0
        };
        self.last_episodes = ran;
    }
}
