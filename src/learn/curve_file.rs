//! The learning-curve file (JSON, and CSV for spreadsheets): the noise-free
//! return per iteration of one or more seeded PoWER trials, their mean ± std,
//! and everything needed to re-run them.
//!
//! ```json
//! {"format":"limit-cycle-lab/learning-curve","version":1,"case":"slope-modified","param":"pf",
//!  "model":{…},"settings":{…PowerSettings…},
//!  "trials":[{"seed":1,"returns":[J0,…,Jn],"batch_mean":[…n…],"best":[…n+1…]}],
//!  "mean":[…],"std":[…],"provenance":{"tolerance","rbf","crate_version",…}}
//! ```
//! Reading checks every field and names the one that is wrong; unknown keys
//! (also inside `model`, `settings` and the trials) are errors that name them.

use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

use crate::control::PolicyForm;
use crate::learn::trials::mean_std;
use crate::learn::{PowerError, PowerSettings};
use crate::model::{ModelError, SwmParams};
use crate::synthesis::file_header::{HeaderError, check_header};

/// The `format` tag.
pub const FORMAT: &str = "limit-cycle-lab/learning-curve";
/// The current `version`.
pub const VERSION: u32 = 1;

/// Why a text is not a usable learning-curve file; each names the field at fault.
#[derive(Debug, thiserror::Error)]
pub enum CurveFileError {
    /// Not JSON, a missing or unknown field, or a value of the wrong type
    /// (serde's message names the field and the line).
    #[error("not a valid learning-curve file: {0}")]
    Syntax(#[source] serde_json::Error),
    /// Another kind of file, or another version.
    #[error(transparent)]
    Header(#[from] HeaderError),
    /// A model parameter out of range, named as `model.<field>`.
    #[error("field \"model.{field}\": {0}", field = .0.field().unwrap_or("?"))]
    Model(ModelError),
    /// PoWER settings that make no run.
    #[error("field \"settings\": {0}")]
    Settings(PowerError),
    /// No trial.
    #[error("field \"trials\" is empty")]
    NoTrials,
    /// A trial without returns (the trial's index).
    #[error("field \"trials[{0}].returns\" is empty")]
    NoReturns(usize),
    /// A return that is negative, NaN or infinite.
    #[error("field \"trials[{trial}].returns\" holds {value}; returns are finite and ≥ 0")]
    BadReturn {
        /// The trial's index.
        trial: usize,
        /// The return.
        value: f64,
    },
    /// A per-iteration list of the wrong length.
    #[error(
        "field \"trials[{trial}].{field}\" has {got} entries, expected {expected} (one per {per})"
    )]
    Length {
        /// The trial's index.
        trial: usize,
        /// "batch_mean" or "best".
        field: &'static str,
        /// Its entries.
        got: usize,
        /// The entries it needs.
        expected: usize,
        /// "update" or "return".
        per: &'static str,
    },
    /// `mean` or `std` is not what the trials' returns give.
    #[error("field \"{0}\" does not match the trials' returns")]
    Statistics(&'static str),
}

/// One trial's curve.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrialCurve {
    /// Noise seed of the trial.
    pub seed: u64,
    /// Noise-free return J0 (fitted policy) … Jn (after update n).
    pub returns: Vec<f64>,
    /// Mean return of the perturbed batch of iterations 1 … n.
    pub batch_mean: Vec<f64>,
    /// Best noise-free return so far, per entry of `returns`.
    pub best: Vec<f64>,
}

/// The file's content.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CurveFile {
    /// Always [`FORMAT`].
    pub format: String,
    /// Always [`VERSION`].
    pub version: u32,
    /// "reference", "slope-modified", "mass-modified" or "custom".
    pub case: String,
    /// The policy form that learned.
    pub param: PolicyForm,
    /// The model it learned on.
    pub model: SwmParams,
    /// Every PoWER setting.
    pub settings: PowerSettings,
    /// The trials, primary first.
    pub trials: Vec<TrialCurve>,
    /// Mean of `returns` over the trials, per iteration (shortest trial's length).
    pub mean: Vec<f64>,
    /// Population std of `returns` over the trials.
    pub std: Vec<f64>,
    /// Tolerance, RBF convention, crate version, and anything else worth keeping.
    pub provenance: Map<String, Value>,
}

