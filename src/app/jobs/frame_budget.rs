//! How much learning one frame does: a number of PoWER episodes, adapted from
//! the measured time per episode so that learning takes about ¾ of a time
//! budget. The budget is 8 ms, which leaves room for drawing at 60 fps, or in
//! "learn fast, draw less" mode three times what the rest of a frame takes
//! (at least 45 ms, at most 200 ms), so learning gets most of each frame
//! (about 70 %) even where drawing is slow.

/// Learning work per frame, ms: leaves room for drawing at 60 fps.
pub const FRAME_BUDGET_MS: f64 = 8.0;
/// Least learning work per frame in "learn fast, draw less" mode, ms.
pub const FAST_BUDGET_MS: f64 = 45.0;
/// Most learning work per frame in fast mode, ms (reached only where drawing
/// is slow, e.g. software rendering; the page still answers within it).
pub const FAST_MAX_BUDGET_MS: f64 = 200.0;
/// Fast mode's budget as a share of the frame interval if learning used all of it.
const FAST_SHARE: f64 = 0.75;
/// A longer rest of a frame (a hidden tab, a stall) counts as this much, ms,
/// so that one long gap does not hold the fast budget at its cap for seconds.
const MAX_OTHER_SAMPLE_MS: f64 = 100.0;
/// Episodes in the first frame.
const START_EPISODES: usize = 5;
/// Most episodes per frame.
const MAX_EPISODES: usize = 2000;

/// The per-frame episode count and what it is adapted from.
#[derive(Clone, Debug)]
pub struct FrameBudget {
    /// "Learn fast, draw less".
    pub fast: bool,
    episodes: usize,
    last_ms: f64,
    last_episodes: usize,
    /// Smoothed time per frame not spent learning (frame interval minus the
    /// previous frame's learning), ms.
    other_ms: Option<f64>,
}

impl Default for FrameBudget {
    fn default() -> Self {
        Self {
            fast: false,
            episodes: START_EPISODES,
            last_ms: 0.0,
            last_episodes: 0,
            other_ms: None,
        }
    }
}

impl FrameBudget {
    /// Episodes to run this frame.
    pub fn episodes(&self) -> usize {
        self.episodes
    }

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

    /// The learning time budget of a frame, ms.
    pub fn budget_ms(&self) -> f64 {
        if !self.fast {
            return FRAME_BUDGET_MS;
        }
        let other = self.other_ms.unwrap_or(0.0);
        (other * FAST_SHARE / (1.0 - FAST_SHARE)).clamp(FAST_BUDGET_MS, FAST_MAX_BUDGET_MS)
    }

    /// Records that this frame ran `ran` episodes in `elapsed_ms`, and sets the
    /// next frame's count for about ¾ of the budget: shrinking by up to half per
    /// frame, and growing by at most a quarter (a few cheap episodes must not
    /// overshoot the next frame) or, in fast mode, doubling.
    pub fn ran(&mut self, elapsed_ms: f64, ran: usize) {
        self.last_ms = elapsed_ms;
        self.last_episodes = ran;
        let k = self.episodes as f64;
        let next = if elapsed_ms.is_finite() && ran > 0 {
            let per_episode_ms = (elapsed_ms / ran as f64).max(1e-3);
            let grow = if self.fast { 2.0 } else { 1.25 };
            (0.75 * self.budget_ms() / per_episode_ms).clamp(0.5 * k, grow * k + 1.0)
        } else {
            k
        };
        self.episodes = (next as usize).clamp(1, MAX_EPISODES);
    }
}
