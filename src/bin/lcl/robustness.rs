//! `lcl robustness`: the range of step-1 velocity disturbances (of θ̇, or of φ̇
//! with `--disturb phi-dot`) that still walk.

use clap::Args;
use limit_cycle_lab::gait::robustness_of;
use limit_cycle_lab::sim::DisturbanceKind;
use limit_cycle_lab::sim::StepOptions;
use serde_json::json;

use crate::args::WalkerArgs;
use crate::error::CliResult;
use crate::limits::{MAX_ROBUSTNESS_STEPS, count};
use crate::output::Out;

/// Arguments of `lcl robustness`.
#[derive(Args, Debug)]
pub struct RobustnessArgs {
    #[command(flatten)]
    pub walker: WalkerArgs,
    /// Steps the disturbed walker must complete, 1 to 1000.
    #[arg(long, default_value_t = 10, value_parser = count::<1, MAX_ROBUSTNESS_STEPS>, allow_hyphen_values = true)]
    pub steps: usize,
}

/// Runs `lcl robustness` (always at thesis tolerances unless --tight).
pub fn run(a: &RobustnessArgs, out: &mut Out) -> CliResult {
    let (model, walker) = a.walker.walker()?;
    let options: StepOptions = a.walker.model.options();
    let start = a.walker.start();
    let kind = a.walker.disturb;
    let r = robustness_of(
        &model,
        walker.controller(),
        start,
        (a.steps, kind),
        &options,
    )
    .map_err(|e| e.to_string())?;
    if a.walker.model.json {
        return Ok(out.json(&json!({
            "negative": r.negative,
            "positive": r.positive,
            "negative_boundary": r.negative_boundary,
            "positive_boundary": r.positive_boundary,
            "disturb": kind.as_str(),
        }))?);
    }
    let what = match kind {
        DisturbanceKind::ThetaDot => "θ̇ ← θ̇(1 − mag)",
        DisturbanceKind::PhiDot => "φ̇ ← φ̇(1 − mag)",
    };
    writeln!(
        out,
        "velocity disturbance at step 1, {what}, {} steps:",
        a.steps
    )?;
    writeln!(
        out,
        "  most negative (faster) on the 0.01 grid: {:+.2}   boundary {:+.6}",
        r.negative, r.negative_boundary
    )?;
    writeln!(
        out,
        "  most positive (slower) on the 0.01 grid: {:+.2}   boundary {:+.6}",
        r.positive, r.positive_boundary
    )?;
    Ok(())
}
