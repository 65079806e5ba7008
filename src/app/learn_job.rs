//! PoWER learning in slices (thesis Section 3): N seeded trials (trial t uses
//! seed S + t, as `lcl learn`), advanced a slice per frame; the slice's size
//! comes from [`FrameBudget`].
//! With web workers ([`super::learn_remote`]) the workers run the episodes
//! and this job completes the same iterations from their returns; if they
//! fail, it goes on by itself from the last complete iteration.
//! The walker shows the primary trial (t = 0).

use std::rc::Rc;

use crate::control::Policy;
use crate::learn::split::new_trials;
use crate::learn::split_setup::RunStart;
use crate::learn::{IterReport, Power, PowerSettings, TrialCurve};
use crate::model::Swm;

use super::frame_budget::FrameBudget;
use super::learn_remote::Remote;
pub use super::learn_trial::CurvePoint;
use super::learn_trial::Trial;
use super::worker_pool::WorkerPool;

/// Iteration times kept for the median.
const TIMED_ITERATIONS: usize = 20;

/// A learning run of one or more trials.
#[derive(Debug)]
pub struct LearnJob {
    pub(super) trials: Vec<Trial>,
    running: bool,
    /// How much learning each frame does.
    pub budget: FrameBudget,
    /// Recent iteration times, ms (all trials).
    iteration_ms: Vec<f64>,
    /// The workers running the episodes, if the page has them.
    pub(super) remote: Option<Remote>,
    /// Why the workers stopped, once they did.
    pub(super) note: Option<String>,
}

impl LearnJob {
    /// Starts `trials` PoWER trials on `model` from `initial` with `settings`,
    /// trial t with noise seed `seed + t` (runs each noise-free initial episode),
    /// on `workers` if given.
    pub fn new(
        model: Swm,
        initial: Policy,
        settings: PowerSettings,
        seed: u64,
        trials: usize,
        workers: Option<Rc<WorkerPool>>,
    ) -> Result<Self, String> {
        let start = RunStart {
            model: &model,
            initial: &initial,
            settings,
            seed,
            trials: trials.max(1),
        };
        let remote = workers.map(|pool| Remote::new(pool, &start));
        let trials = new_trials(model, &initial, settings, seed, start.trials)?
            .into_iter()
            .zip(0..)
            .map(|(power, t)| Trial::new(seed.wrapping_add(t), power))
            .collect();
        Ok(Self {
            trials,
            running: false,
            budget: FrameBudget::default(),
            iteration_ms: Vec::new(),
            remote,
            note: None,
        })
    }

    pub(super) fn primary(&self) -> &Power {
        &self.trials[0].power
    }

    /// True while learning runs frame by frame.
    pub fn is_running(&self) -> bool {
        self.running && !self.is_finished()
    }

    /// Starts or pauses.
    pub fn set_running(&mut self, running: bool) {
        self.running = running;
        let total = self.settings().iterations;
        if let Some(r) = &mut self.remote {
            r.set_target(if running { total } else { 0 });
        }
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
        if let Some(report) = self.poll_remote(now_ms()) {
            return report;
        }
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
        // With workers the iteration arrives in a later frame; a second
        // request before it did asks for one more.
        let (done, total) = (self.primary().iteration(), self.settings().iterations);
        if let Some(r) = &mut self.remote {
            let target = if r.target() > done {
                r.target() + 1
            } else {
                done + 1
            };
            r.set_target(target.min(total));
            return None;
        }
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

    /// Fraction of the primary trial's current iteration done, 0..1 (with
    /// web workers, of the whole run: the page sees only complete iterations).
    pub fn iteration_progress(&self) -> f32 {
        if self.remote.is_some() {
            let (i, n) = self.iteration();
            return i as f32 / n.max(1) as f32;
        }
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

    /// Episodes the last frame ran (with workers: completed) and its learning time, ms.
    pub fn load(&self) -> (usize, f64) {
        match &self.remote {
            Some(r) => (r.last_episodes(), 0.0),
            None => self.budget.last_frame(),
        }
    }

    /// Median time of one iteration in the page, ms: the sum of its slices,
    /// or with workers the wall time between iterations.
    pub fn iteration_ms(&self) -> Option<f64> {
        if let Some(r) = &self.remote {
            return r.iteration_ms();
        }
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
