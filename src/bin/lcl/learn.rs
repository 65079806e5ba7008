//! `lcl learn`: PoWER from the fitted policy of a case, over seeded trials.

#![allow(clippy::disallowed_methods)] // the CLI may read the clock to report seconds

mod args;
mod form_run;
mod summary;

pub use args::LearnArgs;

use std::time::Instant;

use limit_cycle_lab::control::PolicyForm;
use limit_cycle_lab::learn::reward::RewardWeights;
use limit_cycle_lab::learn::{EpisodeSettings, PowerSettings};
use limit_cycle_lab::model::Case;
use limit_cycle_lab::synthesis::TrainingData;
use serde_json::{Value, json};

use crate::error::CliResult;
use crate::fit::target_model;
use crate::out_file::check_out;
use crate::output::{Out, warn};
use crate::trials::{check_seeds, paper_variances};

/// The PoWER settings of one form, checked (a warning if σ² rises).
fn settings_for(a: &LearnArgs, case: Case, param: PolicyForm) -> Result<PowerSettings, String> {
    let (vs, ve) = paper_variances(case, param);
    let settings = PowerSettings {
        batch: a.batch,
        elite: a.elite,
        iterations: a.iterations,
        variance_start: a.variance_start.unwrap_or(vs),
        variance_end: a.variance_end.unwrap_or(ve),
        episode: EpisodeSettings {
            horizon: a.horizon,
            reward: RewardWeights::of(a.reward),
            ..EpisodeSettings::default()
        },
    };
    settings.validate().map_err(|e| e.to_string())?;
    if settings.variance_end > settings.variance_start {
        warn(format_args!(
            "warning: {}: σ² rises from {:e} to {:e}; the thesis lowers it over the run",
            param.as_str(),
            settings.variance_start,
            settings.variance_end
        ));
    }
    Ok(settings)
}

/// Runs `lcl learn`: every argument is checked before the training data.
pub fn run(a: &LearnArgs, out: &mut Out) -> CliResult {
    let (case, params) = target_model(a.case, a.slope, a.foot_mass)?;
    check_seeds(a.seed, a.trials)?;
    if a.out.is_some() && a.param.0.len() > 1 {
        return Err("--out needs a single --param (pf or unconstrained)".into());
    }
    let forms = a
        .param
        .0
        .iter()
        .map(|&param| Ok((param, settings_for(a, case, param)?)))
        .collect::<Result<Vec<_>, String>>()?;
    check_out(a.out.as_deref())?;
    let t0 = Instant::now();
    let data = TrainingData::generate()?;
    let mut runs = Vec::new();
    for (param, settings) in forms {
        runs.push(form_run::learn_form(
            a, case, params, param, settings, &data,
        )?);
    }
    let seconds = t0.elapsed().as_secs_f64();
    if a.json {
        let mut items: Vec<Value> = runs.into_iter().map(|r| r.json).collect();
        if let [item] = items.as_mut_slice() {
            // One form: the whole command's time, training data included.
            item["seconds"] = json!(seconds);
        }
        return Ok(out.json(&if items.len() == 1 {
            items.remove(0)
        } else {
            Value::Array(items)
        })?);
    }
    Ok(summary::print(a, case, &runs, seconds, out)?)
}
