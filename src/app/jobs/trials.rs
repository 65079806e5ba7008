//! The seeded trials of one learning run (trial t uses seed S + t, as `lcl
//! learn`), advanced together in slices of a frame's episode budget so that
//! no trial runs ahead of the others. Trial 0 is the one the walker shows.

use super::trial::Trial;
use crate::job::{Budget, Job};
use crate::learn::{IterReport, TrialCurve};

/// Iteration times kept for the median.
const TIMED_ITERATIONS: usize = 20;

/// The trials and the time their iterations took.
#[derive(Debug)]
pub struct Trials {
    /// Trial 0 first; never empty.
    pub list: Vec<Trial>,
    /// Recent iteration times, ms (all trials).
    iteration_ms: Vec<f64>,
}

impl Trials {
    /// Wraps `list` (at least one trial).
    pub fn new(list: Vec<Trial>) -> Self {
        Self {
            list,
            iteration_ms: Vec::new(),
        }
    }

    /// Trial 0.
    pub fn primary(&self) -> &Trial {
        &self.list[0]
    }

    /// True when every trial has done all its iterations.
    pub fn is_finished(&self) -> bool {
        self.list.iter().all(|t| t.power.is_finished())
    }

    /// The unfinished trial with the fewest episodes done (the lowest index on ties).
    pub fn furthest_behind(&self) -> Option<usize> {
        (0..self.list.len())
            .filter(|&t| !self.list[t].power.is_finished())
            .min_by_key(|&t| self.list[t].episodes_done())
    }

    /// Runs episodes until `budget` runs out (at least one), each piece on
    /// the trial furthest behind, across iteration ends. `now_ms` is a
    /// millisecond clock. Returns the episodes run and trial 0's report if it
    /// finished an iteration.
    pub fn run(
        &mut self,
        budget: &Budget,
        now_ms: &impl Fn() -> f64,
    ) -> (usize, Option<IterReport>) {
        let mut ran = 0;
        let mut primary = None;
        while let Some(t) = self.furthest_behind() {
            let before = self.list[t].episodes_done();
            let t0 = now_ms();
            let report = self.list[t].power.step((), budget).done().flatten();
            let elapsed = now_ms() - t0;
            ran += self.list[t].episodes_done().saturating_sub(before);
            if let Some(r) = self.finish_slice(t, elapsed, report)
                && t == 0
            {
                primary = Some(r);
            }
            if !budget.has_time() {
                break;
            }
        }
        (ran, primary)
    }

    /// Finishes the current iteration of trial 0, or once it is done, of the
    /// trial furthest behind; returns trial 0's report.
    pub fn one_iteration(&mut self, now_ms: &impl Fn() -> f64) -> Option<IterReport> {
        let t = if self.list[0].power.is_finished() {
            self.furthest_behind()?
        } else {
            0
        };
        let t0 = now_ms();
        let report = self.list[t].power.next_iter();
        self.finish_slice(t, now_ms() - t0, report)
            .filter(|_| t == 0)
    }

    /// Books `elapsed_ms` on trial `t` and records its report, if any.
    fn finish_slice(
        &mut self,
        t: usize,
        elapsed_ms: f64,
        report: Option<IterReport>,
    ) -> Option<IterReport> {
        let trial = &mut self.list[t];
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

    /// Median time of one iteration, ms: the sum of its slices.
    pub fn iteration_ms(&self) -> Option<f64> {
        crate::math::stats::median(&self.iteration_ms)
    }

    /// Every trial's curve, for export and the mean ± std band.
    pub fn curves(&self) -> Vec<TrialCurve> {
        self.list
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