impl CurveFile {
    /// Wraps trials with their settings; computes mean and std and adds the
    /// crate version to the provenance.
    pub fn new(
        case: &str,
        param: PolicyForm,
        model: SwmParams,
        settings: PowerSettings,
        trials: Vec<TrialCurve>,
        mut provenance: Map<String, Value>,
    ) -> Self {
        provenance.insert(
            "crate_version".into(),
            Value::from(env!("CARGO_PKG_VERSION")),
        );
        let (mean, std) = mean_std(&trials.iter().map(|t| t.returns.clone()).collect::<Vec<_>>());
        Self {
            format: FORMAT.into(),
            version: VERSION,
            case: case.into(),
            param,
            model,
            settings,
            trials,
            mean,
            std,
            provenance,
        }
    }

    /// Pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_else(|e| format!("{{\"error\":\"{e}\"}}"))
    }

    /// Parses and validates a curve file; the error names the offending field.
    pub fn from_json(text: &str) -> Result<Self, CurveFileError> {
        let file: CurveFile = serde_json::from_str(text).map_err(CurveFileError::Syntax)?;
        file.validate()?;
        Ok(file)
    }

    fn validate(&self) -> Result<(), CurveFileError> {
        check_header((&self.format, self.version), (FORMAT, VERSION))?;
        self.model.validate().map_err(CurveFileError::Model)?;
        self.settings.validate().map_err(CurveFileError::Settings)?;
        if self.trials.is_empty() {
            return Err(CurveFileError::NoTrials);
        }
        for (trial, t) in self.trials.iter().enumerate() {
            t.validate(trial)?;
        }
        let expected = Self::new(
            &self.case,
            self.param,
            self.model,
            self.settings,
            self.trials.clone(),
            Map::new(),
        );
        for (name, ours, theirs) in [
            ("mean", &self.mean, &expected.mean),
            ("std", &self.std, &expected.std),
        ] {
            let agrees = ours.len() == theirs.len()
                && ours
                    .iter()
                    .zip(theirs)
                    .all(|(a, b)| (a - b).abs() <= 1e-9 * (1.0 + b.abs()));
            if !agrees {
                return Err(CurveFileError::Statistics(name));
            }
        }
        Ok(())
    }

    /// CSV, one row per trial and iteration, with `#` comment lines first
    /// (case, form, model, settings, provenance as JSON):
    /// `iteration,trial,seed,noise_free_return,batch_mean,best_return,mean,std`.
    pub fn to_csv(&self) -> String {
        let mut out = String::new();
        out.push_str(&format!("# {FORMAT} v{}\n", self.version));
        out.push_str(&format!(
            "# case: {}, param: {}\n",
            self.case,
            self.param.as_str()
        ));
        out.push_str(&format!("# model: {}\n", one_line(&self.model)));
        out.push_str(&format!("# settings: {}\n", one_line(&self.settings)));
        out.push_str(&format!("# provenance: {}\n", one_line(&self.provenance)));
        out.push_str("iteration,trial,seed,noise_free_return,batch_mean,best_return,mean,std\n");
        for (t, trial) in self.trials.iter().enumerate() {
            for (i, j) in trial.returns.iter().enumerate() {
                let cell = |v: Option<&f64>| v.map_or(String::new(), |x| format!("{x:e}"));
                out.push_str(&format!(
                    "{i},{t},{},{j:e},{},{},{},{}\n",
                    trial.seed,
                    cell(i.checked_sub(1).and_then(|k| trial.batch_mean.get(k))),
                    cell(trial.best.get(i)),
                    cell(self.mean.get(i)),
                    cell(self.std.get(i)),
                ));
            }
        }
        out
    }
}

impl TrialCurve {
    /// Checks trial number `trial`: returns finite and ≥ 0, one batch mean
    /// per update, one best return per return.
    fn validate(&self, trial: usize) -> Result<(), CurveFileError> {
        if self.returns.is_empty() {
            return Err(CurveFileError::NoReturns(trial));
        }
        if let Some(&value) = self.returns.iter().find(|j| !(j.is_finite() && **j >= 0.0)) {
            return Err(CurveFileError::BadReturn { trial, value });
        }
        let n = self.returns.len();
        for (field, got, expected, per) in [
            ("batch_mean", self.batch_mean.len(), n - 1, "update"),
            ("best", self.best.len(), n, "return"),
        ] {
            if got != expected {
                return Err(CurveFileError::Length {
                    trial,
                    field,
                    got,
                    expected,
                    per,
                });
            }
        }
        Ok(())
    }
}

/// One-line JSON, for the CSV's comment lines.
fn one_line<T: Serialize>(v: &T) -> String {
    serde_json::to_string(v).unwrap_or_default()
}
