//! The thesis' benchmarking criteria (Section 5.3, Table 1) for one policy on one
//! model: does it walk, the energy bound (max E over step 1), the PF budget, the
//! actuator work per step (eq. 18), and the max velocity disturbance.

use serde::Serialize;

use crate::control::Policy;
use crate::gait::robustness;
use crate::model::{State, Swm};
use crate::sim::{Controller, Passive, StepOptions, walk};

/// One row of Table 1, measured.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Criteria {
    /// Completes `steps` steps from x0.
    pub walks: bool,
    /// max E over step 1, J (the thesis' "energy bound").
    pub energy_bound: Option<f64>,
    /// max ψ − min ψ for a PF policy, J.
    pub pf_budget: Option<f64>,
    /// Actuator work ∫τ·dq over step 1, J.
    pub work: Option<f64>,
    /// Most negative disturbance on the 0.01 grid that still walks.
    pub max_velocity_disturbance: Option<f64>,
}

/// Measures the criteria of `policy` (or the passive walker) on `model` from x0, at `options`.
pub fn criteria(
    model: &Swm,
    policy: Option<&Policy>,
    steps: usize,
    options: &StepOptions,
) -> Criteria {
    let passive = Passive;
    let controller: &dyn Controller = match policy {
        Some(p) => p,
        None => &passive,
    };
    let start = State::THESIS_X0;
    let w = walk(model, controller, start, steps, 0.0, options).ok();
    let walks = w.as_ref().is_some_and(|w| w.walked());
    let first = w.as_ref().and_then(|w| w.steps.first());
    let q0 = [start.theta, start.phi];
    Criteria {
        walks,
        energy_bound: walks.then(|| first.map(|s| s.energy_max)).flatten(),
        pf_budget: policy
            .and_then(|p| crate::control::pf_budget::pf_budget(p, q0, 40))
            .map(|b| b.0),
        work: walks.then(|| first.map(|s| s.work)).flatten(),
        max_velocity_disturbance: if walks {
            robustness(model, controller, start, steps, options)
                .ok()
                .map(|r| r.negative)
        } else {
            None
        },
    }
}
