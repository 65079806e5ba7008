//! The policy file (JSON): a fitted or learned policy with its model and where it came from.
//!
//! ```json
//! {"format":"limit-cycle-lab/policy","version":1,"param":"pf",
//!  "model":{"slope":0.0,"foot_mass":0.001,"leg_length":1.0,"hip_mass":1.0,"gravity":10.0},
//!  "centers":[[0.15,0.3],…],"radius_scale":5.7296,"weights":[…],
//!  "provenance":{"case":"slope-modified","tolerance":"thesis","training":"…","crate_version":"0.1.0"}}
//! ```
//! Unconstrained weights are 2N values, ankle first, then hip. Reading checks
//! every field and names the one that is wrong; a key the format does not
//! have, at the top or inside `model`, is an error that names it
//! (`provenance` is free-form). Loading costs O(S log S) in the number of
//! centres S, at most [`MAX_CENTERS`](crate::control::rbf::MAX_CENTERS).

use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

use crate::control::policy::{Policy, PolicyError, PolicyForm};
use crate::control::rbf::{BasisError, RbfBasis};
use crate::model::{ModelError, SwmParams};
use crate::synthesis::file_header::{HeaderError, check_header};

/// The `format` tag.
pub const FORMAT: &str = "limit-cycle-lab/policy";
/// The current `version`.
pub const VERSION: u32 = 1;

/// Why a text is not a usable policy file; each names the field at fault.
#[derive(Debug, thiserror::Error)]
pub enum PolicyFileError {
    /// Not JSON, a missing or unknown field, or a value of the wrong type
    /// (serde's message names the field and the line).
    #[error("not a valid policy file: {0}")]
    Syntax(#[source] serde_json::Error),
    /// Another kind of file, or another version.
    #[error(transparent)]
    Header(#[from] HeaderError),
    /// A model parameter out of range, named as `model.<field>`.
    #[error("field \"model.{field}\": {0}", field = .0.field().unwrap_or("?"))]
    Model(ModelError),
    /// A weight beyond ±[`MAX_WEIGHT`].
    #[error(
        "field \"weights\": weight {index} is {value:e}, beyond ±{MAX_WEIGHT:e} (fitted and learned policies stay far below)"
    )]
    WeightTooLarge {
        /// The weight's index.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// The centres or the radius scale make no basis.
    #[error("field \"{field}\": {0}", field = .0.field())]
    Basis(BasisError),
    /// The weights do not fit the form and the basis.
    #[error("field \"weights\": {0}")]
    Policy(PolicyError),
}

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
    ///
    /// ```
    /// use limit_cycle_lab::synthesis::policy_file::PolicyFile;
    ///
    /// let text = r#"{"format":"limit-cycle-lab/policy","version":1,"param":"pf",
    ///   "model":{"slope":0.0,"foot_mass":0.001,"leg_length":1.0,"hip_mass":1.0,"gravity":1e300},
    ///   "centers":[[0.15,0.3]],"radius_scale":5.73,"weights":[1.0],"provenance":{}}"#;
    /// let err = PolicyFile::from_json(text).unwrap_err().to_string();
    /// assert!(err.starts_with("field \"model.gravity\": gravity 1e300 m/s² is outside"), "{err}");
    /// let fixed = text.replace("1e300", "10.0");
    /// assert_eq!(PolicyFile::from_json(&fixed)?.policy()?.basis().len(), 1);
    /// # Ok::<(), limit_cycle_lab::synthesis::policy_file::PolicyFileError>(())
    /// ```
    pub fn from_json(text: &str) -> Result<Self, PolicyFileError> {
        let file: PolicyFile = serde_json::from_str(text).map_err(PolicyFileError::Syntax)?;
        check_header((&file.format, file.version), (FORMAT, VERSION))?;
        file.model.validate().map_err(PolicyFileError::Model)?;
        if let Some((index, &value)) = file
            .weights
            .iter()
            .enumerate()
            .find(|(_, w)| w.abs() > MAX_WEIGHT)
        {
            return Err(PolicyFileError::WeightTooLarge { index, value });
        }
        // What `policy` checks, without building the basis: O(S).
        RbfBasis::check(&file.centers, file.radius_scale).map_err(PolicyFileError::Basis)?;
        Policy::check(file.param, file.centers.len(), &file.weights)
            .map_err(PolicyFileError::Policy)?;
        Ok(file)
    }

    /// The policy, validated: builds its basis in O(S log S), once per call.
    pub fn policy(&self) -> Result<Policy, PolicyFileError> {
        let basis = RbfBasis::new(self.centers.clone(), self.radius_scale)
            .map_err(PolicyFileError::Basis)?;
        Policy::new(self.param, basis, self.weights.clone()).map_err(PolicyFileError::Policy)
    }
}
