//! The thesis' benchmarking criteria (Section 5.3, Table 1) for one controller
//! on one model. Table 1's "walks" means reaching a limit cycle, and its energy
//! bound and work are read on that cycle ([`LimitCycle`]); beside them, the
//! figures from x0: whether the walker completes the steps, the energy bound
//! and work of step 1, and the max velocity disturbance. Plus the PF budget.

use crate::sim::WalkSpec;
use serde::Serialize;

use crate::benchmark::limit_cycle::{LimitCycle, limit_cycle};
use crate::control::Policy;
use crate::gait::robustness;
use crate::model::{State, Swm};
use crate::sim::{Controller, Passive, StepOptions, walk};

/// One row of Table 1, measured.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Criteria {
    /// Completes `steps` steps from x0 (10 in Table 1: "walks 10 steps").
    pub walks: bool,
    /// max E over step 1 from x0, J.
    pub energy_bound: Option<f64>,
    /// max ψ − min ψ for a PF policy, J.
    pub pf_budget: Option<f64>,
    /// Actuator work ∫τ·dq over step 1 from x0, J.
    pub work: Option<f64>,
    /// Most negative disturbance of θ̇ on the 0.01 grid that still walks.
    pub max_velocity_disturbance: Option<f64>,
    /// A stable period-one cycle is reached from the state after the walk
    /// from x0 (Table 1's "walks"): `lc.is_some()`.
    pub limit_cycle: bool,
    /// That cycle, with the energy bound and the work of one step on it.
    pub lc: Option<LimitCycle>,
    /// Steps retried after an integrator breakdown in the walk from x0 and
    /// the disturbed walks ([`StepOptions::retry`]; 0 when off).
    pub retries: usize,
}

/// Measures the criteria of `policy` (or the passive walker) on `model` from
/// x0, walking `steps` steps at `options` (Table 1: 10 steps,
/// [`StepOptions::thesis_with_retry`]); the cycle is searched in tight mode.
pub fn criteria(
    model: &Swm,
    policy: Option<&Policy>,
    steps: usize,
    options: &StepOptions,
) -> Criteria {
    let q0 = [State::THESIS_X0.theta, State::THESIS_X0.phi];
    let budget = policy
        .and_then(|p| crate::control::pf_budget::pf_budget(p, q0, 40))
        .map(|b| b.0);
    match policy {
        Some(p) => criteria_of(model, p, budget, steps, options),
        None => criteria_of(model, &Passive, budget, steps, options),
    }
}

/// [`criteria`] of any controller (virtual gravity, say), with its PF budget if any.
pub fn criteria_of<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    pf_budget: Option<f64>,
    steps: usize,
    options: &StepOptions,
) -> Criteria {
    let start = State::THESIS_X0;
    let w = walk(model, controller, WalkSpec::new(start, steps), options).ok();
    let walks = w.as_ref().is_some_and(|w| w.walked());
    let first = w.as_ref().and_then(|w| w.steps.first()).filter(|_| walks);
    let robust = walks
        .then(|| robustness(model, controller, start, steps, options).ok())
        .flatten();
    let reached = w.as_ref().filter(|_| walks).and_then(|w| w.final_state());
    let lc = reached
        .and_then(|x| limit_cycle(model, controller, x, options).ok())
        .flatten();
    Criteria {
        walks,
        energy_bound: first.map(|s| s.energy_max),
        pf_budget,
        work: first.map(|s| s.work),
        max_velocity_disturbance: robust.map(|r| r.negative),
        limit_cycle: lc.is_some(),
        lc,
        retries: w.as_ref().map_or(0, |w| w.retries()) + robust.map_or(0, |r| r.retries),
    }
}
