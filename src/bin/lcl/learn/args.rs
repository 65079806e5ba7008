//! The arguments of `lcl learn`.

use clap::Args;
use limit_cycle_lab::control::PolicyForm;
use limit_cycle_lab::learn::reward::RewardSet;
use limit_cycle_lab::model::Case;

use crate::args::parse_finite;
use crate::limits::{MAX_BATCH, MAX_HORIZON, MAX_ITERATIONS, MAX_TRIALS, count, seed};

/// Arguments of `lcl learn`.
#[derive(Args, Debug)]
pub struct LearnArgs {
    /// reference | slope-modified | mass-modified | custom.
    #[arg(long, value_parser = Case::parse)]
    pub case: Case,
    /// Override the case's slope (rad, -0.5 to 0.5).
    #[arg(long, value_parser = parse_finite, allow_hyphen_values = true)]
    pub slope: Option<f64>,
    /// Override the case's foot mass (kg, 1e-9 to 1).
    #[arg(long = "foot-mass", value_parser = parse_finite, allow_hyphen_values = true)]
    pub foot_mass: Option<f64>,
    /// pf | unconstrained | both (both forms, their curves side by side).
    #[arg(long, value_parser = parse_params)]
    pub param: Forms,
    /// PoWER iterations per trial, 0 to 1000000.
    #[arg(long, default_value_t = 30, value_parser = count::<0, MAX_ITERATIONS>, allow_hyphen_values = true)]
    pub iterations: usize,
    /// Number of trials, 1 to 10000; trial t uses seed S + t.
    #[arg(long, default_value_t = 1, value_parser = count::<1, MAX_TRIALS>, allow_hyphen_values = true)]
    pub trials: usize,
    /// Seed S, 0 to 18446744073709551615 (2^64 − 1), and S + trials − 1 at most that.
    #[arg(long, default_value_t = 0, value_parser = seed, allow_hyphen_values = true)]
    pub seed: u64,
    /// Perturbed episodes per iteration, 1 to 100000.
    #[arg(long, default_value_t = 100, value_parser = count::<1, MAX_BATCH>, allow_hyphen_values = true)]
    pub batch: usize,
    /// Best episodes kept per update, 1 to 100000 and at most --batch.
    #[arg(long, default_value_t = 10, value_parser = count::<1, MAX_BATCH>, allow_hyphen_values = true)]
    pub elite: usize,
    /// Steps per episode, 1 to 10000.
    #[arg(long, default_value_t = 10, value_parser = count::<1, MAX_HORIZON>, allow_hyphen_values = true)]
    pub horizon: usize,
    /// σ² at the start [default: the paper's for the case and form].
    #[arg(long = "variance-start", value_parser = parse_finite, allow_hyphen_values = true)]
    pub variance_start: Option<f64>,
    /// σ² at the end [default: the paper's].
    #[arg(long = "variance-end", value_parser = parse_finite, allow_hyphen_values = true)]
    pub variance_end: Option<f64>,
    /// Reward weights: listing (default, Policy_Eval.m) or paper (eq. 17).
    #[arg(long, default_value = "listing", value_parser = parse_reward)]
    pub reward: RewardSet,
    /// Start PoWER from the fitted policy (`fit`, the listing's
    /// `prior_knowledge = 1`) or from zero weights on its basis (`zero`,
    /// `prior_knowledge = 0`).
    #[arg(long, value_enum, default_value_t = Start::Fit)]
    pub from: Start,
    /// Write the best policy of the best trial here (checked before the work).
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
    /// Print JSON instead of a summary (no progress bar).
    #[arg(long)]
    pub json: bool,
}

/// Where learning starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Start {
    /// The fitted policy (inverse dynamics + least squares).
    Fit,
    /// Zero weights on the fitted policy's basis: no torque.
    Zero,
}

impl Start {
    /// The name in JSON.
    pub fn as_str(&self) -> &'static str {
        match self {
            Self::Fit => "fit",
            Self::Zero => "zero",
        }
    }
}

/// The forms to learn.
#[derive(Clone, Debug)]
pub struct Forms(pub Vec<PolicyForm>);

/// Parses "pf", "unconstrained" or "both".
pub fn parse_params(s: &str) -> Result<Forms, String> {
    match s {
        "both" => Ok(Forms(vec![PolicyForm::Unconstrained, PolicyForm::Pf])),
        other => PolicyForm::parse(other)
            .map(|p| Forms(vec![p]))
            .map_err(|e| format!("{e}, or \"both\"")),
    }
}

/// Parses "listing" or "paper".
pub fn parse_reward(s: &str) -> Result<RewardSet, String> {
    match s {
        "listing" => Ok(RewardSet::Listing),
        "paper" => Ok(RewardSet::Paper),
        other => Err(format!(
            "unknown reward set {other:?}: expected listing or paper"
        )),
    }
}
