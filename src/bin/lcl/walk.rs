//! `lcl walk`: N steps from a start state, optionally disturbed at step 1.

use clap::Args;
use limit_cycle_lab::sim::{Push, WalkSpec};
use limit_cycle_lab::sim::{Walk, walk};
use serde_json::json;

use crate::args::{WalkerArgs, fmt_state, parse_finite};
use crate::error::CliResult;
use crate::limits::{MAX_WALK_STEPS, count};
use crate::output::{Out, OutputError};

/// Arguments of `lcl walk`.
#[derive(Args, Debug)]
pub struct WalkArgs {
    #[command(flatten)]
    pub walker: WalkerArgs,
    /// Number of steps, 0 to 100000.
    #[arg(long, default_value_t = 10, value_parser = count::<0, MAX_WALK_STEPS>, allow_hyphen_values = true)]
    pub steps: usize,
    /// Velocity disturbance at step 1: θ̇ ← θ̇(1 − MAG) (φ̇ with --disturb phi-dot), a fraction
    /// from -10 to 10; negative is faster.
    #[arg(long, default_value_t = 0.0, value_parser = parse_disturbance, allow_hyphen_values = true)]
    pub disturbance: f64,
}

/// Runs `lcl walk`.
pub fn run(a: &WalkArgs, out: &mut Out) -> CliResult {
    let (model, walker) = a.walker.walker()?;
    let start = a.walker.start();
    let w = walk(
        &model,
        walker.controller(),
        WalkSpec::new(start, a.steps).pushed(Push {
            kind: a.walker.disturb,
            fraction: a.disturbance,
        }),
        &a.walker.model.options(),
    )
    .map_err(|e| e.to_string())?;
    if a.walker.model.json {
        let steps: Vec<_> = w
            .steps
            .iter()
            .map(|s| {
                json!({
                    "start": s.start.to_array(),
                    "end": s.end.to_array(),
                    "step_time": s.step_time,
                    "energy_start": s.energy_start,
                    "energy_max": s.energy_max,
                    "work": s.work,
                    "impact_loss": s.impact_loss,
                })
            })
            .collect();
        return Ok(out.json(&json!({
            "outcome": if w.walked() { "walked" } else { "fell" },
            "fall_reason": w.fall.as_ref().map(|f| f.reason.as_str()),
            "steps": steps,
        }))?);
    }
    Ok(table(&w, out)?)
}

/// The walk as a table, one row per step, and how it ended.
fn table(w: &Walk, out: &mut Out) -> Result<(), OutputError> {
    writeln!(
        out,
        "{:>4} {:>46} {:>9} {:>11} {:>11} {:>10} {:>10}",
        "step",
        "start [θ, φ, θ̇, φ̇]",
        "time (s)",
        "E start (J)",
        "E max (J)",
        "work (J)",
        "loss (J)"
    )?;
    for (i, s) in w.steps.iter().enumerate() {
        writeln!(
            out,
            "{:>4} {:>46} {:>9.5} {:>11.6} {:>11.6} {:>10.2e} {:>10.6}",
            i + 1,
            fmt_state(&s.start),
            s.step_time,
            s.energy_start,
            s.energy_max,
            s.work,
            s.impact_loss
        )?;
    }
    match &w.fall {
        None => writeln!(out, "walked {} steps", w.steps.len()),
        Some(f) => writeln!(
            out,
            "fell in step {} after {:.4} s: {} (state {})",
            w.steps.len() + 1,
            f.time,
            f.reason.as_str(),
            fmt_state(&f.state)
        ),
    }
}

/// Parses the disturbance: a finite number within `limits::DISTURBANCE`.
fn parse_disturbance(s: &str) -> Result<f64, String> {
    let mag = parse_finite(s)?;
    limit_cycle_lab::model::limits::DISTURBANCE
        .check(mag)
        .map_err(|e| e.to_string())
}
