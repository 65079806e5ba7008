//! `lcl figures --out DIR`: the thesis' figures that we can compute, as SVG
//! files directly in DIR, with `DIR/index.json` naming each one's thesis
//! figure. The learned policies come from the same seeded trials as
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
use crate::output::Out;
use writer::{Settings, Writer};

/// Arguments of `lcl figures`.
#[derive(Args, Debug)]
pub struct FiguresArgs {
    /// The directory of the SVG files and index.json (created if missing).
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
    std::fs::create_dir_all(&a.out).map_err(|e| format!("--out {}: {e}", a.out.display()))?;
    if !a.out.is_dir() {
        return Err(format!("--out {}: not a directory", a.out.display()).into());
    }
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
    let mut w = Writer::new(a.out.clone());
    cases::passive(&mut w, &s)?;
    cases::policies(&mut w, &s)?;
    cases::sweep(&mut w, &s)?;
    let index = json!({
        "settings": {"quick": a.quick, "trials": s.trials, "iterations": s.iterations,
            "sweep_trials": s.sweep_trials, "sweep_iterations": s.iterations,
            "bifurcation_slope_step": s.slope_step, "seeds": "trial t has seed t, as reproduce",
            "variances": "the paper's (reproduce); the sweep's σ²_end = σ²_start / 1e5"},
        "figures": w.into_index(),
    });
    let text = format!("{index:#}\n");
    std::fs::write(a.out.join("index.json"), &text).map_err(|e| format!("index.json: {e}"))?;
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
