//! The policy file (JSON): a fitted or learned policy with its model and where it came from.
//!
//! ```json
//! {"format":"limit-cycle-lab/policy","version":1,"param":"pf",
//!  "model":{"slope":0.0,"foot_mass":0.001,"leg_length":1.0,"hip_mass":1.0,"gravity":10.0},
//!  "centers":[[0.15,0.3],…],"radius_scale":5.7296,"weights":[…],
//!  "provenance":{"case":"slope-modified","tolerance":"thesis","training":"…","crate_version":"0.1.0"}}
//! ```
//! Unconstrained weights are 2N values, ankle first, then hip. Reading checks
//! every field and names the one that is wrong.

use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

use crate::control::policy::{Policy, PolicyForm};
use crate::control::rbf::RbfBasis;
use crate::model::SwmParams;

/// The `format` tag.
pub const FORMAT: &str = "limit-cycle-lab/policy";
/// The current `version`.
pub const VERSION: u32 = 1;

/// The file's content.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PolicyFile {
    /// Always [`FORMAT`].
    pub format: String,
    /// Always [`VERSION`].
    pub version: u32,
    /// "pf" or "unconstrained".
    pub param: PolicyForm,
    /// The model the policy was made for.
    pub model: SwmParams,
    /// RBF centres (θ, φ) in rad.
    pub centers: Vec<[f64; 2]>,
    /// s in 1/rad (support radius 1/s).
    pub radius_scale: f64,
    /// N (PF) or 2N (unconstrained: ankle, then hip) weights.
    pub weights: Vec<f64>,
    /// Case, tolerance, training data, crate version, and anything else worth keeping.
    pub provenance: Map<String, Value>,
}

/// Checks a file's `format` and `version` fields against what this program
/// reads (shared by the policy and the learning-curve files).
pub fn check_header(found: (&str, u32), expected: (&str, u32)) -> Result<(), String> {
    let ((format, version), (want_format, want_version)) = (found, expected);
    if format != want_format {
        return Err(format!(
            "field \"format\" is {format:?}, expected {want_format:?}"
        ));
    }
    if version != want_version {
        return Err(format!(
            "field \"version\" is {version}, this program reads version {want_version}"
        ));
    }
    Ok(())
}

/// Largest weight magnitude a file may hold: ψ values (J) or torque
/// weights (N·m); the thesis' policies are of order 1 and below.
pub const MAX_WEIGHT: f64 = 1e6;

impl PolicyFile {
    /// Wraps a policy with its model and provenance (the crate version is added).
    pub fn new(policy: &Policy, model: SwmParams, mut provenance: Map<String, Value>) -> Self {
        provenance.insert(
            "crate_version".into(),
            Value::from(env!("CARGO_PKG_VERSION")),
        );
        Self {
            format: FORMAT.into(),
            version: VERSION,
            param: policy.form(),
            model,
            centers: policy.basis().centers().to_vec(),
            radius_scale: policy.basis().scale(),
            weights: policy.weights().to_vec(),
            provenance,
        }
    }

    /// Pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_else(|e| format!("{{\"error\":\"{e}\"}}"))
    }

    /// Parses and validates a policy file; the error names the offending field.
    pub fn from_json(text: &str) -> Result<Self, String> {
        let file: PolicyFile =
            serde_json::from_str(text).map_err(|e| format!("not a valid policy file: {e}"))?;
        check_header((&file.format, file.version), (FORMAT, VERSION))?;
        file.model
            .validate()
            .map_err(|e| format!("field \"model\": {e}"))?;
        if let Some((i, w)) = file
            .weights
            .iter()
            .enumerate()
            .find(|(_, w)| w.abs() > MAX_WEIGHT)
        {
            return Err(format!(
                "field \"weights\": weight {i} is {w:e}, beyond ±{MAX_WEIGHT:e} \
                 (fitted and learned policies stay far below)"
            ));
        }
        file.policy()?;
        Ok(file)
    }

    /// The policy, validated.
    pub fn policy(&self) -> Result<Policy, String> {
        let basis = RbfBasis::new(self.centers.clone(), self.radius_scale).map_err(|e| {
            let field = if e.contains("scale") {
                "radius_scale"
            } else {
                "centers"
            };
            format!("field \"{field}\": {e}")
        })?;
        Policy::new(self.param, basis, self.weights.clone())
            .map_err(|e| format!("field \"weights\": {e}"))
    }
}
