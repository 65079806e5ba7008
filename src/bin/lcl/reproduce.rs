//! `lcl reproduce`: the thesis' Table 1, ours beside the thesis' values. For each
//! case and form: the fitted (initial) policy and the learned one (the best
//! noise-free policy of the best of the trials, with the paper's variances).

#![allow(clippy::disallowed_methods)] // the CLI may read the clock to report seconds

mod rows;
mod table;

use std::time::Instant;

use clap::Args;

use crate::error::CliResult;
use crate::output::Out;
use rows::{Size, rows};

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
pub fn run(a: &ReproduceArgs, out: &mut Out) -> CliResult {
    let size = if a.quick {
        Size {
            trials: 2,
            iterations: 5,
        }
    } else {
        Size {
            trials: 10,
            iterations: 30,
        }
    };
    let t0 = Instant::now();
    let rows = rows(&size, a.json)?;
    let seconds = t0.elapsed().as_secs_f64();
    if a.json {
        return Ok(out.json(&table::json(&rows, &size, a.quick, seconds))?);
    }
    Ok(table::print(&rows, &size, a.quick, seconds, out)?)
}
