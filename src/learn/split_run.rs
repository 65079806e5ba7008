//! One participant of a split PoWER run ([`crate::learn::split`]): its copy
//! of the trials, the shares it owes, and what it completed for an observer.

use crate::control::Policy;
use crate::learn::PowerError;
use crate::learn::episode::episode_return;
use crate::learn::power::{IterReport, Power};
use crate::learn::split::{Collector, Completed, Share, SplitError, share_range};

/// One participant of a split run: its copy of the trials and its share index.
#[derive(Debug)]
pub struct SplitRun {
    index: usize,
    trials: Vec<Power>,
    collector: Collector,
    /// Do not start shares of iterations beyond this one.
    target: usize,
    /// Iterations completed here since the last [`SplitRun::take_completed`],
    /// kept once [`SplitRun::report_completions`] asked for them.
    completed: Option<Vec<Completed>>,
}

impl SplitRun {
    /// Participant `index` of `count`, holding `trials`; starts paused (target 0).
    pub fn new(trials: Vec<Power>, index: usize, count: usize) -> Result<Self, SplitError> {
        if index >= count.max(1) {
            return Err(SplitError::BadIndex { index, count });
        }
        if trials.is_empty() {
            return Err(SplitError::NoTrials);
        }
        Ok(Self {
            index,
            trials,
            collector: Collector::new(count),
            target: 0,
            completed: None,
        })
    }

    /// Run shares of iterations up to `iteration` (0 pauses).
    pub fn set_target(&mut self, iteration: usize) {
        self.target = iteration;
    }

    /// The trials as this participant holds them.
    pub fn trials(&self) -> &[Power] {
        &self.trials
    }

    /// The next (trial, iteration) whose share this participant still owes:
    /// the trial with the fewest completed iterations, lowest index first.
    fn next_job(&self) -> Option<(usize, usize)> {
        let mut order: Vec<usize> = (0..self.trials.len()).collect();
        order.sort_by_key(|&t| (self.trials[t].iteration(), t));
        order.into_iter().find_map(|t| {
            let p = &self.trials[t];
            let i = p.iteration() + 1;
            (!p.is_finished() && i <= self.target && !self.collector.has(t, i, self.index))
                .then_some((t, i))
        })
    }

    /// Runs this participant's next share, if any is due, and returns it to be
    /// sent to every other participant; it is also recorded here.
    pub fn compute_next(&mut self) -> Result<Option<Share>, SplitError> {
        let Some((t, iteration)) = self.next_job() else {
            return Ok(None);
        };
        let power = &mut self.trials[t];
        let range = share_range(power.settings().batch, self.index, self.collector.count());
        let weights = power.pending();
        let (model, settings, policy) = (*power.model(), power.settings().episode, power.policy());
        let returns = weights
            .into_iter()
            .skip(range.start)
            .take(range.len())
            .map(|w| episode_return(&model, policy, &settings, w))
            .collect();
        let share = Share {
            trial: t,
            iteration,
            from: self.index,
            returns,
            prior_return: power.noise_free_return(),
        };
        self.record(share.clone())?;
        Ok(Some(share))
    }

    /// Records another participant's share; returns the iterations it completed.
    pub fn receive(&mut self, share: Share) -> Result<Vec<(usize, IterReport)>, SplitError> {
        self.record(share)
    }

    /// From now on, keeps what each completed iteration gives an observer.
    pub fn report_completions(&mut self) {
        self.completed.get_or_insert_with(Vec::new);
    }

    /// The iterations completed since the last call (none unless
    /// [`Self::report_completions`] asked for them), oldest first.
    pub fn take_completed(&mut self) -> Vec<Completed> {
        self.completed
            .as_mut()
            .map(std::mem::take)
            .unwrap_or_default()
    }

    fn record(&mut self, share: Share) -> Result<Vec<(usize, IterReport)>, SplitError> {
        let (from, mut done) = (self.index, Vec::new());
        let completed = &mut self.completed;
        self.collector
            .receive_each(&mut self.trials, share, |t, report, power| {
                if let Some(list) = completed.as_mut() {
                    list.push(Completed::of(t, from, power, report.clone()));
                }
                done.push((t, report));
            })?;
        Ok(done)
    }
}

/// Builds a participant's trials: trial t from `initial` with seed `seed + t`.
pub fn new_trials(
    model: crate::model::Swm,
    initial: &Policy,
    settings: crate::learn::PowerSettings,
    seed: u64,
    trials: usize,
) -> Result<Vec<Power>, PowerError> {
    (0..trials.max(1) as u64)
        .map(|t| Power::new(model, initial.clone(), settings, seed.wrapping_add(t)))
        .collect()
}
