//! The period-one gait at the walker's model, for the phase portrait and the
//! return map: the fixed point x* = P(x*) of the stride map (Garcia et al.
//! 1998; thesis Section 5.3, found by [`super::PeriodOneSearch`]) and one
//! step sampled from it, closed by its heel strike. Cached: recomputed only
//! when the model or the policy (form and weights) changes, a few strides
//! per frame within the frame's budget.

use super::control::ControlRef;
use super::period_one::{PeriodOneSearch, period_one};
use super::sliced_cache::{CacheJob, SlicedCache};
use crate::gait::FixedPoint;
use crate::job::{Budget, Job, Progress};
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
    /// at tight tolerances under a controller (see [`super::PeriodOneSearch`]).
    pub fn compute<'a>(model: &Swm, policy: impl Into<ControlRef<'a>>) -> Result<Self, String> {
        Self::compute_with(model, policy, true)
    }

    /// As [`Self::compute`]; under a controller, `settled` false gives no
    /// cycle ([`super::period_one::UNSETTLED`]).
    pub fn compute_with<'a>(
        model: &Swm,
        policy: impl Into<ControlRef<'a>>,
        settled: bool,
    ) -> Result<Self, String> {
        let policy = policy.into();
        let (fixed_point, options) = period_one(model, policy, settled)?;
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

/// The period-one search, ending in the sampled cycle.
#[derive(Debug)]
pub struct CycleJob(PeriodOneSearch);

impl Job for CycleJob {
    type Input<'a> = ();
    type Output = Result<Cycle, String>;

    /// The search's strides until `budget` runs out, then the step from x*.
    fn step(&mut self, (): (), budget: &Budget) -> Progress<Self::Output> {
        let Progress::Done(found) = self.0.step((), budget) else {
            return Progress::Working;
        };
        let (model, control) = (self.0.model(), self.0.control());
        Progress::Done(
            found.and_then(|(fp, options)| Cycle::from_fixed_point(model, control, fp, options)),
        )
    }
}

impl CacheJob for CycleJob {
    type Value = Cycle;

    fn start(model: &Swm, control: ControlRef<'_>, settled: bool) -> Self {
        Self(PeriodOneSearch::new(model, control, settled))
    }

    fn control(&self) -> ControlRef<'_> {
        self.0.control()
    }
}

/// The cycle of the last model and controller asked for (an unstable cycle
/// too: `fixed_point.stable()` tells); the tight retry under a policy
/// (~30 ms) waits until the policy has settled.
pub type CycleCache = SlicedCache<CycleJob>;
