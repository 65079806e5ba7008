//! `lcl sweep`: the exploration-variance sweep, and `lcl rescue`: which fitted
//! policies fail to walk on heavier feet and slopes, and whether learning rescues them.

#![allow(clippy::disallowed_methods)] // the CLI may read the clock to report seconds

use std::time::Instant;

use clap::Args;
use limit_cycle_lab::benchmark::criteria;
use limit_cycle_lab::control::PolicyForm;
use limit_cycle_lab::learn::reward::{RewardSet, RewardWeights};
use limit_cycle_lab::learn::{EpisodeSettings, PowerSettings, rollout};
use limit_cycle_lab::model::{Case, Swm, SwmParams};
use limit_cycle_lab::sim::StepOptions;
use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};
use serde_json::{Value, json};

use crate::args::print_json;
use crate::learn::{check_trials, check_writable};
use crate::trials::{paper_variances, progress, run_trials};

/// Arguments of `lcl sweep` and `lcl rescue`.
#[derive(Args, Debug)]
pub struct SweepArgs {
    /// Trials per point (per failing policy for `rescue`).
    #[arg(long, default_value_t = 5, allow_negative_numbers = true)]
    pub trials: usize,
    /// Iterations per trial.
    #[arg(long, default_value_t = 30, allow_negative_numbers = true)]
    pub iterations: usize,
    /// Write the JSON here (it is also printed with --json).
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// σ²_start values of the sweep; σ²_end = σ²_start × 1e-5 (computed as σ²_start / 1e5,
/// which gives the round values 1e-10 … 1e-15).
pub const VARIANCES: [f64; 6] = [1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10];

fn write_or_print(
    value: &Value,
    out: &Option<std::path::PathBuf>,
    json_flag: bool,
) -> Result<(), String> {
    if let Some(path) = out {
        let text = serde_json::to_string_pretty(value).map_err(|e| e.to_string())?;
        std::fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    if json_flag { print_json(value) } else { Ok(()) }
}

/// Checks the trial count and the --out path before any work.
fn check(a: &SweepArgs) -> Result<(), String> {
    check_trials(0, a.trials)?;
    if let Some(path) = &a.out {
        check_writable(path)?;
    }
    Ok(())
}

/// Runs `lcl sweep`.
pub fn run(a: &SweepArgs) -> Result<(), String> {
    check(a)?;
    let t0 = Instant::now();
    let data = TrainingData::generate().map_err(|e| e.to_string())?;
    let cases = [Case::SlopeModified, Case::MassModified];
    let params = [PolicyForm::Unconstrained, PolicyForm::Pf];
    let rewards = [RewardSet::Listing, RewardSet::Paper];
    let total =
        (VARIANCES.len() * cases.len() * params.len() * rewards.len() * a.trials * a.iterations)
            as u64;
    let bar = progress(total, a.json, "σ² sweep");
    let mut points = Vec::new();
    for case in cases {
        let target = case.params().ok_or("case without model")?;
        let model = Swm::new(target).map_err(|e| e.to_string())?;
        for param in params {
            let initial = fit_policy(&data, &target, param, &FitSettings::default())
                .map_err(|e| e.to_string())?
                .policy;
            for reward in rewards {
                for vs in VARIANCES {
                    let settings = PowerSettings {
                        iterations: a.iterations,
                        variance_start: vs,
                        variance_end: vs / 1e5,
                        episode: EpisodeSettings {
                            reward: RewardWeights::of(reward),
                            ..EpisodeSettings::default()
                        },
                        ..PowerSettings::default()
                    };
                    let trials = run_trials(&model, &initial, &settings, 0, a.trials, &bar)?;
                    let n = trials.len() as f64;
                    let final_mean = trials
                        .iter()
                        .map(|t| *t.returns.last().unwrap_or(&0.0))
                        .sum::<f64>()
                        / n;
                    let best_mean = trials.iter().map(|t| t.best_return).sum::<f64>() / n;
                    let work = trials
                        .iter()
                        .map(|t| rollout(&model, &t.best_policy, &settings.episode).work_per_step)
                        .sum::<f64>()
                        / n;
                    let initial_return = trials.first().map_or(0.0, |t| t.returns[0]);
                    points.push(json!({
                        "case": case.as_str(), "param": param.as_str(), "reward": reward,
                        "variance_start": vs, "variance_end": vs / 1e5,
                        "initial_return": initial_return, "mean_final_return": final_mean,
                        "mean_best_return": best_mean, "mean_work_per_step": work,
                    }));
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
        println!(
            "{:>15} {:>13} {:>8} {:>8} {:>9} {:>10} {:>10} {:>12}",
            "case", "param", "reward", "σ²start", "J0", "final J", "best J", "work/step J"
        );
        for p in &points {
            println!(
                "{:>15} {:>13} {:>8} {:>8.0e} {:>9.4} {:>10.4} {:>10.4} {:>12.6}",
                p["case"].as_str().unwrap_or(""),
                p["param"].as_str().unwrap_or(""),
                p["reward"].as_str().unwrap_or(""),
                p["variance_start"].as_f64().unwrap_or(0.0),
                p["initial_return"].as_f64().unwrap_or(0.0),
                p["mean_final_return"].as_f64().unwrap_or(0.0),
                p["mean_best_return"].as_f64().unwrap_or(0.0),
                p["mean_work_per_step"].as_f64().unwrap_or(0.0)
            );
        }
    }
    write_or_print(&value, &a.out, a.json)
}

/// Foot masses (kg) and slopes (rad) of the rescue search.
pub const RESCUE_FOOT_MASSES: [f64; 5] = [0.01, 0.02, 0.05, 0.1, 0.2];
/// Slopes of the rescue search, rad.
pub const RESCUE_SLOPES: [f64; 3] = [-0.002, 0.0, 0.002];

/// Runs `lcl rescue`.
pub fn run_rescue(a: &SweepArgs) -> Result<(), String> {
    check(a)?;
    let data = TrainingData::generate().map_err(|e| e.to_string())?;
    let options = StepOptions::default();
    let mut rows = Vec::new();
    let bar = progress(
        (RESCUE_FOOT_MASSES.len() * RESCUE_SLOPES.len() * 2) as u64,
        a.json,
        "rescue search",
    );
    for foot_mass in RESCUE_FOOT_MASSES {
        for slope in RESCUE_SLOPES {
            let target = SwmParams::with_slope_and_foot_mass(slope, foot_mass);
            let model = Swm::new(target).map_err(|e| e.to_string())?;
            for param in [PolicyForm::Unconstrained, PolicyForm::Pf] {
                let initial = fit_policy(&data, &target, param, &FitSettings::default())
                    .map_err(|e| e.to_string())?
                    .policy;
                let before = criteria(&model, Some(&initial), 10, &options);
                let mut learned = Value::Null;
                if !before.walks {
                    let (vs, ve) = paper_variances(Case::MassModified, param);
                    let settings = PowerSettings {
                        iterations: a.iterations,
                        variance_start: vs,
                        variance_end: ve,
                        ..PowerSettings::default()
                    };
                    let trials = run_trials(
                        &model,
                        &initial,
                        &settings,
                        0,
                        a.trials,
                        &indicatif::ProgressBar::hidden(),
                    )?;
                    let walking: Vec<u64> = trials
                        .iter()
                        .filter(|t| criteria(&model, Some(&t.best_policy), 10, &options).walks)
                        .map(|t| t.seed)
                        .collect();
                    learned = json!({"trials": a.trials, "walking_seeds": walking, "best_returns": trials.iter().map(|t| t.best_return).collect::<Vec<_>>()});
                }
                bar.inc(1);
                rows.push(json!({"foot_mass": foot_mass, "slope": slope, "param": param.as_str(), "initial_walks": before.walks, "initial_return": rollout(&model, &initial, &EpisodeSettings::default()).ret, "learning": learned}));
            }
        }
    }
    bar.finish_and_clear();
    let value = json!({"rows": rows});
    if !a.json {
        for r in &rows {
            println!(
                "m_f {:>5} γ {:>7} {:>13}: initial walks {:<5} learning {}",
                r["foot_mass"],
                r["slope"],
                r["param"].as_str().unwrap_or(""),
                r["initial_walks"],
                r["learning"]
            );
        }
    }
    write_or_print(&value, &a.out, a.json)
}
