//! How the walker advances: playback time through the current stride, then
//! the next stride simulated by the core ([`crate::sim::step`] via
//! [`Stride::simulate`]), with a waiting push applied to its start.

use super::sim::WalkerSim;
use super::stride::{SAMPLE_DT, Stride};
use crate::model::kinematics::{self, SWING_FOOT};
use crate::sim;

impl WalkerSim {
    /// Advances the playback clock by `dt` seconds of simulated time. Simulates
    /// at most one new stride per call, so a frame's work stays one stride.
    pub fn advance(&mut self, dt: f64) {
        if !(dt.is_finite() && dt > 0.0) || self.is_fallen() || self.error.is_some() {
            return;
        }
        self.clock += dt;
        let (duration, falls) = self
            .stride
            .as_ref()
            .map_or((0.0, false), |s| (s.duration, s.fall.is_some()));
        if falls {
            // Play the fall to its end and stay there.
            self.clock = self.clock.min(duration);
        } else if self.clock >= duration {
            let carry = (self.clock - duration).min(SAMPLE_DT);
            self.finish_stride();
            self.simulate_next(carry);
        }
    }

    /// Skips the rest of the current stride and shows the start of the next.
    pub fn one_stride(&mut self) {
        if self.error.is_some() {
            return;
        }
        if let Some(s) = &self.stride
            && s.fall.is_some()
        {
            self.clock = s.duration;
            return;
        }
        self.finish_stride();
        self.simulate_next(0.0);
    }

    pub(super) fn finish_stride(&mut self) {
        let Some(stride) = &self.stride else {
            return;
        };
        if stride.fall.is_some() {
            self.clock = stride.duration;
            return;
        }
        self.stride_start_time += stride.duration;
        self.steps += 1;
        self.history.finish();
        let end = stride.samples.last().map_or(self.next, |s| s.state);
        let ahead = kinematics::positions(self.model.params(), end.theta, end.phi)[SWING_FOOT][0];
        let x = stride.stance_x + ahead;
        self.footprints.put(x);
    }

    pub(super) fn simulate_next(&mut self, clock: f64) {
        let mut start = self.next;
        let push = self.push.take();
        if let Some((kind, mag)) = push {
            start = sim::apply_disturbance_to(start, kind, mag);
        }
        let controller = self.control.as_ref().controller();
        let stance_x = self.footprints.last();
        let stride = match Stride::simulate(&self.model, controller, start, stance_x) {
            Ok(s) => s,
            Err(e) => {
                self.error = Some(e.to_string());
                return;
            }
        };
        if let Some(next) = stride.next {
            self.next = next;
        }
        let strike = stride.end.zip(stride.next);
        let samples = stride.samples.clone();
        let pushed = push.is_some();
        self.history
            .begin(self.steps, start, pushed, samples, strike);
        self.clock = clock.min(stride.duration);
        self.stride = Some(stride);
    }
}
