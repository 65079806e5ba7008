//! `lcl bench`: timings of the core on this machine (single thread). Medians of
//! repeated batches; the figures are measurements, never goals checked in tests.

mod measure;
mod report;
mod timing;

use clap::Args;

use crate::error::CliResult;
use crate::limits::{MAX_BENCH_BATCH, MAX_BENCH_BATCHES, MAX_BENCH_STRIDES, count};
use crate::output::Out;

/// Arguments of `lcl bench`.
#[derive(Args, Debug)]
pub struct BenchArgs {
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Strides per timed batch, 1 to 1000000.
    #[arg(long, default_value_t = 1000, value_parser = count::<1, MAX_BENCH_BATCH>, allow_hyphen_values = true)]
    pub batch: usize,
    /// Timed batches (the median is reported), 1 to 10000, with batch × batches
    /// at most 10000000; keep batch × batches ≥ 10000 strides for stable figures.
    #[arg(long, default_value_t = 15, value_parser = count::<1, MAX_BENCH_BATCHES>, allow_hyphen_values = true)]
    pub batches: usize,
}

/// Runs `lcl bench`.
pub fn run(a: &BenchArgs, out: &mut Out) -> CliResult {
    if a.batch * a.batches > MAX_BENCH_STRIDES {
        return Err(format!(
            "--batch × --batches must be at most {MAX_BENCH_STRIDES} strides, got {} × {}",
            a.batch, a.batches
        )
        .into());
    }
    let figures = measure::measure(a.batch, a.batches)?;
    if a.json {
        return Ok(out.json(&report::json(&figures))?);
    }
    Ok(report::print(&figures, out)?)
}
