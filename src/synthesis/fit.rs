//! What a fit of the initial policy depends on besides the target model, and
//! what it reports (Section 2 and 4.2).

use serde::{Deserialize, Serialize};

use crate::control::centers::{BasisSettings, select_centers};
use crate::control::policy::Policy;
use crate::control::rbf::RbfBasis;
use crate::synthesis::least_squares::Weighting;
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

/// Builds the RBF basis from the reference path.
pub fn basis_for(data: &TrainingData, settings: &BasisSettings) -> Result<RbfBasis, String> {
    RbfBasis::new(
        select_centers(&data.reference_path, settings.n_centers),
        settings.scale(),
    )
}
