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
use crate::synthesis::file_error::{FileError, parse};
use crate::synthesis::file_header::{CRATE_VERSION, check_header};
use crate::synthesis::file_text::decode;

/// The `format` tag.
pub const FORMAT: &str = "limit-cycle-lab/learning-curve";
/// The current `version`.
pub const VERSION: u32 = 1;

/// What only a learning-curve file can get wrong (see [`FileError`]).
#[derive(Debug, thiserror::Error)]
pub enum CurveProblem {
    /// A model parameter out of range (at `model.<field>`).
    #[error(transparent)]
    Model(ModelError),
    /// PoWER settings that make no run.
    #[error(transparent)]
    Settings(PowerError),
    /// A list that must not be empty.
    #[error("is empty")]
    Empty,
    /// A per-iteration list of the wrong length.
    #[error("has {got} entries, expected {expected} (one per {per})")]
    Length {
        /// Its entries.
        got: usize,
        /// The entries it needs.
        expected: usize,
        /// "update" or "return".
        per: &'static str,
    },
    /// More returns than the settings' iterations give.
    #[error("has {got} entries, but settings.iterations = {iterations} gives at most {}", iterations + 1)]
    TooLong {
        /// Its entries.
        got: usize,
        /// `settings.iterations`.
        iterations: usize,
    },
    /// `mean` or `std` is not what the trials' returns give.
    #[error("does not match the trials' returns")]
    Statistics,
}

/// Why a text is not a usable learning-curve file; each names the field at fault.
pub type CurveFileError = FileError<CurveProblem>;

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
    /// Tolerance, RBF convention, crate version, and anything else worth
    /// keeping (every key once, a bounded number of values).
    #[serde(deserialize_with = "crate::synthesis::provenance::deserialize")]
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
        provenance.insert("crate_version".into(), Value::from(CRATE_VERSION));
        let (mean, std) = returns_mean_std(&trials);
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
        let file: CurveFile = parse(text, "learning-curve")?;
        file.validate()?;
        Ok(file)
    }

    /// [`from_json`](Self::from_json) of a file's bytes (UTF-8, an optional
    /// byte-order mark, at most 64 MiB), as the CLI and the page read them.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, CurveFileError> {
        Self::from_json(decode(bytes)?)
    }

    /// The most a noise-free return can be: R_step per step of an episode.
    fn max_return(&self) -> f64 {
        self.settings.episode.horizon as f64 * self.settings.episode.reward.step.max(0.0)
    }

    fn validate(&self) -> Result<(), CurveFileError> {
        check_header((&self.format, self.version), (FORMAT, VERSION))?;
        self.model.validate().map_err(|e| {
            let field = format!("model.{}", e.field().unwrap_or("?"));
            FileError::field(field, CurveProblem::Model(e))
        })?;
        self.settings
            .validate()
            .map_err(|e| FileError::field("settings", CurveProblem::Settings(e)))?;
        if self.trials.is_empty() {
            return Err(FileError::field("trials", CurveProblem::Empty));
        }
        for (trial, t) in self.trials.iter().enumerate() {
            t.validate(trial, self.settings.iterations, self.max_return())?;
        }
        let (mean, std) = returns_mean_std(&self.trials);
        for (name, ours, theirs) in [("mean", &self.mean, &mean), ("std", &self.std, &std)] {
            let agrees = ours.len() == theirs.len()
                && ours
                    .iter()
                    .zip(theirs)
                    .all(|(a, b)| (a - b).abs() <= 1e-9 * (1.0 + b.abs()));
            if !agrees {
                return Err(FileError::field(name, CurveProblem::Statistics));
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
    /// Checks trial number `trial`: 1 to `iterations` + 1 returns, each in
    /// [0, `max_return`], one batch mean per update, one best return per return.
    fn validate(
        &self,
        trial: usize,
        iterations: usize,
        max_return: f64,
    ) -> Result<(), CurveFileError> {
        let at = |field: &str| format!("trials[{trial}].{field}");
        let n = self.returns.len();
        if n == 0 {
            return Err(FileError::field(at("returns"), CurveProblem::Empty));
        }
        if n > iterations.saturating_add(1) {
            return Err(FileError::field(
                at("returns"),
                CurveProblem::TooLong { got: n, iterations },
            ));
        }
        for (i, &j) in self.returns.iter().enumerate() {
            FileError::check_range(|| at(&format!("returns[{i}]")), j, [0.0, max_return], "")?;
        }
        for (field, got, expected, per) in [
            ("batch_mean", self.batch_mean.len(), n - 1, "update"),
            ("best", self.best.len(), n, "return"),
        ] {
            if got != expected {
                return Err(FileError::field(
                    at(field),
                    CurveProblem::Length { got, expected, per },
                ));
            }
        }
        Ok(())
    }
}

/// Mean and std of the trials' returns, per iteration (no copy of them).
fn returns_mean_std(trials: &[TrialCurve]) -> (Vec<f64>, Vec<f64>) {
    mean_std(
        &trials
            .iter()
            .map(|t| t.returns.as_slice())
            .collect::<Vec<_>>(),
    )
}

/// One-line JSON, for the CSV's comment lines.
fn one_line<T: Serialize>(v: &T) -> String {
    serde_json::to_string(v).unwrap_or_default()
}
