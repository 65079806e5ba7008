//! PoWER as a step-able state machine (thesis Algorithm 2, listings D-3-1 to D-3-3).
//!
//! Each iteration i = 1..I draws a batch of perturbations ε ~ N(0, σ_i² I) with
//! σ_i² = σ²_start + (σ²_end − σ²_start)·i/I, runs one episode per perturbed
//! policy, keeps the k best, updates w ← w + Σ ε J / (Σ J + 1e-10), and runs a
//! noise-free episode. [`Power::advance`] does at most a budget of episodes, so a
//! UI frame can do a slice; [`Power::next_iter`] finishes an iteration.

use crate::job::{Budget, Job, Progress, step_units};
use serde::{Deserialize, Serialize};

use crate::control::Policy;
use crate::learn::episode::{episode_return, rollout};
use crate::learn::noise::Gaussian;
use crate::learn::power_settings::{PowerError, PowerSettings};
use crate::math;
use crate::model::Swm;

mod adopt;
pub use crate::learn::power_update::power_update;
pub use adopt::AdoptError;

/// What one iteration produced.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct IterReport {
    /// Iteration number (1-based).
    pub iteration: usize,
    /// σ² used.
    pub variance: f64,
    /// Noise-free return after the update.
    pub noise_free_return: f64,
    /// Mean of the batch returns.
    pub batch_mean: f64,
    /// Best batch return.
    pub batch_best: f64,
    /// Best noise-free return so far (the initial policy included).
    pub best_return: f64,
}

/// The learner's state.
///
/// ```
/// use limit_cycle_lab::control::rbf::RbfBasis;
/// use limit_cycle_lab::prelude::*;
///
/// // The passive walker on flat ground as the start: a PF policy of zero
/// // weights over 5 centres along the step, which PoWER then perturbs.
/// let centers = vec![[0.15, 0.3], [0.1, 0.2], [0.0, 0.0], [-0.1, -0.2], [-0.15, -0.3]];
/// let basis = RbfBasis::new(centers, 1.0 / 0.1745)?;
/// let zero = Policy::new(PolicyForm::Pf, basis, vec![0.0; 5])?;
/// let flat = Swm::new(Case::SlopeModified.params().ok_or("a thesis case")?)?;
/// let settings = PowerSettings { batch: 6, elite: 2, iterations: 2, ..PowerSettings::teaching() };
/// let mut power = Power::new(flat, zero, settings, 7)?;
/// while power.next_iter().is_some() {}
/// assert_eq!(power.returns().len(), 3); // J0, J1, J2
/// assert!(power.best().1 >= power.returns()[0]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug)]
pub struct Power {
    settings: PowerSettings,
    model: Swm,
    policy: Policy,
    noise: Gaussian,
    iteration: usize,
    perturbations: Vec<Vec<f64>>,
    batch_returns: Vec<f64>,
    noise_free_return: f64,
    best: Policy,
    best_return: f64,
    best_iteration: usize,
    best_updated: Option<(Policy, f64, usize)>,
    returns: Vec<f64>,
}

/// Returns reserved when a run starts (its whole run, up to this many
/// iterations: 32 KiB, as runs of up to a million iterations are allowed),
/// so a run's record is not reallocated as it learns.
const RETURNS_RESERVE: usize = 1 << 12;

impl Power {
    /// Starts from `initial` on `model`, with the random stream of `seed`; runs the noise-free initial episode.
    pub fn new(
        model: Swm,
        initial: Policy,
        settings: PowerSettings,
        seed: u64,
    ) -> Result<Self, PowerError> {
        settings.validate()?;
        let j0 = rollout(&model, &initial, &settings.episode).ret;
        let mut returns = Vec::with_capacity(settings.iterations.min(RETURNS_RESERVE) + 1);
        returns.push(j0);
        Ok(Self {
            settings,
            model,
            best: initial.clone(),
            policy: initial,
            noise: Gaussian::new(seed),
            iteration: 0,
            perturbations: Vec::new(),
            batch_returns: Vec::new(),
            noise_free_return: j0,
            best_return: j0,
            best_iteration: 0,
            best_updated: None,
            returns,
        })
    }

    /// The model the episodes run on.
    pub fn model(&self) -> &Swm {
        &self.model
    }

    /// The settings.
    pub fn settings(&self) -> &PowerSettings {
        &self.settings
    }

    /// Completed iterations.
    pub fn iteration(&self) -> usize {
        self.iteration
    }

    /// True when all iterations are done.
    pub fn is_finished(&self) -> bool {
        self.iteration >= self.settings.iterations
    }

    /// The current (mean) policy.
    pub fn policy(&self) -> &Policy {
        &self.policy
    }

    /// The policy with the best noise-free return so far, and that return.
    pub fn best(&self) -> (&Policy, f64) {
        (&self.best, self.best_return)
    }

    /// The iteration (0 for the initial policy) of [`best`](Self::best).
    pub fn best_iteration(&self) -> usize {
        self.best_iteration
    }

    /// The best noise-free policy among the updated ones (iterations 1…I, the
    /// listing's `RL_log.D`, never the initial one), its return and its
    /// iteration; the first of equal returns. `None` before iteration 1.
    pub fn best_updated(&self) -> Option<(&Policy, f64, usize)> {
        self.best_updated.as_ref().map(|(p, j, i)| (p, *j, *i))
    }

    /// Noise-free returns: `[J0, J1, …]`, J0 for the initial policy.
    pub fn returns(&self) -> &[f64] {
        &self.returns
    }

