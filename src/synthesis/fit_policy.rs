//! The initial-policy fit of Section 4.2 in one call: [`PolicyFit`] run to the end.

use crate::control::policy::PolicyForm;
use crate::model::SwmParams;
use crate::synthesis::fit::{FitError, FitReport, FitSettings};
use crate::synthesis::sliced_fit::PolicyFit;
use crate::synthesis::training_data::TrainingData;

/// Fits `param` so that `target` follows the reference trajectories: a
/// [`PolicyFit`] run to the end in one call.
///
/// ```
/// use limit_cycle_lab::prelude::*;
/// use limit_cycle_lab::synthesis::training::ScanGrid;
///
/// // A 3 × 3 corner of Section 4.2's basin scan, around x0 (the full one is
/// // `TrainingData::generate()`), then the slope-modified case's PF policy.
/// let grid = ScanGrid { theta: [0.14, 0.16, 0.01], theta_dot: [-0.52, -0.48, 0.02], ..ScanGrid::default() };
/// let data = TrainingData::generate_with(grid)?;
/// assert!(data.n_converged() > 0);
/// let flat = Case::SlopeModified.params().ok_or("a thesis case")?;
/// let fit = fit_policy(&data, &flat, PolicyForm::Pf, &FitSettings::default())?;
/// assert_eq!(fit.policy.weights().len(), 50);
/// // On flat ground, where the passive walker runs down, it walks on.
/// let w = walk(&Swm::new(flat)?, &fit.policy, WalkSpec::new(State::THESIS_X0, 10), &StepOptions::default())?;
/// assert!(w.walked(), "{:?}", w.fall.map(|f| f.reason));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn fit_policy(
    data: &TrainingData,
    target: &SwmParams,
    param: PolicyForm,
    settings: &FitSettings,
) -> Result<FitReport, FitError> {
    let mut fit = PolicyFit::new(data, target, param, settings)?;
    loop {
        if let Some(result) = fit.advance(data, usize::MAX) {
            return result;
        }
    }
}
