//! `lcl reproduce`: the thesis' Table 1, ours beside the thesis' values. For each
//! case and form: the fitted (initial) policy, the learned one (the best trial's
//! chosen policy, with the paper's variances) and the mean ± std over the
//! trials; and per case the virtual-gravity controller. Its units (a row's
//! policy, or one learning trial) have fixed seeds, so `--shard K/N` runs a
//! share of them and `lcl merge` combines the parts.

#![allow(clippy::disallowed_methods)] // the CLI may read the clock to report seconds

mod over_trials;
mod rows;
mod table;
mod units;

use std::time::Instant;

use clap::Args;
use limit_cycle_lab::control::virtual_gravity::VIRTUAL_SLOPE;
use serde_json::json;

use crate::args::{parse_finite, parse_sample_weights};
use crate::error::CliResult;
use crate::out_file::{check_out, save_and_print, write_out};
use crate::output::Out;
use crate::part::{Units, write_part};
use crate::shard::{Shard, check_shard_output, parse_shard};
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
    /// Run only shard K of N (1 ≤ K ≤ N ≤ 10000) and write that part to --out, for `lcl merge`.
    #[arg(long, value_parser = parse_shard, allow_hyphen_values = true)]
    pub shard: Option<Shard>,
    /// Write the JSON here (with --shard: the part); checked before the work.
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// Runs `lcl reproduce`.
pub fn run(a: &ReproduceArgs, out: &mut Out) -> CliResult {
    VIRTUAL_SLOPE.check(a.virtual_gravity)?;
    check_shard_output(a.shard, a.out.as_deref(), a.json)?;
    check_out(a.out.as_deref())?;
    let (trials, iterations) = if a.quick { (2, 5) } else { (10, 30) };
    let setup = Setup {
        trials,
        iterations,
        select: a.select,
        virtual_slope: a.virtual_gravity,
        sample_weights: a.sample_weights,
    };
    let t0 = Instant::now();
    let shard = a.shard.unwrap_or(Shard::WHOLE);
    let units = units::compute(&setup, shard, a.json)?;
    let part = Units {
        command: "reproduce".into(),
        config: json!({"quick": a.quick, "trials": trials, "iterations": iterations,
            "select": a.select.as_str(), "virtual_gravity": a.virtual_gravity,
            "sample_weights": a.sample_weights}),
        total: units::layout(trials).len(),
        shard,
        units,
        seconds: t0.elapsed().as_secs_f64(),
    };
    if a.shard.is_some() {
        return write_part(&part, a.out.as_deref(), a.json, out);
    }
    finish(&part, a.json, a.out.as_deref(), out)
}

/// Table 1 or its JSON from all the units (an unsharded run, or `lcl merge`).
pub fn finish(all: &Units, json: bool, path: Option<&std::path::Path>, out: &mut Out) -> CliResult {
    let rows = rows::rows(all);
    let c = &all.config;
    let value = json!({"quick": c["quick"], "trials": c["trials"], "iterations": c["iterations"],
        "select": c["select"], "virtual_gravity": c["virtual_gravity"],
        "sample_weights": c["sample_weights"], "rows": rows, "seconds": all.seconds});
    if json {
        return save_and_print(&value, path, true, out);
    }
    if let Some(path) = path {
        write_out(path, &format!("{value:#}"))?;
    }
    Ok(table::print(&rows, c, all.seconds, out)?)
}
