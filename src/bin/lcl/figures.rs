//! `lcl figures --out DIR`: the thesis' figures that we can compute, as SVG
//! files directly in DIR, with `DIR/index.json` naming each one's thesis
//! figure. DIR is written whole at the end (`out_dir`): an interrupted or
//! failed run leaves the old DIR, or none. The learned policies come from the same seeded trials as
//! `lcl reproduce` (trial t has seed t; the paper's variances).

mod axes;
mod cases;
mod data;
mod field;
mod marks;
mod palette;
mod plot;
mod scale;
mod series;
mod step_panels;
mod writer;

use clap::Args;
use serde_json::json;

use crate::error::CliResult;
use crate::out_dir::{check_dir, write_dir};
use crate::output::Out;
use writer::{Settings, Writer};

/// Arguments of `lcl figures`.
#[derive(Args, Debug)]
pub struct FiguresArgs {
    /// The directory of the SVG files and index.json: new, or an earlier
    /// run's, which is replaced whole at the end (checked before the work).
    #[arg(long)]
    pub out: std::path::PathBuf,
    /// A quick run (2 trials × 5 iterations, a coarse sweep and bifurcation)
    /// instead of reproduce's 10 trials × 30 iterations and the sweep's 5 × 30.
    #[arg(long)]
    pub quick: bool,
    /// Print index.json instead of a list.
    #[arg(long)]
    pub json: bool,
}

/// Runs `lcl figures`.
pub fn run(a: &FiguresArgs, out: &mut Out) -> CliResult {
    check_dir(&a.out)?;
    let s = if a.quick {
        Settings {
            trials: 2,
            iterations: 5,
            sweep_trials: 1,
            slope_step: 0.001,
        }
    } else {
        Settings {
            trials: 10,
            iterations: 30,
            sweep_trials: 5,
            slope_step: 0.0001,
        }
    };
    let mut w = Writer::default();
    cases::passive(&mut w, &s)?;
    cases::policies(&mut w, &s)?;
    cases::sweep(&mut w, &s)?;
    let (mut files, entries) = w.finish();
    let index = json!({
        "settings": {"quick": a.quick, "trials": s.trials, "iterations": s.iterations,
            "sweep_trials": s.sweep_trials, "sweep_iterations": s.iterations,
            "bifurcation_slope_step": s.slope_step, "seeds": "trial t has seed t, as reproduce",
            "variances": "the paper's (reproduce); the sweep's σ²_end = σ²_start / 1e5"},
        "figures": entries,
    });
    files.push(("index.json".into(), format!("{index:#}\n")));
    write_dir(&a.out, &files)?;
    if a.json {
        return Ok(out.json(&index)?);
    }
    for f in index["figures"].as_array().into_iter().flatten() {
        writeln!(
            out,
            "{}  {}",
            f["file"].as_str().unwrap_or(""),
            f["title"].as_str().unwrap_or("")
        )?;
    }
    Ok(())
}
