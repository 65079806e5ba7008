//! Shared learning driver of `learn`, `reproduce`, `sweep`, `rescue` and
//! `figures`: seeded trials of PoWER with each batch's episodes evaluated in
//! parallel (rayon). The perturbations are drawn by the core in a fixed order
//! before evaluation, so results do not depend on the number of threads.

use indicatif::{ProgressBar, ProgressStyle};
use limit_cycle_lab::control::{Policy, PolicyForm};
use limit_cycle_lab::learn::episode::episode_return;
use limit_cycle_lab::learn::{Power, PowerSettings};
use limit_cycle_lab::model::{Case, Swm};
use rayon::prelude::*;

/// The outcome of one trial.
pub struct Trial {
    /// Seed of the trial's random stream.
    pub seed: u64,
    /// Noise-free returns J0..JN.
    pub returns: Vec<f64>,
    /// Best noise-free return (J0 included).
    pub best_return: f64,
    /// The policy that earned it.
    pub best_policy: Policy,
    /// Its iteration (0: the initial policy).
    pub best_iteration: usize,
    /// The best of the updated policies (iterations 1…I): policy, return,
    /// iteration; `None` with 0 iterations.
    pub best_updated: Option<(Policy, f64, usize)>,
}

/// Which noise-free policy of a trial is "the learned policy".
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "kebab-case")]
pub enum Select {
    /// The best among the updated policies (iterations 1…I), as the listing
    /// picks from `RL_log.D`; never the initial one.
    Updated,
    /// The best noise-free policy seen, the initial one included.
    BestSeen,
}

impl Select {
    /// The chosen policy of `t`, its return and its iteration. `Updated`
    /// with no iteration run falls back to the initial policy (iteration 0).
    pub fn pick<'a>(&self, t: &'a Trial) -> (&'a Policy, f64, usize) {
        match (self, &t.best_updated) {
            (Self::Updated, Some((p, j, i))) => (p, *j, *i),
            _ => (&t.best_policy, t.best_return, t.best_iteration),
        }
    }
}

/// The paper's exploration variances (σ²_start, σ²_end) for a case and form.
pub fn paper_variances(case: Case, param: PolicyForm) -> (f64, f64) {
    match (case, param) {
        (Case::MassModified, PolicyForm::Unconstrained) => (1e-5, 1e-10),
        (Case::MassModified, PolicyForm::Pf) => (1e-6, 1e-10),
        _ => (1e-6, 1e-11),
    }
}

/// Trial seeds S..S + T − 1 must fit in u64 (T is at least 1, checked by
/// the argument parser).
pub fn check_seeds(seed: u64, trials: usize) -> Result<(), String> {
    if seed.checked_add(trials.saturating_sub(1) as u64).is_none() {
        return Err(format!(
            "--seed {seed} with {trials} trials: trial seeds S + t would pass 2^64 − 1"
        ));
    }
    Ok(())
}

/// A progress bar on stderr, hidden when `hidden` (e.g. with --json) or not a
/// terminal. The CLI only calls methods that ignore a failed write to stderr
/// (`inc`, `set_message`, `finish_and_clear`); `set_tab_width` would panic.
pub fn progress(total: u64, hidden: bool, what: &str) -> ProgressBar {
    if hidden {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(total);
    if let Ok(style) =
        ProgressStyle::with_template("{msg:>24} [{bar:40}] {pos}/{len} iterations, ETA {eta}")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_message(what.to_string());
    bar
}

/// Runs trial t with seed `seed + t` for each t in 0..trials.
pub fn run_trials(
    model: &Swm,
    initial: &Policy,
    settings: &PowerSettings,
    seed: u64,
    trials: usize,
    bar: &ProgressBar,
) -> Result<Vec<Trial>, String> {
    (0..trials as u64)
        .map(|t| run_trial(model, initial, settings, seed + t, bar))
        .collect()
}

/// One trial of PoWER from `initial` with the random stream of `seed`.
pub fn run_trial(
    model: &Swm,
    initial: &Policy,
    settings: &PowerSettings,
    seed: u64,
    bar: &ProgressBar,
) -> Result<Trial, String> {
    let mut power =
        Power::new(*model, initial.clone(), *settings, seed).map_err(|e| e.to_string())?;
    while !power.is_finished() {
        let pending = power.pending();
        let episode = settings.episode;
        let returns: Vec<f64> = pending
            .into_par_iter()
            .map(|w| episode_return(model, initial, &episode, w))
            .collect();
        if power.submit(&returns).is_some() {
            bar.inc(1);
        }
    }
    let (best, best_return) = power.best();
    Ok(Trial {
        seed,
        returns: power.returns().to_vec(),
        best_return,
        best_policy: best.clone(),
        best_iteration: power.best_iteration(),
        best_updated: power.best_updated().map(|(p, j, i)| (p.clone(), j, i)),
    })
}
