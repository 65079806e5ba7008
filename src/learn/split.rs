//! A PoWER run whose batches are split among several participants (the
//! browser's web workers), with the same result as one [`Power`] run.
//!
//! Every participant holds the same trials, so each draws the same
//! perturbations (docs/conventions.md: one stream per trial, a fixed order). Participant
//! k runs only its share of each batch, episodes `share_range(k)`, and sends
//! the returns to the others; whoever holds all shares of an iteration submits
//! them in order and so makes the same update. An observer (the page's main
//! thread) runs no episodes: participant 0 sends it each iteration it
//! completed ([`Completed`]), which the observer adopts into its own copy
//! ([`Power::adopt`]), so it can go on alone from there. A [`Collector`]
//! completes iterations from the shares.
//! No clock, no threads: the messages are carried by the caller.

use std::collections::BTreeMap;
use std::ops::Range;

use serde::{Deserialize, Serialize};

use crate::learn::power::{IterReport, Power};
use crate::learn::{AdoptError, PowerError};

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
    /// A completed iteration does not fit the observer's copy.
    #[error(transparent)]
    Adopt(#[from] AdoptError),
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

/// An iteration a participant completed, sent to an observer (the page),
/// which adopts it ([`Power::adopt`]) instead of completing it from the shares.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Completed {
    /// Trial index.
    pub trial: usize,
    /// The participant that completed it.
    pub from: usize,
    /// The trial's noise-free return before the iteration (a check that both copies agree).
    pub prior_return: f64,
    /// The policy's weights after the update.
    pub weights: Vec<f64>,
    /// The iteration's report.
    pub report: IterReport,
}

impl Completed {
    /// What trial `t` of `power` just completed, as its participant `from` sends it.
    pub fn of(t: usize, from: usize, power: &Power, report: IterReport) -> Self {
        let returns = power.returns();
        Self {
            trial: t,
            from,
            prior_return: returns[returns.len().saturating_sub(2)],
            weights: power.policy().weights().to_vec(),
            report,
        }
    }

    /// Adopts the iteration into the observer's copy of its trial; the
    /// trial and its report. A trial or prior return that does not fit is an error.
    pub fn adopt_into<T: AsMut<Power>>(
        self,
        trials: &mut [T],
    ) -> Result<(usize, IterReport), SplitError> {
        let power = trials
            .get_mut(self.trial)
            .ok_or(SplitError::UnknownTrial(self.trial))?
            .as_mut();
        let ours = power.noise_free_return();
        if self.prior_return.to_bits() != ours.to_bits() {
            return Err(SplitError::Disagrees {
                participant: self.from,
                trial: self.trial,
                iteration: self.report.iteration,
                theirs: self.prior_return,
                ours,
            });
        }
        let report = power.adopt(self.weights, &self.report)?;
        Ok((self.trial, report))
    }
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
        self.receive_each(trials, share, |t, r, _| done.push((t, r)))
    }

    /// As [`Self::receive`], calling `on_done(trial, report, power)` after
    /// each completed iteration, with the trial as that iteration left it.
    pub fn receive_each<T: AsMut<Power>>(
        &mut self,
        trials: &mut [T],
        share: Share,
        mut on_done: impl FnMut(usize, IterReport, &Power),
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
            on_done(share.trial, r, trials[share.trial].as_mut());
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
