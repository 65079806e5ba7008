//! Arguments shared by the subcommands, and their validation.

use clap::Args;
use limit_cycle_lab::control::Policy;
use limit_cycle_lab::integrate::Tolerances;
use limit_cycle_lab::model::{State, Swm, SwmParams};
use limit_cycle_lab::sim::{Controller, Passive, StepOptions};
use limit_cycle_lab::synthesis::policy_file::PolicyFile;

use crate::input_file::read_text;

/// Model parameters and integration mode.
#[derive(Args, Clone, Debug)]
pub struct ModelArgs {
    /// Slope γ in rad [default: 0.004, or the policy's].
    #[arg(long, allow_hyphen_values = true)]
    pub slope: Option<f64>,
    /// Foot mass m_f in kg [default: 0.001, or the policy's].
    #[arg(long = "foot-mass", allow_hyphen_values = true)]
    pub foot_mass: Option<f64>,
    /// Tight tolerances (rtol 1e-10, atol 1e-12) instead of the thesis' (rtol 1e-3, atol 1e-6).
    #[arg(long)]
    pub tight: bool,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

impl ModelArgs {
    /// `base` (the reference model, or a policy's) with the slope and foot mass flags applied.
    pub fn params_over(&self, base: SwmParams) -> SwmParams {
        SwmParams {
            slope: self.slope.unwrap_or(base.slope),
            foot_mass: self.foot_mass.unwrap_or(base.foot_mass),
            ..base
        }
    }

    /// Parameters over the reference model.
    pub fn params(&self) -> SwmParams {
        self.params_over(SwmParams::default())
    }

    /// A validated model over `base`, or a message naming the bad value.
    pub fn model_over(&self, base: SwmParams) -> Result<Swm, String> {
        Swm::new(self.params_over(base)).map_err(|e| format!("invalid model: {e}"))
    }

    /// A validated model over the reference, or a message naming the bad value.
    pub fn model(&self) -> Result<Swm, String> {
        self.model_over(SwmParams::default())
    }

    /// Step options for the chosen tolerances.
    pub fn options(&self) -> StepOptions {
        StepOptions::with_tolerances(Tolerances::select(self.tight))
    }
}

/// A walker to simulate: model, start state and an optional policy (shared
/// by `lcl walk` and `lcl robustness`).
#[derive(Args, Clone, Debug)]
pub struct WalkerArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Start state θ,φ,θ̇,φ̇ (rad, rad/s); default the thesis' x0.
    #[arg(long, value_parser = parse_state, allow_hyphen_values = true)]
    pub state: Option<State>,
    /// A policy file (from `lcl fit` or `lcl learn`); its model is the default model.
    #[arg(long)]
    pub policy: Option<std::path::PathBuf>,
}

impl WalkerArgs {
    /// The start state (x0 unless --state).
    pub fn start(&self) -> State {
        self.state.unwrap_or(State::THESIS_X0)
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

/// Reads a policy file: the policy and the model it was made for.
pub fn load_policy(path: &std::path::Path) -> Result<(Policy, SwmParams), String> {
    let text = read_text(path)?;
    let file = PolicyFile::from_json(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok((file.policy().map_err(|e| e.to_string())?, file.model))
}

/// The model (the policy's, or the reference, with the flags applied) and the policy, if a file is given.
pub fn model_and_policy(
    args: &ModelArgs,
    policy: Option<&std::path::Path>,
) -> Result<(Swm, Option<Policy>), String> {
    let (policy, base) = match policy {
        Some(path) => {
            let (p, m) = load_policy(path)?;
            (Some(p), m)
        }
        None => (None, SwmParams::default()),
    };
    Ok((args.model_over(base)?, policy))
}

/// The policy as a controller, or the passive walker.
pub fn controller_of(policy: Option<&Policy>) -> &dyn Controller {
    match policy {
        Some(p) => p,
        None => &Passive,
    }
}
