//! `lcl learn`: PoWER from the fitted policy of a case, over seeded trials.

#![allow(clippy::disallowed_methods)] // the CLI may read the clock to report seconds

use std::time::Instant;

use clap::Args;
use limit_cycle_lab::control::PolicyForm;
use limit_cycle_lab::learn::reward::{RewardSet, RewardWeights};
use limit_cycle_lab::learn::trials::mean_std;
use limit_cycle_lab::learn::{EpisodeSettings, PowerSettings};
use limit_cycle_lab::model::{Case, Swm};
use limit_cycle_lab::synthesis::policy_file::PolicyFile;
use limit_cycle_lab::synthesis::provenance::fit_provenance;
use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};
use serde_json::{Value, json};

use crate::args::print_json;
use crate::fit::target_model;
use crate::trials::{MAX_TRIALS, paper_variances, progress, run_trials};

/// Arguments of `lcl learn`.
#[derive(Args, Debug)]
pub struct LearnArgs {
    /// reference | slope-modified | mass-modified | custom.
    #[arg(long, value_parser = Case::parse)]
    pub case: Case,
    /// Override the case's slope (rad).
    #[arg(long, allow_hyphen_values = true)]
    pub slope: Option<f64>,
    /// Override the case's foot mass (kg).
    #[arg(long = "foot-mass", allow_negative_numbers = true)]
    pub foot_mass: Option<f64>,
    /// pf | unconstrained | both (both forms, their curves side by side).
    #[arg(long, value_parser = parse_params)]
    pub param: Forms,
    /// PoWER iterations per trial.
    #[arg(long, default_value_t = 30, allow_negative_numbers = true)]
    pub iterations: usize,
    /// Number of trials; trial t uses seed S + t.
    #[arg(long, default_value_t = 1, allow_negative_numbers = true)]
    pub trials: usize,
    /// Seed S.
    #[arg(long, default_value_t = 0, allow_negative_numbers = true)]
    pub seed: u64,
    /// Perturbed episodes per iteration.
    #[arg(long, default_value_t = 100, allow_negative_numbers = true)]
    pub batch: usize,
    /// Best episodes kept per update.
    #[arg(long, default_value_t = 10, allow_negative_numbers = true)]
    pub elite: usize,
    /// Steps per episode.
    #[arg(long, default_value_t = 10, allow_negative_numbers = true)]
    pub horizon: usize,
    /// σ² at the start [default: the paper's for the case and form].
    #[arg(long = "variance-start", allow_negative_numbers = true)]
    pub variance_start: Option<f64>,
    /// σ² at the end [default: the paper's].
    #[arg(long = "variance-end", allow_negative_numbers = true)]
    pub variance_end: Option<f64>,
    /// Reward weights: listing (default, Policy_Eval.m) or paper (eq. 17).
    #[arg(long, default_value = "listing", value_parser = parse_reward)]
    pub reward: RewardSet,
    /// Write the best policy of the best trial here.
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
    /// Print JSON instead of a summary (no progress bar).
    #[arg(long)]
    pub json: bool,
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

/// Trials must number 1 to [`MAX_TRIALS`], and their seeds S..S + T − 1 must fit in u64.
pub fn check_trials(seed: u64, trials: usize) -> Result<(), String> {
    if !(1..=MAX_TRIALS).contains(&trials) {
        return Err(format!("--trials must be 1 to {MAX_TRIALS}, got {trials}"));
    }
    if seed.checked_add(trials as u64 - 1).is_none() {
        return Err(format!(
            "--seed {seed} with {trials} trials: trial seeds S + t would pass 2^64 − 1"
        ));
    }
    Ok(())
}

/// Opens `path` for writing now, so a bad path fails before the work. An
/// existing file keeps its content until the result is written; a new one is
/// removed again, so a run that fails later leaves no empty file behind.
pub fn check_writable(path: &std::path::Path) -> Result<(), String> {
    let existed = path.exists();
    std::fs::OpenOptions::new()
        .write(true)
        .create(true)
        .truncate(false)
        .open(path)
        .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    if !existed {
        // Through a dangling symlink the new file is the link's target.
        let created = path.canonicalize().unwrap_or_else(|_| path.to_path_buf());
        let _ = std::fs::remove_file(created);
    }
    Ok(())
}

/// One form's learning run.
struct Run {
    param: PolicyForm,
    json: Value,
    mean: Vec<f64>,
    std: Vec<f64>,
    best_return: f64,
    best_seed: u64,
    settings: PowerSettings,
}

/// Runs `lcl learn`.
pub fn run(a: &LearnArgs) -> Result<(), String> {
    let (case, params) = target_model(a.case, a.slope, a.foot_mass)?;
    check_trials(a.seed, a.trials)?;
    if a.out.is_some() && a.param.0.len() > 1 {
        return Err("--out needs a single --param (pf or unconstrained)".into());
    }
    // Fail before the work, not after it, if the result cannot be written.
    if let Some(path) = &a.out {
        check_writable(path)?;
    }
    let t0 = Instant::now();
    let data = TrainingData::generate().map_err(|e| e.to_string())?;
    let mut runs = Vec::new();
    for &param in &a.param.0 {
        runs.push(learn_one(a, case, params, param, &data)?);
    }
    let seconds = t0.elapsed().as_secs_f64();
    if a.json {
        let mut items: Vec<Value> = runs.into_iter().map(|r| r.json).collect();
        if let [item] = items.as_mut_slice() {
            // One form: the whole command's time, training data included.
            item["seconds"] = json!(seconds);
        }
        return print_json(&if items.len() == 1 {
            items.remove(0)
        } else {
            Value::Array(items)
        });
    }
    let variances: Vec<String> = runs
        .iter()
        .map(|r| {
            let s = &r.settings;
            format!(
                "{} σ² {:.1e} → {:.1e}",
                r.param.as_str(),
                s.variance_start,
                s.variance_end
            )
        })
        .collect();
    println!(
        "{}: {} trial(s) × {} iterations, {}, {:?} reward; noise-free return mean ± std",
        case.as_str(),
        a.trials,
        a.iterations,
        variances.join(", "),
        a.reward
    );
    print!("{:>10}", "iteration");
    for r in &runs {
        print!(" {:>22}", r.param.as_str());
    }
    println!();
    let len = runs.iter().map(|r| r.mean.len()).min().unwrap_or(0);
    for i in (0..len).filter(|i| *i == 0 || *i == len - 1 || i % 5 == 0) {
        print!("{i:>10}");
        for r in &runs {
            print!(" {:>13.4} ± {:<6.4}", r.mean[i], r.std[i]);
        }
        println!();
    }
    for r in &runs {
        println!(
            "{}: best return {:.4} (trial seed {})",
            r.param.as_str(),
            r.best_return,
            r.best_seed
        );
    }
    println!("{seconds:.1} s");
    if let Some(path) = &a.out {
        println!("wrote {}", path.display());
    }
    Ok(())
}

fn learn_one(
    a: &LearnArgs,
    case: Case,
    params: limit_cycle_lab::model::SwmParams,
    param: PolicyForm,
    data: &TrainingData,
) -> Result<Run, String> {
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
        eprintln!(
            "warning: {}: σ² rises from {:e} to {:e}; the thesis lowers it over the run",
            param.as_str(),
            settings.variance_start,
            settings.variance_end
        );
    }
    let t0 = Instant::now();
    let fit_settings = FitSettings::default();
    let initial = fit_policy(data, &params, param, &fit_settings)
        .map_err(|e| e.to_string())?
        .policy;
    let model = Swm::new(params).map_err(|e| e.to_string())?;
    let bar = progress(
        (a.trials * a.iterations) as u64,
        a.json,
        &format!("{} {}", case.as_str(), param.as_str()),
    );
    let trials = run_trials(&model, &initial, &settings, a.seed, a.trials, &bar)?;
    bar.finish_and_clear();
    let (mean, std) = mean_std(&trials.iter().map(|t| t.returns.clone()).collect::<Vec<_>>());
    let file_of = |t: &crate::trials::Trial| {
        let mut prov = fit_provenance(case, &fit_settings, data);
        prov.insert("learning".into(), json!({"algorithm": "PoWER", "seed": t.seed, "settings": settings, "best_return": t.best_return}));
        PolicyFile::new(&t.best_policy, params, prov)
    };
    let best = trials
        .iter()
        .max_by(|x, y| x.best_return.total_cmp(&y.best_return))
        .ok_or("no trial")?;
    if let Some(path) = &a.out {
        std::fs::write(path, file_of(best).to_json())
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    let trials_json: Vec<Value> = trials
        .iter()
        .map(|t| {
            json!({"seed": t.seed, "returns": t.returns, "best_return": t.best_return,
                   "best_policy": serde_json::to_value(file_of(t)).unwrap_or(Value::Null)})
        })
        .collect();
    let json = json!({
        "case": case.as_str(), "param": param.as_str(), "iterations": a.iterations,
        "settings": settings, "trials": trials_json, "mean": mean, "std": std,
        "seconds": t0.elapsed().as_secs_f64(),
    });
    Ok(Run {
        param,
        json,
        mean,
        std,
        best_return: best.best_return,
        best_seed: best.seed,
        settings,
    })
}
