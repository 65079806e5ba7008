//! One form's learning run of `lcl learn`: fit, seeded trials, the best
//! policy written to `--out`.

#![allow(clippy::disallowed_methods)] // the CLI may read the clock to report seconds

use std::time::Instant;

use limit_cycle_lab::control::PolicyForm;
use limit_cycle_lab::learn::PowerSettings;
use limit_cycle_lab::learn::trials::mean_std;
use limit_cycle_lab::model::{Case, Swm, SwmParams};
use limit_cycle_lab::synthesis::policy_file::PolicyFile;
use limit_cycle_lab::synthesis::provenance::fit_provenance;
use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};
use serde_json::{Value, json};

use super::args::{LearnArgs, Start};
use crate::out_file::write_out;
use crate::trials::{Trial, progress, run_trials};

/// One form's learning run.
pub struct FormRun {
    pub param: PolicyForm,
    pub json: Value,
    pub mean: Vec<f64>,
    pub std: Vec<f64>,
    pub best_return: f64,
    pub best_seed: u64,
    pub settings: PowerSettings,
}

/// Fits the initial policy of `param` and learns from it with `settings`.
pub fn learn_form(
    a: &LearnArgs,
    case: Case,
    params: SwmParams,
    param: PolicyForm,
    settings: PowerSettings,
    data: &TrainingData,
) -> Result<FormRun, String> {
    let t0 = Instant::now();
    let fit_settings = FitSettings::default();
    let fitted = fit_policy(data, &params, param, &fit_settings)
        .map_err(|e| e.to_string())?
        .policy;
    let initial = match a.from {
        Start::Fit => fitted,
        Start::Zero => fitted
            .with_weights(vec![0.0; fitted.weights().len()])
            .map_err(|e| e.to_string())?,
    };
    let model = Swm::new(params).map_err(|e| e.to_string())?;
    let bar = progress(
        (a.trials * a.iterations) as u64,
        a.json,
        &format!("{} {}", case.as_str(), param.as_str()),
    );
    let trials = run_trials(&model, &initial, &settings, a.seed, a.trials, &bar)?;
    bar.finish_and_clear();
    let (mean, std) = mean_std(&trials.iter().map(|t| t.returns.clone()).collect::<Vec<_>>());
    let file_of = |t: &Trial| {
        let mut prov = fit_provenance(case, &fit_settings, data);
        prov.insert("learning".into(), json!({"algorithm": "PoWER", "seed": t.seed, "settings": settings, "best_return": t.best_return, "from": a.from.as_str()}));
        PolicyFile::new(&t.best_policy, params, prov)
    };
    let best = trials
        .iter()
        .max_by(|x, y| x.best_return.total_cmp(&y.best_return))
        .ok_or("no trial")?;
    if let Some(path) = &a.out {
        write_out(path, &file_of(best).to_json())?;
    }
    let trials_json: Vec<Value> = trials
        .iter()
        .map(|t| {
            json!({"seed": t.seed, "returns": t.returns, "best_return": t.best_return,
                   "best_policy": serde_json::to_value(file_of(t)).unwrap_or(Value::Null)})
        })
        .collect();
    let json = json!({
        "case": case.as_str(), "param": param.as_str(), "iterations": a.iterations, "from": a.from.as_str(),
        "settings": settings, "trials": trials_json, "mean": mean, "std": std,
        "seconds": t0.elapsed().as_secs_f64(),
    });
    Ok(FormRun {
        param,
        json,
        mean,
        std,
        best_return: best.best_return,
        best_seed: best.seed,
        settings,
    })
}
