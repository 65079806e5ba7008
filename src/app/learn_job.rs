//! PoWER learning in slices (thesis Section 3): N seeded trials (trial t uses
//! seed S + t, as `lcl learn`), advanced a slice per frame; the slice's size
//! comes from [`FrameBudget`].
//! The walker shows the primary trial (t = 0).

use crate::control::Policy;
use crate::learn::{IterReport, Power, PowerSettings, TrialCurve};
use crate::model::Swm;

use super::frame_budget::FrameBudget;

/// Iteration times kept for the median.
const TIMED_ITERATIONS: usize = 20;

/// One point of a learning curve.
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

/// One seeded trial and its curve.
#[derive(Debug)]
struct Trial {
    seed: u64,
    power: Power,
    curve: Vec<CurvePoint>,
    /// Learning time spent on the current iteration so far, ms.
    spent_ms: f64,
}

impl Trial {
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

    /// Episodes done over the whole run (to keep the trials in step).
    fn episodes_done(&self) -> usize {
        let per_iter = self.power.settings().batch + 1;
        self.power.iteration() * per_iter
            + per_iter.saturating_sub(self.power.episodes_left_in_iteration())
    }
}

/// A learning run of one or more trials.
#[derive(Debug)]
pub struct LearnJob {
    trials: Vec<Trial>,
    running: bool,
    /// How much learning each frame does.
    pub budget: FrameBudget,
    /// Recent iteration times, ms (all trials).
    iteration_ms: Vec<f64>,
}

impl LearnJob {
    /// Starts `trials` PoWER trials on `model` from `initial` with `settings`,
    /// trial t with noise seed `seed + t` (runs each noise-free initial episode).
    pub fn new(
        model: Swm,
        initial: Policy,
        settings: PowerSettings,
        seed: u64,
        trials: usize,
    ) -> Result<Self, String> {
        let trials = (0..trials.max(1) as u64)
            .map(|t| {
                let seed = seed.wrapping_add(t);
                let power = Power::new(model, initial.clone(), settings, seed)?;
                let j0 = power.noise_free_return();
                Ok(Trial {
                    seed,
                    power,
                    curve: vec![CurvePoint {
                        iteration: 0,
                        noise_free_return: j0,
                        batch_mean: None,
                        best_return: j0,
                    }],
                    spent_ms: 0.0,
                })
            })
            .collect::<Result<Vec<_>, String>>()?;
        Ok(Self {
            trials,
            running: false,
            budget: FrameBudget::default(),
            iteration_ms: Vec::new(),
        })
    }

    fn primary(&self) -> &Power {
        &self.trials[0].power
    }

    /// True while learning runs frame by frame.
    pub fn is_running(&self) -> bool {
        self.running && !self.is_finished()
    }

    /// Starts or pauses.
    pub fn set_running(&mut self, running: bool) {
        self.running = running;
    }

    /// One frame's slice when running: up to the frame's episode budget, each
    /// piece on the trial furthest behind, across iteration ends (so that the
    /// fast mode's larger budget is spent, not cut at one iteration per frame).
    /// `now_ms` is a millisecond clock and `interval_ms` the time since the
    /// previous frame began. Returns the primary trial's last report if it
    /// finished an iteration.
    pub fn frame(
        &mut self,
        now_ms: impl Fn() -> f64,
        interval_ms: Option<f64>,
    ) -> Option<IterReport> {
        if !self.is_running() {
            return None;
        }
        if let Some(interval) = interval_ms {
            self.budget.note_interval(interval);
        }
        let frame_start = now_ms();
        let mut budget = self.budget.episodes();
        let mut ran = 0;
        let mut primary = None;
        while budget > 0 {
            let Some(t) = self.furthest_behind() else {
                break;
            };
            let before = self.trials[t].episodes_done();
            let t0 = now_ms();
            let report = self.trials[t].power.advance(budget);
            let elapsed = now_ms() - t0;
            let done = self.trials[t].episodes_done().saturating_sub(before);
            budget = budget.saturating_sub(done.max(1));
            ran += done;
            if let Some(r) = self.finish_slice(t, elapsed, report)
                && t == 0
            {
                primary = Some(r);
            }
        }
        let elapsed = now_ms() - frame_start;
        self.budget.ran(elapsed, ran);
        primary
    }

