//! `lcl rescue`: which fitted policies fail on heavier feet and slopes, and
//! whether learning (seeded trials with the paper's mass-modified variances)
//! rescues them.

use indicatif::ProgressBar;
use limit_cycle_lab::benchmark::criteria;
use limit_cycle_lab::control::{Policy, PolicyForm};
use limit_cycle_lab::learn::{EpisodeSettings, PowerSettings, rollout};
use limit_cycle_lab::model::{Case, Swm, SwmParams};
use limit_cycle_lab::sim::StepOptions;
use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};
use serde_json::{Value, json};

use crate::error::CliResult;
use crate::out_file::{check_out, save_and_print};
use crate::output::Out;
use crate::sweep::SweepArgs;
use crate::trials::{paper_variances, progress, run_trials};

/// Foot masses of the rescue search, kg.
pub const RESCUE_FOOT_MASSES: [f64; 5] = [0.01, 0.02, 0.05, 0.1, 0.2];
/// Slopes of the rescue search, rad.
pub const RESCUE_SLOPES: [f64; 3] = [-0.002, 0.0, 0.002];
/// Steps a policy must walk to count as walking.
const WALK_STEPS: usize = 10;

/// Runs `lcl rescue`.
pub fn run(a: &SweepArgs, out: &mut Out) -> CliResult {
    check_out(a.out.as_deref())?;
    let data = TrainingData::generate()?;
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
                let initial = fit_policy(&data, &target, param, &FitSettings::default())?.policy;
                let walks = criteria(&model, Some(&initial), WALK_STEPS, &options).walks;
                let learning = if walks {
                    Value::Null
                } else {
                    rescue(&model, &initial, param, a)?
                };
                bar.inc(1);
                let initial_return = rollout(&model, &initial, &EpisodeSettings::default()).ret;
                rows.push(json!({"foot_mass": foot_mass, "slope": slope, "param": param.as_str(),
                    "initial_walks": walks, "initial_return": initial_return, "learning": learning}));
            }
        }
    }
    bar.finish_and_clear();
    if !a.json {
        for r in &rows {
            writeln!(
                out,
                "m_f {:>5} γ {:>7} {:>13}: initial walks {:<5} learning {}",
                r["foot_mass"],
                r["slope"],
                r["param"].as_str().unwrap_or(""),
                r["initial_walks"],
                r["learning"]
            )?;
        }
    }
    save_and_print(&json!({"rows": rows}), a.out.as_deref(), a.json, out)
}

/// Learning from a failing `initial` policy: the seeds of the trials whose
/// best policy walks, and every trial's best return.
fn rescue(
    model: &Swm,
    initial: &Policy,
    param: PolicyForm,
    a: &SweepArgs,
) -> Result<Value, String> {
    let (vs, ve) = paper_variances(Case::MassModified, param);
    let settings = PowerSettings {
        iterations: a.iterations,
        variance_start: vs,
        variance_end: ve,
        ..PowerSettings::default()
    };
    let trials = run_trials(
        model,
        initial,
        &settings,
        0,
        a.trials,
        &ProgressBar::hidden(),
    )?;
    let options = StepOptions::default();
    let walking: Vec<u64> = trials
        .iter()
        .filter(|t| criteria(model, Some(&t.best_policy), WALK_STEPS, &options).walks)
        .map(|t| t.seed)
        .collect();
    let best_returns: Vec<f64> = trials.iter().map(|t| t.best_return).collect();
    Ok(json!({"trials": a.trials, "walking_seeds": walking, "best_returns": best_returns}))
}
