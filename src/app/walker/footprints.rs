//! Where the stance foot was put down, along the slope: the last
//! [`MAX_FOOTPRINTS`] positions, m, for drawing and for the next stride's start.

use std::collections::VecDeque;

/// Footprints kept for drawing.
pub const MAX_FOOTPRINTS: usize = 64;

/// The last footprints, oldest first.
#[derive(Clone, Debug, Default)]
pub struct Footprints(VecDeque<f64>);

impl Footprints {
    /// One footprint at 0 m, the start of a walk.
    pub fn reset(&mut self) {
        self.0.clear();
        self.0.push_back(0.0);
    }

    /// A new footprint at `x` m; the oldest goes beyond [`MAX_FOOTPRINTS`].
    pub fn put(&mut self, x: f64) {
        self.0.push_back(x);
        while self.0.len() > MAX_FOOTPRINTS {
            self.0.pop_front();
        }
    }

    /// The latest footprint, m (0 before any).
    pub fn last(&self) -> f64 {
        self.0.back().copied().unwrap_or(0.0)
    }

    /// The footprints, m, oldest first.
    pub fn iter(&self) -> impl Iterator<Item = f64> + '_ {
        self.0.iter().copied()
    }
}
