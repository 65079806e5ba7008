//! `lcl reproduce`: the thesis' Table 1, ours beside the thesis' values. For each
//! case and form: the fitted (initial) policy, the learned one (the best trial's
//! chosen policy, with the paper's variances) and the mean ± std over the
//! trials; and per case the virtual-gravity controller. Its units (a row's
//! policy, or one learning trial) have fixed seeds, so `--shard K/N` runs a
//! share of them and `lcl merge` combines the parts.

#![allow(clippy::disallowed_methods)] // the CLI may read the clock to report seconds

mod over_trials;
mod record;
mod retraction_record;
mod rows;
mod run;
mod table;
mod units;

pub use run::{ReproduceConfig, ReproduceRun};

use std::time::Instant;

use clap::Args;
use limit_cycle_lab::control::virtual_gravity::VIRTUAL_SLOPE;
use serde_json::json;

use crate::args::{parse_finite, parse_sample_weights};
use crate::error::CliResult;
use crate::out_file::save_and_print;
use crate::output::Out;
use crate::part::{Units, write_part};
use crate::shard::ShardArgs;
use crate::trials::Select;
use units::Setup;

/// Arguments of `lcl reproduce`.
#[derive(Args, Debug)]
pub struct ReproduceArgs {
    /// A quick run (2 trials × 5 iterations) instead of the paper's 10 trials × 30 iterations.
    #[arg(long)]
    pub quick: bool,
    /// The learned policy of a trial: the best of the updated policies
    /// (iterations 1…I, as the listing's `RL_log.D`), or the best seen (the
    /// initial one included).
    #[arg(long, value_enum, default_value_t = Select::Updated)]
    pub select: Select,
    /// Virtual slope γ_v in rad of the virtual-gravity rows (Asano & Yamakita 2001).
    #[arg(long = "virtual-gravity", default_value_t = 0.004, value_parser = parse_finite, allow_hyphen_values = true)]
    pub virtual_gravity: f64,
    /// Fit with the listing's sample weights λ_p,λ_e (cycle, transient samples).
    #[arg(long = "sample-weights", value_parser = parse_sample_weights, allow_hyphen_values = true)]
    pub sample_weights: Option<[f64; 2]>,
    #[command(flatten)]
    pub output: ShardArgs,
}

/// Runs `lcl reproduce`.
pub fn run(a: &ReproduceArgs, out: &mut Out) -> CliResult {
    VIRTUAL_SLOPE.check(a.virtual_gravity)?;
    let o = &a.output;
    o.check()?;
    let (trials, iterations) = ReproduceConfig::size(a.quick);
    let setup = Setup {
        trials,
        iterations,
        select: a.select,
        virtual_slope: a.virtual_gravity,
        sample_weights: a.sample_weights,
    };
    let t0 = Instant::now();
    let shard = o.shard();
    let units = units::compute(&setup, shard, o.json)?;
    let part = Units::<ReproduceRun> {
        config: ReproduceConfig {
            quick: a.quick,
            trials,
            iterations,
            select: a.select,
            virtual_gravity: a.virtual_gravity,
            sample_weights: a.sample_weights,
        },
        total: units::layout(trials).len(),
        shard,
        units,
        seconds: t0.elapsed().as_secs_f64(),
    };
    if o.shard.is_some() {
        return write_part(&part, o.out.as_deref(), o.json, out);
    }
    finish(&part, o.json, o.out.as_deref(), out)
}

/// Table 1 or its JSON from all the units (an unsharded run, or `lcl merge`).
pub fn finish(
    all: &Units<ReproduceRun>,
    json: bool,
    path: Option<&std::path::Path>,
    out: &mut Out,
) -> CliResult {
    let rows = rows::rows(all);
    let c = serde_json::to_value(&all.config).map_err(|e| e.to_string())?;
    let value = json!({"quick": c["quick"], "trials": c["trials"], "iterations": c["iterations"],
        "select": c["select"], "virtual_gravity": c["virtual_gravity"],
        "sample_weights": c["sample_weights"], "rows": rows, "seconds": all.seconds});
    // The file first: a failed write leaves no table behind that looks like success.
    save_and_print(&value, path, json, out)?;
    if json {
        return Ok(());
    }
    Ok(table::print(&rows, &c, all.seconds, out)?)
}
