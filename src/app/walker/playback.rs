//! The animation clock: play/pause and a speed factor that turns a frame's
//! wall-clock time into simulated time.

/// Slowest playback, × real time.
pub const MIN_SPEED: f64 = 0.1;
/// Fastest playback, × real time.
pub const MAX_SPEED: f64 = 4.0;
/// Longest frame time that is played back in full, s (a hidden tab resumes gently).
const MAX_FRAME_DT: f64 = 0.1;

/// Play/pause and speed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Playback {
    /// True while the animation runs.
    pub playing: bool,
    /// Simulated seconds per wall-clock second.
    pub speed: f64,
}

impl Default for Playback {
    fn default() -> Self {
        Self {
            playing: true,
            speed: 1.0,
        }
    }
}

impl Playback {
    /// Simulated time to advance for a frame of `frame_dt` wall-clock seconds.
    pub fn sim_dt(&self, frame_dt: f64) -> f64 {
        if !self.playing || !frame_dt.is_finite() || frame_dt <= 0.0 {
            return 0.0;
        }
        frame_dt.min(MAX_FRAME_DT) * self.speed.clamp(MIN_SPEED, MAX_SPEED)
    }

    /// Toggles play/pause.
    pub fn toggle(&mut self) {
        self.playing = !self.playing;
    }
}
