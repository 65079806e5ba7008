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
use crate::learn::PowerError;
use crate::learn::episode::episode_return;
use crate::learn::power::{IterReport, Power};

/// A share or a participant that does not fit the run.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SplitError {
    /// A share for a trial the run does not have.
    #[error("share for unknown trial {0}")]
    UnknownTrial(usize),
    /// A share from a participant index beyond the count.
    #[error("share from unknown participant {0}")]
    UnknownParticipant(usize),
    /// A share of the wrong number of returns.
    #[error("share of {got} returns, expected {expected}")]
    ShareLength {
        /// Returns in the share.
        got: usize,
        /// Returns of the sender's share range.
        expected: usize,
    },
    /// A share for an iteration that is already complete.
    #[error("share for iteration {iteration} of trial {trial}, which is complete")]
    Complete {
        /// The share's iteration.
        iteration: usize,
        /// The share's trial.
        trial: usize,
    },
    /// A sender started from another noise-free return than this copy.
    #[error(
        "participant {participant} disagrees on trial {trial}'s return before iteration {iteration}: {theirs} vs {ours}"
    )]
    Disagrees {
        /// The sender.
        participant: usize,
        /// The trial.
        trial: usize,
        /// The iteration being completed.
        iteration: usize,
        /// The sender's prior return.
        theirs: f64,
        /// This copy's.
        ours: f64,
    },
    /// A participant index beyond the count.
    #[error("participant {index} of {count}")]
    BadIndex {
        /// The index.
        index: usize,
        /// The participants.
        count: usize,
    },
    /// A run without trials.
    #[error("a run needs at least one trial")]
    NoTrials,
    /// The learning settings make no run.
    #[error(transparent)]
    Power(#[from] PowerError),
}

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
    ) -> Result<(), SplitError> {
        let Some(power) = trials.get_mut(share.trial).map(AsMut::as_mut) else {
            return Err(SplitError::UnknownTrial(share.trial));
        };
        if share.from >= self.count {
            return Err(SplitError::UnknownParticipant(share.from));
        }
        let batch = power.settings().batch;
        let expected = share_range(batch, share.from, self.count).len();
        if share.returns.len() != expected {
            return Err(SplitError::ShareLength {
                got: share.returns.len(),
                expected,
            });
        }
        if share.iteration <= power.iteration() {
            return Err(SplitError::Complete {
                iteration: share.iteration,
                trial: share.trial,
            });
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
    ) -> Result<Option<IterReport>, SplitError> {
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
            return Err(SplitError::Disagrees {
                participant: k,
                trial: t,
                iteration: key.1,
                theirs: shares[k].1,
                ours: prior,
            });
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
        self.collector
            .receive(&mut self.trials, share.clone(), &mut Vec::new())?;
        Ok(Some(share))
    }

    /// Records another participant's share; returns the iterations it completed.
    pub fn receive(&mut self, share: Share) -> Result<Vec<(usize, IterReport)>, SplitError> {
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
) -> Result<Vec<Power>, PowerError> {
    (0..trials.max(1) as u64)
        .map(|t| Power::new(model, initial.clone(), settings, seed.wrapping_add(t)))
        .collect()
}
