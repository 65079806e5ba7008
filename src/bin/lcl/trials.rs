//! Shared learning driver of `learn`, `reproduce` and `sweep`: seeded trials of
//! PoWER with each batch's episodes evaluated in parallel (rayon). The perturbations
//! are drawn by the core in a fixed order before evaluation, so results do not
//! depend on the number of threads.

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
    /// Best noise-free return.
    pub best_return: f64,
    /// The policy that earned it.
    pub best_policy: Policy,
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
    let mut out = Vec::with_capacity(trials);
    for t in 0..trials as u64 {
        let mut power =
            Power::new(*model, initial.clone(), *settings, seed + t).map_err(|e| e.to_string())?;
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
        out.push(Trial {
            seed: seed + t,
            returns: power.returns().to_vec(),
            best_return,
            best_policy: best.clone(),
        });
    }
    Ok(out)
}
