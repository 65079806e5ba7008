//! The period-one gait at the walker's model, for the phase portrait and the
//! return map: the fixed point x* = P(x*) of the stride map (Garcia et al.
//! 1998; thesis Section 5.3) and one step sampled from it, closed by its heel
//! strike. Passive: the long-period gait by continuation
//! ([`crate::gait::passive_gait`], NOTES.md "Which gait"); with a policy,
//! Newton ([`crate::gait::find_fixed_point`]) from the state after walking 10
//! steps from x0, as the thesis does: at the thesis tolerances, as the walker
//! on screen, and again at tight ones where that fails (a PF on flat ground
//! jitters by ~10⁻³ rad per stride at the thesis', too rough for Newton; see
//! `lcl bench`). Cached: recomputed only when the model or the policy (form
//! and weights) changes.

use crate::control::{Policy, PolicyForm};
use crate::gait::{FixedPoint, find_fixed_point, passive_gait};
use crate::integrate::Tolerances;
use crate::model::{State, Swm, SwmParams};
use crate::sim::{self, Controller, Passive, Sample, StepOptions, StepOutcome};

/// Sample interval of the cycle's drawn orbit, s.
pub const ORBIT_SAMPLE_DT: f64 = 0.01;
/// Steps walked from x0 under a policy before Newton starts.
const SETTLE_STEPS: usize = 10;
/// Calls between two computations of a cache (1/3 s at 60 frames/s).
pub const REFRESH_CALLS: usize = 20;
/// Calls without a change after which the model and policy count as settled
/// (2 s at 60 frames/s; PoWER in the page changes the policy far more often).
pub const SETTLE_CALLS: usize = 120;

/// The period-one gait and one step of it.
#[derive(Clone, Debug, PartialEq)]
pub struct Cycle {
    /// x*, its step time and eigenvalues (`fixed_point.stable()`: all |λ| < 1).
    pub fixed_point: FixedPoint,
    /// One step from x* every [`ORBIT_SAMPLE_DT`] s, closed by the pre-impact state.
    pub orbit: Vec<Sample>,
    /// The state just before the heel strike; its impact B-18 and leg swap give x* back.
    pub pre_impact: State,
    /// The orbit as (θ, θ̇), rad and rad/s, for drawing.
    pub stance: Vec<[f64; 2]>,
    /// The orbit as (φ, φ̇), rad and rad/s, for drawing.
    pub swing: Vec<[f64; 2]>,
}

impl Cycle {
    /// The period-one gait of `model` under `policy` (passive for `None`),
    /// with the tight-tolerance retry for a policy (see the module doc).
    pub fn compute(model: &Swm, policy: Option<&Policy>) -> Result<Self, String> {
        Self::compute_with(model, policy, true)
    }

    /// As [`Self::compute`]; `retry_tight` false skips the tight retry.
    pub fn compute_with(
        model: &Swm,
        policy: Option<&Policy>,
        retry_tight: bool,
    ) -> Result<Self, String> {
        let (fixed_point, options) = period_one(model, policy, retry_tight)?;
        let controller: &dyn Controller = match policy {
            Some(p) => p,
            None => &Passive,
        };
        let options = StepOptions {
            sample_dt: Some(ORBIT_SAMPLE_DT),
            ..options
        };
        let outcome = sim::step(model, controller, fixed_point.state, &options);
        match outcome.map_err(|e| e.to_string())? {
            StepOutcome::HeelStrike(hs) => {
                let orbit = hs.trajectory.unwrap_or_default();
                let pair = |f: fn(&State) -> [f64; 2]| orbit.iter().map(|s| f(&s.state)).collect();
                Ok(Self {
                    stance: pair(|s| [s.theta, s.theta_dot]),
                    swing: pair(|s| [s.phi, s.phi_dot]),
                    orbit,
                    pre_impact: hs.end,
                    fixed_point,
                })
            }
            StepOutcome::Fall(f) => Err(format!(
                "the step from the fixed point falls ({})",
                f.reason.as_str()
            )),
        }
    }
}

/// The period-one fixed point of `model` under `policy` and the step options
/// it was found with (see the module doc), or why there is none (Newton
/// fails, or the walker falls). `retry_tight`: under a policy, retry at
/// tight tolerances when Newton fails at the thesis'.
pub fn period_one(
    model: &Swm,
    policy: Option<&Policy>,
    retry_tight: bool,
) -> Result<(FixedPoint, StepOptions), String> {
    let thesis = StepOptions::default();
    let Some(policy) = policy else {
        let fp = passive_gait(*model.params(), thesis).map_err(|e| e.to_string())?;
        return Ok((fp, thesis));
    };
    let settle = sim::walk(model, policy, State::THESIS_X0, SETTLE_STEPS, 0.0, &thesis)
        .map_err(|e| e.to_string())?;
    let guess = settle.final_state().unwrap_or(State::THESIS_X0);
    match find_fixed_point(model, policy, guess, &thesis) {
        Ok(fp) => Ok((fp, thesis)),
        Err(e) if !retry_tight => Err(e.to_string()),
        Err(_) => {
            let tight = StepOptions::with_tolerances(Tolerances::TIGHT);
            let fp = find_fixed_point(model, policy, guess, &tight).map_err(|e| e.to_string())?;
            Ok((fp, tight))
        }
    }
}

