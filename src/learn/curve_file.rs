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
//! Reading checks every field and names the one that is wrong.

use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

use crate::control::PolicyForm;
use crate::learn::PowerSettings;
use crate::learn::trials::mean_std;
use crate::model::SwmParams;
use crate::synthesis::policy_file::check_header;

/// The `format` tag.
pub const FORMAT: &str = "limit-cycle-lab/learning-curve";
/// The current `version`.
pub const VERSION: u32 = 1;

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
    pub fn from_json(text: &str) -> Result<Self, String> {
        let file: CurveFile = serde_json::from_str(text)
            .map_err(|e| format!("not a valid learning-curve file: {e}"))?;
        file.validate()?;
        Ok(file)
    }

    fn validate(&self) -> Result<(), String> {
        check_header((&self.format, self.version), (FORMAT, VERSION))?;
        self.model
            .validate()
            .map_err(|e| format!("field \"model\": {e}"))?;
        self.settings
            .validate()
            .map_err(|e| format!("field \"settings\": {e}"))?;
        if self.trials.is_empty() {
            return Err("field \"trials\" is empty".into());
        }
        for (i, t) in self.trials.iter().enumerate() {
            let at = |f: &str| format!("field \"trials[{i}].{f}\"");
            if t.returns.is_empty() {
                return Err(format!("{} is empty", at("returns")));
            }
            if let Some(j) = t.returns.iter().find(|j| !(j.is_finite() && **j >= 0.0)) {
                return Err(format!(
                    "{} holds {j}; returns are finite and ≥ 0",
                    at("returns")
                ));
            }
            if t.batch_mean.len() + 1 != t.returns.len() {
                return Err(format!(
                    "{} has {} entries, expected {} (one per update)",
                    at("batch_mean"),
                    t.batch_mean.len(),
                    t.returns.len() - 1
                ));
            }
            if t.best.len() != t.returns.len() {
                return Err(format!(
                    "{} has {} entries, expected {} (one per return)",
                    at("best"),
                    t.best.len(),
                    t.returns.len()
                ));
            }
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
                return Err(format!(
                    "field \"{name}\" does not match the trials' returns"
                ));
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

/// One-line JSON, for the CSV's comment lines.
fn one_line<T: Serialize>(v: &T) -> String {
    serde_json::to_string(v).unwrap_or_default()
}
