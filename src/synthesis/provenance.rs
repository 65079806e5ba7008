//! Where a fitted policy came from: the provenance map written into policy
//! and learning-curve files (the CLI and the app write the same one).

use serde_json::{Map, Value, json};

use crate::model::Case;
use crate::synthesis::{FitSettings, TrainingData};

/// Case, tolerance, training data, RBF convention and fit method of a policy
/// fitted by [`crate::synthesis::fit_policy`] (thesis Section 4).
pub fn fit_provenance(
    case: Case,
    settings: &FitSettings,
    data: &TrainingData,
) -> Map<String, Value> {
    let mut m = Map::new();
    m.insert("case".into(), json!(case.as_str()));
    m.insert("tolerance".into(), json!("thesis"));
    m.insert(
        "training".into(),
        json!(format!(
            "basin scan of {} initial conditions on the reference model (γ = 0.004, m_f = 0.001), {} converged, sampled every 0.01 s; torques by inverse dynamics on the case's model",
            data.points.len(),
            data.n_converged()
        )),
    );
    m.insert(
        "rbf".into(),
        json!({"function": "wendland-c2", "normalized": true, "support_radius_rad": settings.basis.support_radius, "n_centers": settings.basis.n_centers, "grid": [0.05, 0.1]}),
    );
    m.insert(
        "fit".into(),
        json!({"method": "recursive least squares", "lambda": 0.1, "weighting": settings.weighting}),
    );
    m
}
