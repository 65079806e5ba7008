//! `lcl robustness`: the range of step-1 velocity disturbances that still walk.

use clap::Args;
use limit_cycle_lab::analysis::robustness;
use limit_cycle_lab::model::State;
use limit_cycle_lab::sim::StepOptions;
use serde_json::json;

use crate::args::{ModelArgs, controller_of, model_and_policy, parse_state, print_json};

/// Arguments of `lcl robustness`.
#[derive(Args, Debug)]
pub struct RobustnessArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Start state θ,φ,θ̇,φ̇; default the thesis' x0.
    #[arg(long, value_parser = parse_state, allow_hyphen_values = true)]
    pub state: Option<State>,
    /// Steps the walker must complete.
    #[arg(long, default_value_t = 10)]
    pub steps: usize,
    /// A policy file (from `lcl fit` or `lcl learn`); its model is the default model.
    #[arg(long)]
    pub policy: Option<std::path::PathBuf>,
}

/// Runs `lcl robustness` (always at thesis tolerances unless --tight).
pub fn run(a: &RobustnessArgs) -> Result<(), String> {
    let (model, policy) = model_and_policy(&a.model, a.policy.as_deref())?;
    let controller = controller_of(policy.as_ref());
    if a.steps == 0 || a.steps > 1000 {
        return Err("--steps must be between 1 and 1000".into());
    }
    let options: StepOptions = a.model.options();
    let start = a.state.unwrap_or(State::THESIS_X0);
    let r = robustness(&model, controller, start, a.steps, &options).map_err(|e| e.to_string())?;
    if a.model.json {
        return print_json(&json!({
            "negative": r.negative,
            "positive": r.positive,
            "negative_boundary": r.negative_boundary,
            "positive_boundary": r.positive_boundary,
        }));
    }
    println!(
        "velocity disturbance at step 1, θ̇ ← θ̇(1 − mag), {} steps:",
        a.steps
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
