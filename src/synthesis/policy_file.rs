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
use crate::synthesis::file_error::{FileError, parse};
use crate::synthesis::file_header::{CRATE_VERSION, check_header};
use crate::synthesis::file_text::decode;

/// The `format` tag.
pub const FORMAT: &str = "limit-cycle-lab/policy";
/// The current `version`.
pub const VERSION: u32 = 1;

/// What only a policy file can get wrong (see [`FileError`]).
#[derive(Debug, thiserror::Error)]
pub enum PolicyProblem {
    /// A model parameter out of range (at `model.<field>`).
    #[error(transparent)]
    Model(ModelError),
    /// The centres or the radius scale make no basis.
    #[error(transparent)]
    Basis(BasisError),
    /// The weights do not fit the form and the basis.
    #[error(transparent)]
    Policy(PolicyError),
}

/// Why a text is not a usable policy file; each names the field at fault.
pub type PolicyFileError = FileError<PolicyProblem>;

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
    /// Case, tolerance, training data, crate version, and anything else
    /// worth keeping (every key once, at most
    /// [`MAX_PROVENANCE_VALUES`](crate::synthesis::provenance::MAX_PROVENANCE_VALUES) values).
    #[serde(deserialize_with = "crate::synthesis::provenance::deserialize")]
    pub provenance: Map<String, Value>,
}

/// Largest weight magnitude a file may hold: ψ values (J) or torque
/// weights (N·m); fitted and learned policies are of order 1 and below.
pub const MAX_WEIGHT: f64 = 1e6;

impl PolicyFile {
    /// Wraps a policy with its model and provenance (the crate version is added).
    pub fn new(policy: &Policy, model: SwmParams, mut provenance: Map<String, Value>) -> Self {
        provenance.insert("crate_version".into(), Value::from(CRATE_VERSION));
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
        let file: PolicyFile = parse(text, "policy")?;
        check_header((&file.format, file.version), (FORMAT, VERSION))?;
        file.model.validate().map_err(|e| {
            let field = format!("model.{}", e.field().unwrap_or("?"));
            FileError::field(field, PolicyProblem::Model(e))
        })?;
        for (i, &w) in file.weights.iter().enumerate() {
            FileError::check_range(|| format!("weights[{i}]"), w, [-MAX_WEIGHT, MAX_WEIGHT], "")?;
        }
        // What `policy` checks, without building the basis: O(S).
        RbfBasis::check(&file.centers, file.radius_scale).map_err(basis_error)?;
        Policy::check(file.param, file.centers.len(), &file.weights).map_err(policy_error)?;
        Ok(file)
    }

    /// [`from_json`](Self::from_json) of a file's bytes (UTF-8, an optional
    /// byte-order mark, at most 64 MiB), as the CLI and the page read them.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, PolicyFileError> {
        Self::from_json(decode(bytes)?)
    }

    /// The policy, validated: builds its basis in O(S log S), once per call.
    pub fn policy(&self) -> Result<Policy, PolicyFileError> {
        let basis = RbfBasis::new(self.centers.clone(), self.radius_scale).map_err(basis_error)?;
        Policy::new(self.param, basis, self.weights.clone()).map_err(policy_error)
    }
}

fn basis_error(e: BasisError) -> PolicyFileError {
    FileError::field(e.field(), PolicyProblem::Basis(e))
}

fn policy_error(e: PolicyError) -> PolicyFileError {
    FileError::field("weights", PolicyProblem::Policy(e))
}
