//! What a fit of the initial policy depends on besides the target model, and
//! what it reports (Section 2 and 4.2).

use serde::{Deserialize, Serialize};

use crate::control::PolicyError;
use crate::control::centers::{BasisSettings, select_centers};
use crate::control::policy::Policy;
use crate::control::rbf::{BasisError, RbfBasis};
use crate::model::ModelError;
use crate::synthesis::least_squares::{LeastSquaresError, Weighting};
use crate::synthesis::training_data::TrainingData;

/// Everything the fit depends on besides the target model.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FitSettings {
    /// Centres and support.
    pub basis: BasisSettings,
    /// `None`: unit weights, as the listing runs (`par.weightings = 0`).
    pub weighting: Option<Weighting>,
}

/// A fitted policy and how well it fits.
#[derive(Clone, Debug)]
pub struct FitReport {
    /// The policy.
    pub policy: Policy,
    /// Training samples used.
    pub n_samples: usize,
    /// RMS of τ_fit − τ₀ over the samples, N·m, [ankle, hip].
    pub rms_error: [f64; 2],
}

/// Why a fit failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FitError {
    /// The target model is out of range.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The training data has no samples.
    #[error("no training samples: no scanned run converged")]
    NoSamples,
    /// The data given to a step of the fit is not the data it started on.
    #[error("the fit started on {started} samples, not {got}")]
    DataChanged {
        /// Samples at the start.
        started: usize,
        /// Samples now.
        got: usize,
    },
    /// The centres and support make no basis.
    #[error(transparent)]
    Basis(#[from] BasisError),
    /// The least-squares solve failed.
    #[error(transparent)]
    LeastSquares(#[from] LeastSquaresError),
    /// The solved weights make no policy.
    #[error(transparent)]
    Policy(#[from] PolicyError),
}

/// Builds the RBF basis from the reference path.
pub fn basis_for(data: &TrainingData, settings: &BasisSettings) -> Result<RbfBasis, BasisError> {
    RbfBasis::new(
        select_centers(&data.reference_path, settings.n_centers),
        settings.scale(),
    )
}
