//! The messages between the page and its fit worker, as JSON: the page's
//! [`FitRequest`], and the worker's [`FitMessage`] after each slice (the
//! progress, the basin's start states scanned since the last message, and
//! once the fit is done, its result). The policy travels as a policy file,
//! whose round trip is lossless, so the page gets the worker's fit bit for bit.

use serde::{Deserialize, Serialize};

use crate::control::PolicyForm;
use crate::model::SwmParams;
use crate::synthesis::FitReport;
use crate::synthesis::policy_file::PolicyFile;
use crate::synthesis::training::{BasinOutcome, BasinPoint};

/// What the page asks of the fit worker.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitRequest {
    /// The fit's number; the worker's messages carry it.
    pub generation: u32,
    /// What to fit (replacing any fit in progress); `None` stops this generation's fit.
    pub fit: Option<FitOrder>,
}

/// A fit to make.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitOrder {
    /// The model the policy is fitted for.
    pub model: SwmParams,
    /// The policy's form.
    pub form: PolicyForm,
}

/// What the fit worker sends the page after each slice of its fit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitMessage {
    /// The request it answers.
    pub generation: u32,
    /// Progress of the whole fit, scan and least squares, per mille.
    pub progress: usize,
    /// True while the worker scans the basin.
    pub scanning: bool,
    /// The start states scanned since the previous message, in scan order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub points: Vec<WirePoint>,
    /// The end of the fit (in the last message only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub done: Option<FitDone>,
}

/// The end of a fit in the worker.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitDone {
    /// The fitted policy, or why the fit failed (as the page's own would).
    pub result: Result<FittedPolicy, String>,
    /// When this fit scanned the basin: how many start states it sent, and
    /// the reference step (which the worker keeps with the samples).
    pub scanned: Option<ScanSummary>,
}

/// A fitted policy as the worker sends it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FittedPolicy {
    /// The policy and the model it was fitted for.
    pub policy: PolicyFile,
    /// Training samples used.
    pub n_samples: usize,
    /// RMS of τ_fit − τ₀ over the samples, N·m, [ankle, hip].
    pub rms_error: [f64; 2],
}

impl FittedPolicy {
    /// The report of a fit for `model`.
    pub fn of(report: &FitReport, model: SwmParams) -> Self {
        Self {
            policy: PolicyFile::new(&report.policy, model, serde_json::Map::new()),
            n_samples: report.n_samples,
            rms_error: report.rms_error,
        }
    }

    /// The report back (an error names what in the policy file is wrong).
    pub fn into_report(self) -> Result<FitReport, String> {
        Ok(FitReport {
            policy: self.policy.policy().map_err(|e| e.to_string())?,
            n_samples: self.n_samples,
            rms_error: self.rms_error,
        })
    }
}

/// The scan a fit made, besides its start states.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScanSummary {
    /// Start states scanned (the page checks it received them all).
    pub points: usize,
    /// The reference limit-cycle step in (θ, φ), rad.
    pub reference_path: Vec<[f64; 2]>,
}

/// A scanned start state: θ (rad), θ̇ (rad/s) and its outcome.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WirePoint(pub f64, pub f64, pub WireOutcome);

/// [`BasinOutcome`] on the wire.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum WireOutcome {
    /// Walked all steps and converged to the fixed point.
    Converged,
    /// Walked all steps without converging.
    Walked,
    /// Fell.
    Fell,
}

impl From<&BasinPoint> for WirePoint {
    fn from(p: &BasinPoint) -> Self {
        let outcome = match p.outcome {
            BasinOutcome::Converged => WireOutcome::Converged,
            BasinOutcome::Walked => WireOutcome::Walked,
            BasinOutcome::Fell => WireOutcome::Fell,
        };
        Self(p.theta, p.theta_dot, outcome)
    }
}

impl From<WirePoint> for BasinPoint {
    fn from(WirePoint(theta, theta_dot, outcome): WirePoint) -> Self {
        let outcome = match outcome {
            WireOutcome::Converged => BasinOutcome::Converged,
            WireOutcome::Walked => BasinOutcome::Walked,
            WireOutcome::Fell => BasinOutcome::Fell,
        };
        Self {
            theta,
            theta_dot,
            outcome,
        }
    }
}
