//! `lcl robustness`: the range of step-1 velocity disturbances that still walk.

use clap::Args;
use limit_cycle_lab::gait::robustness;
use limit_cycle_lab::sim::StepOptions;
use serde_json::json;

use crate::args::{WalkerArgs, controller_of, model_and_policy, print_json};

/// Arguments of `lcl robustness`.
#[derive(Args, Debug)]
pub struct RobustnessArgs {
    #[command(flatten)]
    pub walker: WalkerArgs,
}

/// Runs `lcl robustness` (always at thesis tolerances unless --tight).
pub fn run(a: &RobustnessArgs) -> Result<(), String> {
    let (model, policy) = model_and_policy(&a.walker.model, a.walker.policy.as_deref())?;
    let controller = controller_of(policy.as_ref());
    if a.walker.steps == 0 || a.walker.steps > 1000 {
        return Err("--steps must be between 1 and 1000".into());
    }
    let options: StepOptions = a.walker.model.options();
    let start = a.walker.start();
    let r = robustness(&model, controller, start, a.walker.steps, &options)
        .map_err(|e| e.to_string())?;
    if a.walker.model.json {
        return print_json(&json!({
            "negative": r.negative,
            "positive": r.positive,
            "negative_boundary": r.negative_boundary,
            "positive_boundary": r.positive_boundary,
        }));
    }
    println!(
        "velocity disturbance at step 1, θ̇ ← θ̇(1 − mag), {} steps:",
        a.walker.steps
    );
    println!(
        "  most negative (faster) on the 0.01 grid: {:+.2}   boundary {:+.6}",
        r.negative, r.negative_boundary
    );
    println!(
        "  most positive (slower) on the 0.01 grid: {:+.2}   boundary {:+.6}",
        r.positive, r.positive_boundary
    );
    Ok(())
}
