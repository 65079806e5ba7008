//! `lcl sweep`: the exploration-variance sweep over both cases, both forms and
//! both reward sets. Its units are the (point, trial) pairs, each with a fixed
//! seed, so `--shard K/N` runs a share of them and `lcl merge` combines the parts.

#![allow(clippy::disallowed_methods)] // the CLI may read the clock to report seconds

mod point;
pub use point::VARIANCES;
mod run;
mod table;

pub use run::{SweepConfig, SweepRun};

use std::collections::BTreeMap;
use std::time::Instant;

use clap::Args;
use limit_cycle_lab::control::Policy;
use limit_cycle_lab::learn::PowerSettings;
use limit_cycle_lab::model::Swm;
use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};
use rayon::prelude::*;
use serde_json::{Value, json};

use crate::error::{CliError, CliResult};
use crate::limits::{MAX_ITERATIONS, MAX_TRIALS, count};
use crate::out_file::save_and_print;
use crate::output::Out;
use crate::part::{Units, write_part};
use crate::shard::{Shard, ShardArgs};
use crate::trials::progress;

/// Arguments of `lcl sweep`.
#[derive(Args, Debug)]
pub struct SweepArgs {
    /// Trials per point, 1 to 10000.
    #[arg(long, default_value_t = 5, value_parser = count::<1, MAX_TRIALS>, allow_hyphen_values = true)]
    pub trials: usize,
    /// Iterations per trial, 0 to 1000000.
    #[arg(long, default_value_t = 30, value_parser = count::<0, MAX_ITERATIONS>, allow_hyphen_values = true)]
    pub iterations: usize,
    #[command(flatten)]
    pub output: ShardArgs,
}

/// Runs `lcl sweep`.
pub fn run(a: &SweepArgs, out: &mut Out) -> CliResult {
    let o = &a.output;
    o.check()?;
    let t0 = Instant::now();
    let shard = o.shard();
    let units = units(a, shard)?;
    let config = SweepConfig {
        trials: a.trials,
        iterations: a.iterations,
    };
    let part = Units::<SweepRun> {
        total: run::total(&config),
        config,
        shard,
        units,
        seconds: t0.elapsed().as_secs_f64(),
    };
    if o.shard.is_some() {
        return write_part(&part, o.out.as_deref(), o.json, out);
    }
    finish(&part, o.json, o.out.as_deref(), out)
}

/// The shard's units: unit p·T + t is trial t (seed t) of point p.
fn units(a: &SweepArgs, shard: Shard) -> Result<BTreeMap<usize, point::TrialResult>, CliError> {
    let points = point::points();
    let work: Vec<(usize, usize, u64)> = (0..points.len())
        .flat_map(|p| (0..a.trials).map(move |t| (p * a.trials + t, p, t as u64)))
        .filter(|(u, _, _)| shard.owns(*u))
        .collect();
    if work.is_empty() {
        return Ok(BTreeMap::new());
    }
    let data = TrainingData::generate()?;
    let mut fits: BTreeMap<(&str, &str), (Swm, Policy)> = BTreeMap::new();
    for &(_, p, _) in &work {
        let pt = &points[p];
        if let std::collections::btree_map::Entry::Vacant(slot) = fits.entry(pt.key()) {
            let target = pt.case.params().ok_or("case without model")?;
            let model = Swm::new(target)?;
            let initial = fit_policy(&data, &target, pt.param, &FitSettings::default())?.policy;
            slot.insert((model, initial));
        }
    }
    let bar = progress(
        (work.len() * a.iterations) as u64,
        a.output.json,
        "σ² sweep",
    );
    let results: Result<BTreeMap<usize, point::TrialResult>, String> = work
        .par_iter()
        .map(|&(u, p, t)| {
            let pt = &points[p];
            let (model, initial) = fits.get(&pt.key()).ok_or("no fit")?;
            Ok((u, pt.unit(model, initial, t, a.iterations, &bar)?))
        })
        .collect();
    bar.finish_and_clear();
    Ok(results?)
}

/// The sweep's table or JSON from all its units (an unsharded run, or `lcl merge`).
pub fn finish(
    all: &Units<SweepRun>,
    json: bool,
    path: Option<&std::path::Path>,
    out: &mut Out,
) -> CliResult {
    let trials = all.config.trials;
    let points: Vec<Value> = point::points()
        .iter()
        .enumerate()
        .map(|(p, pt)| pt.summary(&all.slice(p * trials..(p + 1) * trials)))
        .collect();
    let base = PowerSettings::paper();
    let value = json!({
        "trials": all.config.trials, "iterations": all.config.iterations, "seed": 0,
        "batch": base.batch, "elite": base.elite, "horizon": base.episode.horizon,
        "tolerances": base.episode.tolerances,
        "fields": {
            "initial_return": "noise-free return J0 of the fitted policy",
            "mean_final_return": "mean over trials of the noise-free return after the last iteration",
            "mean_best_return": "mean over trials of the best noise-free return (J0 included)",
            "mean_work_per_step": "mean over trials of the actuator work per step of the trial's best policy, J",
            "mean_best_updated_return": "mean over trials of the best noise-free return of the updated policies (iterations 1…I, J0 excluded)",
            "limit_cycles": "trials whose best updated policy reaches a stable period-one cycle from x0 (Table 1's \"walks\")",
        },
        "points": points, "seconds": all.seconds,
    });
    // The file first: a failed write leaves no table behind that looks like success.
    save_and_print(&value, path, false, out)?;
    if json {
        return Ok(out.json(&value)?);
    }
    Ok(table::print(&points, out)?)
}
