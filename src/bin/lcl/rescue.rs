//! `lcl rescue`: which fitted policies fail on heavier feet and slopes (reach
//! no stable limit cycle from x0, Table 1's "walks"), and whether learning
//! (seeded trials with the paper's mass-modified variances) rescues them.

use clap::Args;
use indicatif::ProgressBar;
use limit_cycle_lab::benchmark::{criteria, limit_cycle_from_x0};
use limit_cycle_lab::control::{Policy, PolicyForm};
use limit_cycle_lab::learn::{EpisodeSettings, PowerSettings, rollout};
use limit_cycle_lab::model::{Case, Swm, SwmParams};
use limit_cycle_lab::sim::StepOptions;
use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};
use serde_json::{Value, json};

use crate::error::CliResult;
use crate::limits::{MAX_ITERATIONS, MAX_TRIALS, count};
use crate::out_file::{check_out, save_and_print};
use crate::output::Out;
use crate::trials::{Select, paper_variances, progress, run_trials};

/// Arguments of `lcl rescue`.
#[derive(Args, Debug)]
pub struct RescueArgs {
    /// Trials per failing policy, 1 to 10000.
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

/// Foot masses of the rescue search, kg.
pub const RESCUE_FOOT_MASSES: [f64; 5] = [0.01, 0.02, 0.05, 0.1, 0.2];
/// Slopes of the rescue search, rad.
pub const RESCUE_SLOPES: [f64; 3] = [-0.002, 0.0, 0.002];
/// Steps a policy must walk to count as walking.
const WALK_STEPS: usize = 10;

/// Runs `lcl rescue`.
pub fn run(a: &RescueArgs, out: &mut Out) -> CliResult {
    check_out(a.out.as_deref())?;
    let data = TrainingData::generate()?;
    let options = StepOptions::thesis_with_retry();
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
                let initial = fit_policy(&data, &target, param, &FitSettings::default())?.policy;
                let c = criteria(&model, Some(&initial), WALK_STEPS, &options);
                let learning = if c.limit_cycle {
                    Value::Null
                } else {
                    rescue(&model, &initial, param, a)?
                };
                bar.inc(1);
                let initial_return = rollout(&model, &initial, &EpisodeSettings::default()).ret;
                rows.push(
                    json!({"foot_mass": foot_mass, "slope": slope, "param": param.as_str(),
                    "initial_walks": c.walks, "initial_limit_cycle": c.limit_cycle,
                    "initial_lc": c.lc, "initial_retries": c.retries,
                    "initial_return": initial_return, "learning": learning}),
                );
            }
        }
    }
    bar.finish_and_clear();
    if !a.json {
        for r in &rows {
            writeln!(
                out,
                "m_f {:>5} γ {:>7} {:>13}: initial walks {:<5} limit cycle {:<5} learning {}",
                r["foot_mass"],
                r["slope"],
                r["param"].as_str().unwrap_or(""),
                r["initial_walks"],
                r["initial_limit_cycle"],
                r["learning"]
            )?;
        }
    }
    save_and_print(&json!({"rows": rows}), a.out.as_deref(), a.json, out)
}

/// Learning from a failing `initial` policy: the seeds of the trials whose
/// best policy walks 10 steps, of those whose best updated policy reaches a
/// stable cycle, and every trial's best returns.
fn rescue(
    model: &Swm,
    initial: &Policy,
    param: PolicyForm,
    a: &RescueArgs,
) -> Result<Value, String> {
    let (vs, ve) = paper_variances(Case::MassModified, param);
    let settings = PowerSettings {
        iterations: a.iterations,
        variance_start: vs,
        variance_end: ve,
        ..PowerSettings::paper()
    };
    let trials = run_trials(
        model,
        initial,
        &settings,
        0,
        a.trials,
        &ProgressBar::hidden(),
    )?;
    let options = StepOptions::thesis_with_retry();
    let walking: Vec<u64> = trials
        .iter()
        .filter(|t| criteria(model, Some(&t.best_policy), WALK_STEPS, &options).walks)
        .map(|t| t.seed)
        .collect();
    let mut cycling = Vec::new();
    for t in &trials {
        let (p, _, _) = Select::Updated.pick(t);
        if limit_cycle_from_x0(model, p, WALK_STEPS, &options)
            .map_err(|e| e.to_string())?
            .is_some()
        {
            cycling.push(t.seed);
        }
    }
    let best_returns: Vec<f64> = trials.iter().map(|t| t.best_return).collect();
    let updated: Vec<f64> = trials.iter().map(|t| Select::Updated.pick(t).1).collect();
    Ok(
        json!({"trials": a.trials, "walking_seeds": walking, "limit_cycle_seeds": cycling,
        "best_returns": best_returns, "best_updated_returns": updated}),
    )
}