/// What a cached result was computed for: compared every frame, cheaply.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct CacheKey {
    params: SwmParams,
    /// Form, number of centres and weights of the policy; `None` passive.
    policy: Option<(PolicyForm, usize, Vec<f64>)>,
}

impl CacheKey {
    /// True when `model` and `policy` are what this key was made of.
    fn matches(&self, model: &Swm, policy: Option<&Policy>) -> bool {
        *model.params() == self.params
            && match (&self.policy, policy) {
                (None, None) => true,
                (Some((form, n, w)), Some(p)) => {
                    *form == p.form() && *n == p.basis().len() && w[..] == *p.weights()
                }
                _ => false,
            }
    }

    fn of(model: &Swm, policy: Option<&Policy>) -> Self {
        Self {
            params: *model.params(),
            policy: policy.map(|p| (p.form(), p.basis().len(), p.weights().to_vec())),
        }
    }
}

/// When a cache recomputes: on a change of the model or policy, at most once
/// every [`REFRESH_CALLS`] calls (a slider drag or PoWER, which updates the
/// policy every frame or two, costs a computation a few times a second).
#[derive(Debug, Default)]
pub(super) struct Refresh {
    asked: Option<CacheKey>,
    /// The result belongs to `asked`.
    fresh: bool,
    since_compute: usize,
    unchanged: usize,
    computations: usize,
}

impl Refresh {
    /// Notes a call for `model` and `policy`; `Some(settled)` when a
    /// computation is due, `settled` when they have not changed for
    /// [`SETTLE_CALLS`] calls (or nothing was computed yet).
    pub(super) fn due(&mut self, model: &Swm, policy: Option<&Policy>) -> Option<bool> {
        self.since_compute = self.since_compute.saturating_add(1);
        if self
            .asked
            .as_ref()
            .is_some_and(|k| k.matches(model, policy))
        {
            self.unchanged = self.unchanged.saturating_add(1);
        } else {
            self.asked = Some(CacheKey::of(model, policy));
            self.fresh = false;
            self.unchanged = 0;
        }
        let first = self.computations == 0;
        (!self.fresh && (first || self.since_compute >= REFRESH_CALLS))
            .then_some(first || self.unchanged >= SETTLE_CALLS)
    }

    /// A computation ran; `stored` when its result now belongs to the key.
    pub(super) fn computed(&mut self, stored: bool) {
        self.since_compute = 0;
        self.computations += 1;
        self.fresh = stored;
    }

    /// True when the result belongs to the last model and policy asked for.
    pub(super) fn is_current(&self) -> bool {
        self.fresh
    }

    pub(super) fn computations(&self) -> usize {
        self.computations
    }
}

/// The cycle of the last model and policy asked for.
#[derive(Debug, Default)]
pub struct CycleCache {
    refresh: Refresh,
    result: Option<Result<Cycle, String>>,
}

impl CycleCache {
    /// The period-one cycle of `model` under `policy`; `None` when there is
    /// none (see [`Self::error`]). Recomputed only when they changed, at most
    /// every [`REFRESH_CALLS`] calls; meanwhile the last result is returned
    /// ([`Self::is_current`] tells). The tight retry under a policy (~30 ms)
    /// waits until the policy has not changed for [`SETTLE_CALLS`] calls.
    /// An unstable cycle is returned too: `fixed_point.stable()` tells.
    pub fn get(&mut self, model: &Swm, policy: Option<&Policy>) -> Option<&Cycle> {
        if let Some(settled) = self.refresh.due(model, policy) {
            let result = Cycle::compute_with(model, policy, settled);
            // A quick failure under a changing policy keeps the last cycle.
            let keep = result.is_err() && !settled && policy.is_some() && self.result.is_some();
            if !keep {
                self.result = Some(result);
            }
            self.refresh.computed(!keep);
        }
        self.result.as_ref()?.as_ref().ok()
    }

    /// The last result, without computing anything.
    pub fn last(&self) -> Option<&Cycle> {
        self.result.as_ref()?.as_ref().ok()
    }

    /// Why the last result has no cycle.
    pub fn error(&self) -> Option<&str> {
        self.result.as_ref()?.as_ref().err().map(String::as_str)
    }

    /// True when the result belongs to the last model and policy asked for.
    pub fn is_current(&self) -> bool {
        self.refresh.is_current()
    }

    /// How many times a cycle was computed.
    pub fn computations(&self) -> usize {
        self.refresh.computations()
    }
}
