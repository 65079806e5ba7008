//! Arguments shared by the subcommands, and their validation.

use clap::Args;
use limit_cycle_lab::integrate::Tolerances;
use limit_cycle_lab::model::{State, Swm, SwmParams};
use limit_cycle_lab::sim::StepOptions;

/// Model parameters and integration mode.
#[derive(Args, Clone, Debug)]
pub struct ModelArgs {
    /// Slope γ in rad.
    #[arg(long, default_value_t = 0.004, allow_negative_numbers = true)]
    pub slope: f64,
    /// Foot mass m_f in kg.
    #[arg(
        long = "foot-mass",
        default_value_t = 0.001,
        allow_negative_numbers = true
    )]
    pub foot_mass: f64,
    /// Tight tolerances (rtol 1e-10, atol 1e-12) instead of the thesis' (rtol 1e-3, atol 1e-6).
    #[arg(long)]
    pub tight: bool,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

impl ModelArgs {
    /// Parameters with the reference L, m_h, g.
    pub fn params(&self) -> SwmParams {
        SwmParams::with_slope_and_foot_mass(self.slope, self.foot_mass)
    }

    /// A validated model, or a message naming the bad value.
    pub fn model(&self) -> Result<Swm, String> {
        Swm::new(self.params()).map_err(|e| format!("invalid model: {e}"))
    }

    /// Step options for the chosen tolerances.
    pub fn options(&self) -> StepOptions {
        StepOptions::with_tolerances(Tolerances::select(self.tight))
    }
}

/// Parses `θ,φ,θ̇,φ̇` (rad, rad/s).
pub fn parse_state(s: &str) -> Result<State, String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if parts.len() != 4 {
        return Err(format!(
            "expected four comma-separated numbers θ,φ,θ̇,φ̇ but got {} in {s:?}",
            parts.len()
        ));
    }
    let mut v = [0.0; 4];
    for (slot, (part, name)) in v.iter_mut().zip(parts.iter().zip(["θ", "φ", "θ̇", "φ̇"])) {
        let x: f64 = part
            .parse()
            .map_err(|_| format!("{name} = {part:?} is not a number"))?;
        if !x.is_finite() {
            return Err(format!("{name} = {part:?} must be finite"));
        }
        *slot = x;
    }
    Ok(State::from_array(v))
}

/// Parses a finite number (rejects NaN and infinity).
pub fn parse_finite(s: &str) -> Result<f64, String> {
    let x: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("{s:?} is not a number"))?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!("{s:?} must be finite"))
    }
}

/// Formats a state as `[θ, φ, θ̇, φ̇]` with fixed precision.
pub fn fmt_state(s: &State) -> String {
    format!(
        "[{:.6}, {:.6}, {:.6}, {:.6}]",
        s.theta, s.phi, s.theta_dot, s.phi_dot
    )
}

/// Pretty JSON to stdout.
pub fn print_json(value: &serde_json::Value) -> Result<(), String> {
    let text = serde_json::to_string_pretty(value).map_err(|e| e.to_string())?;
    println!("{text}");
    Ok(())
}
