//! Frame-time diagnostics: the last frame-to-frame intervals from a
//! millisecond clock (`performance.now()` in the browser), their mean and p95.

use std::collections::VecDeque;

use crate::math::stats;

/// Intervals kept.
pub const WINDOW: usize = 120;

/// A rolling window of frame intervals, ms.
#[derive(Clone, Debug, Default)]
pub struct FrameStats {
    last_ms: Option<f64>,
    intervals: VecDeque<f64>,
    /// The app's own work per frame (`App::ui`, without egui's painting), ms.
    work: VecDeque<f64>,
    /// When the first frame's update ended (`performance.now()`), ms.
    first_frame_ms: Option<f64>,
    /// Frames recorded since the start.
    count: u64,
}

impl FrameStats {
    /// Records a frame that started at `now_ms`.
    pub fn tick(&mut self, now_ms: f64) {
        self.count += 1;
        if let Some(last) = self.last_ms {
            let dt = now_ms - last;
            if dt.is_finite() && dt >= 0.0 {
                if self.intervals.len() == WINDOW {
                    self.intervals.pop_front();
                }
                self.intervals.push_back(dt);
            }
        }
        self.last_ms = Some(now_ms);
    }

    /// Frames since the start: a test waits [`WINDOW`] of them for a window
    /// that holds only what it asked for.
    pub fn count(&self) -> u64 {
        self.count
    }

    /// When the first frame's update ended, ms after navigation start.
    pub fn first_frame_ms(&self) -> Option<f64> {
        self.first_frame_ms
    }

    /// Records that this frame's `App::ui` started at `start_ms` and ends at `now_ms`.
    pub fn work_done(&mut self, start_ms: f64, now_ms: f64) {
        self.first_frame_ms.get_or_insert(now_ms);
        let ms = now_ms - start_ms;
        if ms.is_finite() && ms >= 0.0 {
            if self.work.len() == WINDOW {
                self.work.pop_front();
            }
            self.work.push_back(ms);
        }
    }

    /// 95th percentile of the app's work per frame, ms.
    pub fn work_p95(&self) -> Option<f64> {
        stats::p95(&Vec::from(self.work.clone()))
    }

    /// The longest of the app's work per frame over the window, ms.
    pub fn work_max(&self) -> Option<f64> {
        self.work.iter().copied().reduce(f64::max)
    }

    /// The latest interval, ms.
    pub fn last_interval(&self) -> Option<f64> {
        self.intervals.back().copied()
    }

    /// Intervals recorded (at most [`WINDOW`]).
    pub fn len(&self) -> usize {
        self.intervals.len()
    }

    /// True before the second frame.
    pub fn is_empty(&self) -> bool {
        self.intervals.is_empty()
    }

    /// Mean interval, ms.
    pub fn mean(&self) -> Option<f64> {
        let n = self.intervals.len();
        (n > 0).then(|| self.intervals.iter().sum::<f64>() / n as f64)
    }

    /// 95th percentile (nearest rank), ms.
    pub fn p95(&self) -> Option<f64> {
        stats::p95(&Vec::from(self.intervals.clone()))
    }
}
