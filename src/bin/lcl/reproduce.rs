//! `lcl reproduce`: the thesis' Table 1, ours beside the thesis' values. For each
//! case and form: the fitted (initial) policy and the learned one (the best
//! noise-free policy of the best of the trials, with the paper's variances).

#![allow(clippy::disallowed_methods)] // the CLI may read the clock to report seconds

use std::time::Instant;

use clap::Args;
use limit_cycle_lab::benchmark::thesis_table::{ThesisRow, cell, thesis_row};
use limit_cycle_lab::benchmark::{Criteria, criteria};
use limit_cycle_lab::control::PolicyForm;
use limit_cycle_lab::learn::PowerSettings;
use limit_cycle_lab::model::{Case, Swm};
use limit_cycle_lab::sim::StepOptions;
use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};
use serde_json::{Value, json};

use crate::args::print_json;
use crate::trials::{paper_variances, progress, run_trials};

/// Arguments of `lcl reproduce`.
#[derive(Args, Debug)]
pub struct ReproduceArgs {
    /// A quick run (2 trials × 5 iterations) instead of the paper's 10 trials × 30 iterations.
    #[arg(long)]
    pub quick: bool,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// Runs `lcl reproduce`.
pub fn run(a: &ReproduceArgs) -> Result<(), String> {
    let (trials, iterations) = if a.quick { (2, 5) } else { (10, 30) };
    let t0 = Instant::now();
    let data = TrainingData::generate().map_err(|e| e.to_string())?;
    let options = StepOptions::default();
    let bar = progress(
        (Case::THESIS.len() * 2 * trials * iterations) as u64,
        a.json,
        "Table 1",
    );
    let mut rows = Vec::new();
    for case in Case::THESIS {
        let target = case.params().ok_or("case without model")?;
        let model = Swm::new(target).map_err(|e| e.to_string())?;
        for param in [PolicyForm::Unconstrained, PolicyForm::Pf] {
            let initial = fit_policy(&data, &target, param, &FitSettings::default())
                .map_err(|e| e.to_string())?
                .policy;
            let (vs, ve) = paper_variances(case, param);
            let settings = PowerSettings {
                iterations,
                variance_start: vs,
                variance_end: ve,
                ..PowerSettings::default()
            };
            let runs = run_trials(&model, &initial, &settings, 0, trials, &bar)?;
            let best = runs
                .iter()
                .max_by(|x, y| x.best_return.total_cmp(&y.best_return))
                .ok_or("no trial")?;
            for (name, policy) in [("initial", &initial), ("learned", &best.best_policy)] {
                let c: Criteria = criteria(&model, Some(policy), 10, &options);
                let th = thesis_row(case, param, name == "learned");
                rows.push((case, param, name, c, th));
            }
        }
    }
    bar.finish_and_clear();
    let seconds = t0.elapsed().as_secs_f64();
    if a.json {
        let items: Vec<Value> = rows
            .iter()
            .map(|(case, param, name, c, th)| {
                json!({
                    "case": case.as_str(), "param": param.as_str(), "policy": name,
                    "walks": c.walks, "energy_bound": c.energy_bound, "pf_budget": c.pf_budget,
                    "work": c.work, "max_velocity_disturbance": c.max_velocity_disturbance,
                    "thesis": th.map(|r| json!({"walks": r.walks, "energy_bound": r.energy_bound, "work": r.work, "max_velocity_disturbance": r.max_velocity_disturbance})),
                })
            })
            .collect();
        return print_json(
            &json!({"quick": a.quick, "trials": trials, "iterations": iterations, "rows": items, "seconds": seconds}),
        );
    }
    if a.quick {
        println!(
            "Quick run: {trials} trials × {iterations} iterations per learned row (the full run uses 10 × 30).\n"
        );
    }
    println!(
        "| case | form | policy | walks (thesis) | energy bound J (thesis) | PF budget J | work J (thesis) | max vel. disturbance (thesis) |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for (case, param, name, c, th) in &rows {
        let t = |f: fn(&ThesisRow) -> Option<f64>, d: usize| {
            th.as_ref().map_or("–".into(), |r| cell(f(r), d))
        };
        println!(
            "| {} | {} | {} | {} ({}) | {} ({}) | {} | {} ({}) | {} ({}) |",
            case.as_str(),
            param.as_str(),
            name,
            if c.walks { "yes" } else { "no" },
            th.as_ref()
                .map_or("–", |r| if r.walks { "yes" } else { "no" }),
            cell(c.energy_bound, 4),
            t(|r| r.energy_bound, 4),
            cell(c.pf_budget, 4),
            cell(c.work, 4),
            t(|r| r.work, 4),
            cell(c.max_velocity_disturbance, 2),
            t(|r| r.max_velocity_disturbance, 2),
        );
    }
    println!(
        "\n{seconds:.1} s. Work is the physical ∫(τ_θ θ̇ + τ_φ φ̇) dt over step 1; disturbance is the fraction in θ̇ ← θ̇(1 − mag)."
    );
    Ok(())
}
