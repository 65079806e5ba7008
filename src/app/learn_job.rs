//! PoWER learning in slices (thesis Section 3): each frame runs k episodes,
//! with k adapted so that a frame's learning work stays under a time budget.

use crate::control::Policy;
use crate::learn::{IterReport, Power, PowerSettings};
use crate::model::Swm;

/// Learning work per frame, ms.
pub const FRAME_BUDGET_MS: f64 = 8.0;
/// Episodes in the first frame.
const START_EPISODES: usize = 5;
/// Most episodes per frame.
const MAX_EPISODES: usize = 200;

/// One point of the learning curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurvePoint {
    /// Iteration (0 = the initial policy).
    pub iteration: usize,
    /// Noise-free return after the update.
    pub noise_free_return: f64,
    /// Mean return of the perturbed batch (`None` for iteration 0).
    pub batch_mean: Option<f64>,
    /// Best noise-free return so far.
    pub best_return: f64,
}

/// A learning run.
#[derive(Debug)]
pub struct LearnJob {
    power: Power,
    running: bool,
    episodes_per_frame: usize,
    curve: Vec<CurvePoint>,
    last_frame_ms: f64,
}

impl LearnJob {
    /// Starts PoWER on `model` from `initial` with `settings` and the noise
    /// `seed` (runs the noise-free initial episode).
    pub fn new(
        model: Swm,
        initial: Policy,
        settings: PowerSettings,
        seed: u64,
    ) -> Result<Self, String> {
        let power = Power::new(model, initial, settings, seed)?;
        let j0 = power.noise_free_return();
        Ok(Self {
            power,
            running: false,
            episodes_per_frame: START_EPISODES,
            curve: vec![CurvePoint {
                iteration: 0,
                noise_free_return: j0,
                batch_mean: None,
                best_return: j0,
            }],
            last_frame_ms: 0.0,
        })
    }

    /// True while learning runs frame by frame.
    pub fn is_running(&self) -> bool {
        self.running && !self.power.is_finished()
    }

    /// Starts or pauses.
    pub fn set_running(&mut self, running: bool) {
        self.running = running;
    }

    /// One frame's slice when running; `now_ms` is a millisecond clock.
    pub fn frame(&mut self, now_ms: impl Fn() -> f64) -> Option<IterReport> {
        if !self.is_running() {
            return None;
        }
        let t0 = now_ms();
        let report = self.power.advance(self.episodes_per_frame);
        let elapsed = now_ms() - t0;
        self.last_frame_ms = elapsed;
        self.adapt(elapsed);
        self.record(report)
    }

    /// Finishes the current iteration at once.
    pub fn one_iteration(&mut self) -> Option<IterReport> {
        let report = self.power.next_iter();
        self.record(report)
    }

    fn adapt(&mut self, elapsed_ms: f64) {
        let k = self.episodes_per_frame;
        self.episodes_per_frame = if !elapsed_ms.is_finite() || elapsed_ms > FRAME_BUDGET_MS {
            (k * 3 / 4).max(1)
        } else if elapsed_ms < 0.5 * FRAME_BUDGET_MS {
            (k + 1 + k / 8).min(MAX_EPISODES)
        } else {
            k
        };
    }

    fn record(&mut self, report: Option<IterReport>) -> Option<IterReport> {
        if let Some(r) = &report {
            self.curve.push(CurvePoint {
                iteration: r.iteration,
                noise_free_return: r.noise_free_return,
                batch_mean: Some(r.batch_mean),
                best_return: r.best_return,
            });
        }
        report
    }

    /// The current mean policy.
    pub fn policy(&self) -> &Policy {
        self.power.policy()
    }

    /// Completed iterations and the planned total.
    pub fn iteration(&self) -> (usize, usize) {
        (self.power.iteration(), self.power.settings().iterations)
    }

    /// Fraction of the current iteration done, 0..1.
    pub fn iteration_progress(&self) -> f32 {
        let total = self.power.settings().batch + 1;
        let left = self.power.episodes_left_in_iteration().min(total);
        (total - left) as f32 / total as f32
    }

    /// True when all iterations are done.
    pub fn is_finished(&self) -> bool {
        self.power.is_finished()
    }

    /// Noise-free return of the current policy and the best so far.
    pub fn returns(&self) -> (f64, f64) {
        (self.power.noise_free_return(), self.power.best().1)
    }

    /// Current σ² of the exploration.
    pub fn variance(&self) -> f64 {
        self.power.variance()
    }

    /// Episodes per frame and the last frame's learning time, ms.
    pub fn load(&self) -> (usize, f64) {
        (self.episodes_per_frame, self.last_frame_ms)
    }

    /// The learning curve, iteration 0 first.
    pub fn curve(&self) -> &[CurvePoint] {
        &self.curve
    }
}
