//! Arguments shared by the subcommands, and their validation.

use clap::Args;
use limit_cycle_lab::control::{Policy, VirtualGravity};
use limit_cycle_lab::integrate::Tolerances;
use limit_cycle_lab::model::{State, Swm, SwmParams};
use limit_cycle_lab::sim::{Controller, DisturbanceKind, Passive, StepOptions};
use limit_cycle_lab::synthesis::policy_file::PolicyFile;

use limit_cycle_lab::model::limits;

use crate::input_file::read_text;

/// Model parameters and integration mode.
#[derive(Args, Clone, Debug)]
pub struct ModelArgs {
    /// Slope γ in rad, -0.5 to 0.5 [default: 0.004, or the policy's; 0 with --virtual-gravity].
    #[arg(long, value_parser = parse_finite, allow_hyphen_values = true)]
    pub slope: Option<f64>,
    /// Foot mass m_f in kg, 1e-9 to 1 [default: 0.001, or the policy's].
    #[arg(long = "foot-mass", value_parser = parse_finite, allow_hyphen_values = true)]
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
    /// Start state θ,φ,θ̇,φ̇: angles within ±π rad, rates within ±100 rad/s;
    /// default the thesis' x0.
    #[arg(long, value_parser = parse_state, allow_hyphen_values = true)]
    pub state: Option<State>,
    /// A policy file (from `lcl fit` or `lcl learn`); its model is the default model.
    #[arg(long)]
    pub policy: Option<std::path::PathBuf>,
    /// Virtual gravity towards the virtual slope GAMMA in rad (Asano & Yamakita
    /// 2001; the listing's `controller_vg`) instead of a policy; the real
    /// slope defaults to 0 (flat ground), as the listing sets it.
    #[arg(long = "virtual-gravity", value_name = "GAMMA", value_parser = parse_finite, allow_hyphen_values = true)]
    pub virtual_gravity: Option<f64>,
    /// The velocity disturbed at step 1: theta-dot (the stance leg, the
    /// default) or phi-dot (the swing leg, the listing's `disturbance.which = 4`).
    #[arg(long, default_value = "theta-dot", value_parser = parse_disturb)]
    pub disturb: DisturbanceKind,
}

impl WalkerArgs {
    /// The start state (x0 unless --state).
    pub fn start(&self) -> State {
        self.state.unwrap_or(State::THESIS_X0)
    }

    /// The model and the controller to walk: a policy file's, virtual
    /// gravity, or the passive walker.
    pub fn walker(&self) -> Result<(Swm, Walker), String> {
        match (self.virtual_gravity, &self.policy) {
            (Some(_), Some(_)) => {
                Err("--virtual-gravity and --policy are two controllers: give one".into())
            }
            (Some(gamma), None) => virtual_gravity(&self.model, gamma),
            (None, policy) => {
                let (model, policy) = model_and_policy(&self.model, policy.as_deref())?;
                Ok((model, policy.map_or(Walker::Passive, Walker::Policy)))
            }
        }
    }
}

/// A controller the CLI can walk with.
pub enum Walker {
    /// No torques.
    Passive,
    /// An RBF policy from a file.
    Policy(Policy),
    /// Virtual gravity.
    VirtualGravity(VirtualGravity),
}

impl Walker {
    /// The controller.
    pub fn controller(&self) -> &dyn Controller {
        match self {
            Self::Passive => &Passive,
            Self::Policy(p) => p,
            Self::VirtualGravity(v) => v,
        }
    }
}

/// The model (flat ground unless --slope) and virtual gravity towards `gamma`.
pub fn virtual_gravity(args: &ModelArgs, gamma: f64) -> Result<(Swm, Walker), String> {
    let flat = SwmParams {
        slope: 0.0,
        ..SwmParams::default()
    };
    let model = args.model_over(flat)?;
    let vg = VirtualGravity::new(&model, gamma).map_err(|e| format!("--virtual-gravity: {e}"))?;
    Ok((model, Walker::VirtualGravity(vg)))
}

/// Parses "theta-dot" or "phi-dot".
pub fn parse_disturb(s: &str) -> Result<DisturbanceKind, String> {
    DisturbanceKind::parse(s).map_err(|e| e.to_string())
}

/// Parses `LP,LE`, the listing's sample weights λ_p (cycle samples) and λ_e
/// (transient samples): two finite positive numbers.
pub fn parse_sample_weights(s: &str) -> Result<[f64; 2], String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    let [p, e] = parts.as_slice() else {
        return Err(format!("expected LP,LE (two numbers) but got {s:?}"));
    };
    let weight = |name: &str, t: &str| {
        t.parse::<f64>()
            .ok()
            .filter(|w| w.is_finite() && *w > 0.0)
            .ok_or_else(|| format!("{name} = {t:?} must be a finite positive number"))
    };
    Ok([weight("λ_p", p)?, weight("λ_e", e)?])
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
    limits::check_state(v)
        .map(State::from_array)
        .map_err(|e| e.to_string())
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