    /// Noise-free return of the current policy.
    pub fn noise_free_return(&self) -> f64 {
        self.noise_free_return
    }

    /// Returns of the batch in progress (or the last batch).
    pub fn batch_returns(&self) -> &[f64] {
        &self.batch_returns
    }

    /// σ² of the iteration in progress.
    pub fn variance(&self) -> f64 {
        self.settings.variance(self.iteration + 1)
    }

    /// Episodes left in the current iteration (batch + the noise-free one).
    pub fn episodes_left_in_iteration(&self) -> usize {
        if self.perturbations.is_empty() {
            self.settings.batch + 1
        } else {
            self.settings.batch - self.batch_returns.len() + 1
        }
    }

    /// Draws the batch: perturbation k, weight j, in that order.
    fn draw_batch(&mut self) {
        let sigma = math::sqrt(self.variance().max(0.0));
        let n = self.policy.weights().len();
        self.perturbations = (0..self.settings.batch)
            .map(|_| (0..n).map(|_| sigma * self.noise.sample()).collect())
            .collect();
        self.batch_returns.clear();
    }

    /// The perturbed weights of the batch in progress that still need an episode.
    pub fn pending(&mut self) -> Vec<Vec<f64>> {
        if self.is_finished() {
            return Vec::new();
        }
        if self.perturbations.is_empty() {
            self.draw_batch();
        }
        let w = self.policy.weights();
        self.perturbations[self.batch_returns.len()..]
            .iter()
            .map(|eps| w.iter().zip(eps).map(|(a, b)| a + b).collect())
            .collect()
    }

    /// Records returns of pending episodes (in order), e.g. evaluated in parallel
    /// or elsewhere; draws the batch first if [`pending`](Self::pending) has not.
    /// Completes the iteration when the batch is full.
    pub fn submit(&mut self, returns: &[f64]) -> Option<IterReport> {
        if self.is_finished() {
            return None;
        }
        if self.perturbations.is_empty() {
            self.draw_batch();
        }
        let room = self.settings.batch.saturating_sub(self.batch_returns.len());
        self.batch_returns.extend(
            returns
                .iter()
                .take(room)
                .map(|&j| if j.is_finite() { j.max(0.0) } else { 0.0 }),
        );
        (self.batch_returns.len() == self.settings.batch).then(|| self.finish_iteration())
    }

    /// Runs at most `budget` episodes; returns a report when an iteration completes.
    pub fn advance(&mut self, budget: usize) -> Option<IterReport> {
        if self.is_finished() || budget == 0 {
            return None;
        }
        if self.perturbations.is_empty() {
            self.draw_batch();
        }
        // The perturbed weights of only the episodes run now (as `pending` gives them).
        let w = self.policy.weights();
        let returns: Vec<f64> = self.perturbations[self.batch_returns.len()..]
            .iter()
            .take(budget)
            .map(|eps| {
                let perturbed = w.iter().zip(eps).map(|(a, b)| a + b).collect();
                episode_return(&self.model, &self.policy, &self.settings.episode, perturbed)
            })
            .collect();
        self.submit(&returns)
    }

    /// Finishes the current iteration and returns its report.
    pub fn next_iter(&mut self) -> Option<IterReport> {
        while !self.is_finished() {
            if let Some(r) = self.advance(usize::MAX) {
                return Some(r);
            }
        }
        None
    }

    fn finish_iteration(&mut self) -> IterReport {
        let variance = self.variance();
        let delta = power_update(
            &self.perturbations,
            &self.batch_returns,
            self.settings.elite,
        );
        let w: Vec<f64> = self
            .policy
            .weights()
            .iter()
            .zip(&delta)
            .map(|(a, d)| a + d)
            .collect();
        if let Ok(p) = self.policy.with_weights(w) {
            self.policy = p;
        }
        let j = rollout(&self.model, &self.policy, &self.settings.episode).ret;
        let n = self.batch_returns.len().max(1) as f64;
        let batch_mean = self.batch_returns.iter().sum::<f64>() / n;
        let batch_best = self.batch_returns.iter().copied().fold(0.0, f64::max);
        self.perturbations.clear();
        self.record(variance, j, batch_mean, batch_best)
    }

    /// Ends the iteration with the updated policy in place and its noise-free return `j`.
    fn record(&mut self, variance: f64, j: f64, batch_mean: f64, batch_best: f64) -> IterReport {
        self.iteration += 1;
        self.noise_free_return = j;
        if j > self.best_return {
            self.best_return = j;
            self.best = self.policy.clone();
            self.best_iteration = self.iteration;
        }
        if self.best_updated.as_ref().is_none_or(|(_, b, _)| j > *b) {
            self.best_updated = Some((self.policy.clone(), j, self.iteration));
        }
        self.returns.push(j);
        IterReport {
            iteration: self.iteration,
            variance,
            noise_free_return: j,
            batch_mean,
            batch_best,
            best_return: self.best_return,
        }
    }
}

impl Job for Power {
    type Input<'a> = ();
    /// Each iteration's report as it completes; `None` once the run is finished.
    type Output = Option<IterReport>;

    /// Episodes, one at a time, until an iteration completes or `budget`
    /// runs out; step again for the next iteration.
    fn step(&mut self, (): (), budget: &Budget) -> Progress<Self::Output> {
        step_units(budget, || {
            if self.is_finished() {
                return Some(None);
            }
            self.advance(1).map(Some)
        })
    }
}

impl AsMut<Power> for Power {
    fn as_mut(&mut self) -> &mut Power {
        self
    }
}
