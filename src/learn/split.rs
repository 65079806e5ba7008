//! A PoWER run whose batches are split among several participants (the
//! browser's web workers), with the same result as one [`Power`] run.
//!
//! Every participant holds the same trials, so each draws the same
//! perturbations (NOTES.md: one stream per trial, a fixed order). Participant
//! k runs only its share of each batch, episodes `share_range(k)`, and sends
//! the returns to the others; whoever holds all shares of an iteration submits
//! them in order and so makes the same update. An observer (the page's main
//! thread) runs no batch episodes: it completes the iterations from the shares
//! (the update and the noise-free episode).
//! No clock, no threads: the messages are carried by the caller.

use std::collections::BTreeMap;
use std::ops::Range;

use serde::{Deserialize, Serialize};

use crate::control::Policy;
use crate::learn::episode::episode_return;
use crate::learn::power::{IterReport, Power};

/// One participant's returns for its share of a batch.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Share {
    /// Trial index.
    pub trial: usize,
    /// The iteration the batch belongs to (1-based).
    pub iteration: usize,
    /// The participant that ran it.
    pub from: usize,
    /// Returns of the episodes in `share_range(from)`, in order.
    pub returns: Vec<f64>,
    /// The trial's noise-free return before this iteration, as the sender
    /// computed it (a check that all participants agree).
    pub prior_return: f64,
}

/// Episodes of a batch of `batch` that participant `k` of `count` runs: contiguous, in order.
pub fn share_range(batch: usize, k: usize, count: usize) -> Range<usize> {
    let count = count.max(1);
    (k * batch / count)..((k + 1) * batch / count)
}

/// Assembles shares into batches and completes the iterations of a set of
/// trials, in each trial's order. Shares for later iterations wait.
#[derive(Debug, Default)]
pub struct Collector {
    count: usize,
    /// Per (trial, iteration), each participant's share so far.
    waiting: BTreeMap<(usize, usize), Vec<Option<Held>>>,
}

/// A share's returns and its sender's prior return.
type Held = (Vec<f64>, f64);

impl Collector {
    /// A collector for `count` participants.
    pub fn new(count: usize) -> Self {
        Self {
            count: count.max(1),
            waiting: BTreeMap::new(),
        }
    }

    /// Participants.
    pub fn count(&self) -> usize {
        self.count
    }

    /// True if participant `from`'s share of (trial, iteration) is held.
    pub fn has(&self, trial: usize, iteration: usize, from: usize) -> bool {
        self.waiting
            .get(&(trial, iteration))
            .and_then(|s| s.get(from))
            .is_some_and(Option::is_some)
    }

    /// Records a share and completes every iteration that is now full,
    /// adding the (trial, report) of each to `done` (also those completed
    /// before an error). A share for
    /// an unknown trial or participant, a completed iteration, or with the
    /// wrong length, is an error; a `prior_return` that disagrees with this
    /// copy of the trial (checked when its iteration comes due) too.
    pub fn receive<T: AsMut<Power>>(
        &mut self,
        trials: &mut [T],
        share: Share,
        done: &mut Vec<(usize, IterReport)>,
    ) -> Result<(), String> {
        let Some(power) = trials.get_mut(share.trial).map(AsMut::as_mut) else {
            return Err(format!("share for unknown trial {}", share.trial));
        };
        if share.from >= self.count {
            return Err(format!("share from unknown participant {}", share.from));
        }
        let batch = power.settings().batch;
        let want = share_range(batch, share.from, self.count).len();
        if share.returns.len() != want {
            return Err(format!(
                "share of {} returns, expected {want}",
                share.returns.len()
            ));
        }
        if share.iteration <= power.iteration() {
            return Err(format!(
                "share for iteration {} of trial {}, which is complete",
                share.iteration, share.trial
            ));
        }
        let slot = self
            .waiting
            .entry((share.trial, share.iteration))
            .or_insert_with(|| vec![None; self.count]);
        slot[share.from] = Some((share.returns, share.prior_return));
        while let Some(r) = self.complete(trials, share.trial)? {
            done.push((share.trial, r));
        }
        Ok(())
    }

    /// Submits trial t's next iteration if all its shares are held, after
    /// checking that every sender started from this copy's noise-free return.
    fn complete<T: AsMut<Power>>(
        &mut self,
        trials: &mut [T],
        t: usize,
    ) -> Result<Option<IterReport>, String> {
        let power = trials[t].as_mut();
        let key = (t, power.iteration() + 1);
        let full = self
            .waiting
            .get(&key)
            .is_some_and(|s| s.iter().all(Option::is_some));
        if power.is_finished() || !full {
            return Ok(None);
        }
        let shares: Vec<Held> = self
            .waiting
            .remove(&key)
            .into_iter()
            .flatten()
            .flatten()
            .collect();
        let prior = power.noise_free_return();
        if let Some(k) = shares.iter().position(|s| s.1.to_bits() != prior.to_bits()) {
            return Err(format!(
                "participant {k} disagrees on trial {t}'s return before iteration {}: {} vs {prior}",
                key.1, shares[k].1
            ));
        }
        let returns: Vec<f64> = shares.into_iter().flat_map(|s| s.0).collect();
        Ok(power.submit(&returns))
    }
}

/// One participant of a split run: its copy of the trials and its share index.
#[derive(Debug)]
pub struct SplitRun {
    index: usize,
    trials: Vec<Power>,
    collector: Collector,
    /// Do not start shares of iterations beyond this one.
    target: usize,
}

impl SplitRun {
    /// Participant `index` of `count`, holding `trials`; starts paused (target 0).
    pub fn new(trials: Vec<Power>, index: usize, count: usize) -> Result<Self, String> {
        if index >= count.max(1) {
            return Err(format!("participant {index} of {count}"));
        }
        if trials.is_empty() {
            return Err("a run needs at least one trial".into());
        }
        Ok(Self {
            index,
            trials,
            collector: Collector::new(count),
            target: 0,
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
    pub fn compute_next(&mut self) -> Result<Option<Share>, String> {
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
        self.collector
            .receive(&mut self.trials, share.clone(), &mut Vec::new())?;
        Ok(Some(share))
    }

    /// Records another participant's share; returns the iterations it completed.
    pub fn receive(&mut self, share: Share) -> Result<Vec<(usize, IterReport)>, String> {
        let mut done = Vec::new();
        self.collector.receive(&mut self.trials, share, &mut done)?;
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
) -> Result<Vec<Power>, String> {
    (0..trials.max(1) as u64)
        .map(|t| Power::new(model, initial.clone(), settings, seed.wrapping_add(t)))
        .collect()
}