    /// The unfinished trial with the fewest episodes done (the lowest index on ties).
    fn furthest_behind(&self) -> Option<usize> {
        (0..self.trials.len())
            .filter(|&t| !self.trials[t].power.is_finished())
            .min_by_key(|&t| self.trials[t].episodes_done())
    }

    /// Finishes the primary trial's current iteration at once (one
    /// iteration's work in this frame); the other trials catch up in
    /// [`frame`](Self::frame), which always advances the one furthest behind.
    /// Once the primary is done, it finishes the iteration of the trial furthest behind.
    pub fn one_iteration(&mut self, now_ms: impl Fn() -> f64) -> Option<IterReport> {
        let t = if self.trials[0].power.is_finished() {
            self.furthest_behind()?
        } else {
            0
        };
        let t0 = now_ms();
        let report = self.trials[t].power.next_iter();
        self.finish_slice(t, now_ms() - t0, report)
            .filter(|_| t == 0)
    }

    fn finish_slice(
        &mut self,
        t: usize,
        elapsed_ms: f64,
        report: Option<IterReport>,
    ) -> Option<IterReport> {
        let trial = &mut self.trials[t];
        trial.spent_ms += elapsed_ms.max(0.0);
        if report.is_some() {
            if self.iteration_ms.len() == TIMED_ITERATIONS {
                self.iteration_ms.remove(0);
            }
            self.iteration_ms.push(trial.spent_ms);
            trial.spent_ms = 0.0;
        }
        trial.record(report)
    }

    /// The primary trial's current mean policy.
    pub fn policy(&self) -> &Policy {
        self.primary().policy()
    }

    /// The primary trial's best policy and its noise-free return.
    pub fn best(&self) -> (&Policy, f64) {
        self.primary().best()
    }

    /// The model the run learns on.
    pub fn model(&self) -> &Swm {
        self.primary().model()
    }

    /// The primary trial's seed (trial t has seed + t).
    pub fn seed(&self) -> u64 {
        self.trials[0].seed
    }

    /// The settings of the run.
    pub fn settings(&self) -> &PowerSettings {
        self.primary().settings()
    }

    /// The primary trial's completed iterations and the planned total.
    pub fn iteration(&self) -> (usize, usize) {
        (self.primary().iteration(), self.settings().iterations)
    }

    /// Fraction of the primary trial's current iteration done, 0..1.
    pub fn iteration_progress(&self) -> f32 {
        let total = self.settings().batch + 1;
        let left = self.primary().episodes_left_in_iteration().min(total);
        (total - left) as f32 / total as f32
    }

    /// True when every trial has done all its iterations.
    pub fn is_finished(&self) -> bool {
        self.trials.iter().all(|t| t.power.is_finished())
    }

    /// The primary trial's noise-free return and its best so far.
    pub fn returns(&self) -> (f64, f64) {
        (self.primary().noise_free_return(), self.primary().best().1)
    }

    /// Current σ² of the primary trial's exploration.
    pub fn variance(&self) -> f64 {
        self.primary().variance()
    }

    /// Episodes the last frame ran and its learning time, ms.
    pub fn load(&self) -> (usize, f64) {
        self.budget.last_frame()
    }

    /// Median learning time of one iteration in the page, ms.
    pub fn iteration_ms(&self) -> Option<f64> {
        let mut v = self.iteration_ms.clone();
        if v.is_empty() {
            return None;
        }
        v.sort_by(f64::total_cmp);
        Some(v[v.len() / 2])
    }

    /// The number of trials.
    pub fn trial_count(&self) -> usize {
        self.trials.len()
    }

    /// The primary trial's learning curve, iteration 0 first.
    pub fn curve(&self) -> &[CurvePoint] {
        &self.trials[0].curve
    }

    /// Every trial's curve, for export and the mean ± std band.
    pub fn trial_curves(&self) -> Vec<TrialCurve> {
        self.trials
            .iter()
            .map(|t| TrialCurve {
                seed: t.seed,
                returns: t.curve.iter().map(|c| c.noise_free_return).collect(),
                batch_mean: t.curve.iter().filter_map(|c| c.batch_mean).collect(),
                best: t.curve.iter().map(|c| c.best_return).collect(),
            })
            .collect()
    }
}
