//! The period-one gait at the walker's model, for the phase portrait and the
//! return map: the fixed point x* = P(x*) of the stride map (Garcia et al.
//! 1998; thesis Section 5.3, found by [`super::PeriodOneSearch`]) and one
//! step sampled from it, closed by its heel strike. Cached: recomputed only
//! when the model or the policy (form and weights) changes, a few strides
//! per frame within the frame's budget.

use super::control::ControlRef;
use super::period_one::{PeriodOneSearch, period_one};
use super::refresh::{CacheKey, Refresh};
use super::work_budget::WorkBudget;
use crate::gait::FixedPoint;
use crate::model::{State, Swm};
use crate::sim::{self, Sample, StepOptions, StepOutcome};

/// Sample interval of the cycle's drawn orbit, s.
pub const ORBIT_SAMPLE_DT: f64 = 0.01;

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
    pub fn compute<'a>(model: &Swm, policy: impl Into<ControlRef<'a>>) -> Result<Self, String> {
        Self::compute_with(model, policy, true)
    }

    /// As [`Self::compute`]; `retry_tight` false skips the tight retry.
    pub fn compute_with<'a>(
        model: &Swm,
        policy: impl Into<ControlRef<'a>>,
        retry_tight: bool,
    ) -> Result<Self, String> {
        let policy = policy.into();
        let (fixed_point, options) = period_one(model, policy, retry_tight)?;
        Self::from_fixed_point(model, policy, fixed_point, options)
    }

    /// The cycle through `fixed_point`, found with `options`: its step sampled.
    pub fn from_fixed_point(
        model: &Swm,
        control: ControlRef<'_>,
        fixed_point: FixedPoint,
        options: StepOptions,
    ) -> Result<Self, String> {
        let controller = control.controller();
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

/// The cycle of the last model and policy asked for.
#[derive(Debug, Default)]
pub struct CycleCache {
    refresh: Refresh,
    result: Option<Result<Cycle, String>>,
    /// The computation under way, for the key it was started for.
    work: Option<(CacheKey, bool, PeriodOneSearch)>,
}

impl CycleCache {
    /// The period-one cycle of `model` under `policy`; `None` when there is
    /// none (see [`Self::error`]). Recomputed only when they changed, at most
    /// every [`REFRESH_CALLS`] calls; meanwhile the last result is returned
    /// ([`Self::is_current`] tells). The tight retry under a policy (~30 ms)
    /// waits until the policy has not changed for [`SETTLE_CALLS`] calls.
    /// An unstable cycle is returned too: `fixed_point.stable()` tells.
    pub fn get<'a>(&mut self, model: &Swm, policy: impl Into<ControlRef<'a>>) -> Option<&Cycle> {
        self.get_within(model, policy, &WorkBudget::UNLIMITED)
    }

    /// As [`Self::get`], computing only until `budget` runs out (at least
    /// one stride): a computation goes on over later calls, for the model
    /// and policy it started with, and its result then counts as current
    /// only if they have not changed since.
    pub fn get_within<'a>(
        &mut self,
        model: &Swm,
        policy: impl Into<ControlRef<'a>>,
        budget: &WorkBudget,
    ) -> Option<&Cycle> {
        let policy = policy.into();
        let due = self.refresh.due(model, policy);
        if let (None, Some(settled)) = (&self.work, due) {
            let search = PeriodOneSearch::new(model, policy, settled);
            self.work = Some((CacheKey::of(model, policy), settled, search));
        }
        if let Some((key, settled, search)) = &mut self.work
            && let Some(found) = search.run(budget)
        {
            let result = found.and_then(|(fp, options)| {
                Cycle::from_fixed_point(search.model(), search.control(), fp, options)
            });
            // A quick failure under a changing policy keeps the last cycle.
            let keep = result.is_err() && !*settled && !search.control().is_passive();
            let keep = keep && self.result.is_some();
            let current = self.refresh.is_asked(key);
            if !keep {
                self.result = Some(result);
            }
            self.refresh.computed(!keep && current);
            self.work = None;
        }
        self.result.as_ref()?.as_ref().ok()
    }

    /// True while a computation is under way.
    pub fn is_working(&self) -> bool {
        self.work.is_some()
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
