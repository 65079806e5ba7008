//! `lcl sweep`: the exploration-variance sweep over both cases, both forms and
//! both reward sets (the arguments are shared with `lcl rescue`).

#![allow(clippy::disallowed_methods)] // the CLI may read the clock to report seconds

mod point;
mod table;

use std::time::Instant;

use clap::Args;
use limit_cycle_lab::control::PolicyForm;
use limit_cycle_lab::learn::PowerSettings;
use limit_cycle_lab::learn::reward::RewardSet;
use limit_cycle_lab::model::{Case, Swm};
use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};
use serde_json::json;

use crate::error::CliResult;
use crate::limits::{MAX_ITERATIONS, MAX_TRIALS, count};
use crate::out_file::{check_out, save_and_print};
use crate::output::Out;
use crate::trials::progress;

/// Arguments of `lcl sweep` and `lcl rescue`.
#[derive(Args, Debug)]
pub struct SweepArgs {
    /// Trials per point (per failing policy for `rescue`), 1 to 10000.
    #[arg(long, default_value_t = 5, value_parser = count::<1, MAX_TRIALS>, allow_hyphen_values = true)]
    pub trials: usize,
    /// Iterations per trial, 0 to 1000000.
    #[arg(long, default_value_t = 30, value_parser = count::<0, MAX_ITERATIONS>, allow_hyphen_values = true)]
    pub iterations: usize,
    /// Write the JSON here (it is also printed with --json); checked before the work.
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// σ²_start values of the sweep; σ²_end = σ²_start × 1e-5 (computed as σ²_start / 1e5,
/// which gives the round values 1e-10 … 1e-15).
pub const VARIANCES: [f64; 6] = [1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10];
/// The cases, forms and reward sets of the sweep.
const CASES: [Case; 2] = [Case::SlopeModified, Case::MassModified];
const FORMS: [PolicyForm; 2] = [PolicyForm::Unconstrained, PolicyForm::Pf];
const REWARDS: [RewardSet; 2] = [RewardSet::Listing, RewardSet::Paper];

/// Runs `lcl sweep`.
pub fn run(a: &SweepArgs, out: &mut Out) -> CliResult {
    check_out(a.out.as_deref())?;
    let t0 = Instant::now();
    let data = TrainingData::generate()?;
    let points_per_trial = VARIANCES.len() * CASES.len() * FORMS.len() * REWARDS.len();
    let bar = progress(
        (points_per_trial * a.trials * a.iterations) as u64,
        a.json,
        "σ² sweep",
    );
    let mut points = Vec::new();
    for case in CASES {
        let target = case.params().ok_or("case without model")?;
        let model = Swm::new(target).map_err(|e| e.to_string())?;
        for param in FORMS {
            let initial = fit_policy(&data, &target, param, &FitSettings::default())?.policy;
            for reward in REWARDS {
                for vs in VARIANCES {
                    let at = point::Point {
                        case,
                        param,
                        reward,
                        variance_start: vs,
                    };
                    points.push(at.run(&model, &initial, (a.trials, a.iterations), &bar)?);
                }
            }
        }
    }
    bar.finish_and_clear();
    let base = PowerSettings::default();
    let value = json!({
        "trials": a.trials, "iterations": a.iterations, "seed": 0,
        "batch": base.batch, "elite": base.elite, "horizon": base.episode.horizon,
        "tolerances": base.episode.tolerances,
        "fields": {
            "initial_return": "noise-free return J0 of the fitted policy",
            "mean_final_return": "mean over trials of the noise-free return after the last iteration",
            "mean_best_return": "mean over trials of the best noise-free return (J0 included)",
            "mean_work_per_step": "mean over trials of the actuator work per step of the trial's best policy, J",
        },
        "points": points, "seconds": t0.elapsed().as_secs_f64(),
    });
    if !a.json {
        table::print(&points, out)?;
    }
    save_and_print(&value, a.out.as_deref(), a.json, out)
}
