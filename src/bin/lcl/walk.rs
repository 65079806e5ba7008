//! `lcl walk`: N steps from a start state, optionally disturbed at step 1.

use clap::Args;
use limit_cycle_lab::sim::walk;
use serde_json::json;

use crate::args::{
    WalkerArgs, controller_of, fmt_state, model_and_policy, parse_finite, print_json,
};

/// Arguments of `lcl walk`.
#[derive(Args, Debug)]
pub struct WalkArgs {
    #[command(flatten)]
    pub walker: WalkerArgs,
    /// Velocity disturbance at step 1: θ̇ ← θ̇(1 − MAG), a fraction; negative is faster.
    #[arg(long, default_value_t = 0.0, value_parser = parse_finite, allow_hyphen_values = true)]
    pub disturbance: f64,
}

/// Runs `lcl walk`.
pub fn run(a: &WalkArgs) -> Result<(), String> {
    let (model, policy) = model_and_policy(&a.walker.model, a.walker.policy.as_deref())?;
    let controller = controller_of(policy.as_ref());
    if a.walker.steps > 100_000 {
        return Err("--steps must be at most 100000".into());
    }
    let start = a.walker.start();
    let w = walk(
        &model,
        controller,
        start,
        a.walker.steps,
        a.disturbance,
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
        return print_json(&json!({
            "outcome": if w.walked() { "walked" } else { "fell" },
            "fall_reason": w.fall.as_ref().map(|f| f.reason.as_str()),
            "steps": steps,
        }));
    }
    println!(
        "{:>4} {:>46} {:>9} {:>11} {:>11} {:>10} {:>10}",
        "step",
        "start [θ, φ, θ̇, φ̇]",
        "time (s)",
        "E start (J)",
        "E max (J)",
        "work (J)",
        "loss (J)"
    );
    for (i, s) in w.steps.iter().enumerate() {
        println!(
            "{:>4} {:>46} {:>9.5} {:>11.6} {:>11.6} {:>10.2e} {:>10.6}",
            i + 1,
            fmt_state(&s.start),
            s.step_time,
            s.energy_start,
            s.energy_max,
            s.work,
            s.impact_loss
        );
    }
    match &w.fall {
        None => println!("walked {} steps", w.steps.len()),
        Some(f) => println!(
            "fell in step {} after {:.4} s: {} (state {})",
            w.steps.len() + 1,
            f.time,
            f.reason.as_str(),
            fmt_state(&f.state)
        ),
    }
    Ok(())
}
