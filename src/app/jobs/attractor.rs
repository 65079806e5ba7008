//! Where the walker settles at the current model: θ at the last heel strikes
//! after a transient, and the period of that sequence (period doubling,
//! Garcia et al. 1998; our RESULTS.md: the first doubling at γ ≈ 0.01494 for
//! m_f = 0.001). At the thesis tolerances, as the walker on screen (under a
//! policy checked at tight ones, see [`Attractor::compute_with`]). The passive
//! walk starts as the bifurcation diagram's ([`super::GaitJob`]): from the
//! long-period fixed point with θ̇ × (1 − 10⁻³) (x0 falls beyond γ ≈ 0.01),
//! or from x0 when there is none; under a policy from x0, as the thesis'
//! episodes. Cached and throttled like the cycle.

use super::cycle::{Refresh, period_one};
use super::gait_job::{BIFURCATION_RECORDED, BIFURCATION_TRANSIENT};
use crate::control::Policy;
use crate::integrate::Tolerances;
use crate::model::{State, Swm};
use crate::sim::{self, Controller, Passive, StepOptions};

/// The periods looked for, smallest first.
pub const PERIODS: [usize; 4] = [1, 2, 4, 8];
/// θ repeats with period p when every |θ_k − θ_{k+p}| ≤ this, rad. The
/// settled thesis-tolerance map repeats to ~10⁻¹³ rad; at γ = 0.0145, close
/// to the first doubling (|λ| = 0.90), 100 strides leave ~10⁻⁷ rad of
/// oscillation; the period-two split at γ = 0.016 is ~10⁻² rad.
pub const PERIOD_TOLERANCE: f64 = 1e-6;
/// When no period shows after [`BIFURCATION_TRANSIENT`] strides (slow
/// convergence next to a bifurcation), the walk goes on in rounds of as many
/// strides until at least this many came before the recorded ones.
pub const MAX_TRANSIENT: usize = 4 * BIFURCATION_TRANSIENT;
/// Relative θ̇ change of the start, as the bifurcation diagram.
const START_PERTURBATION: f64 = 1e-3;

/// The attractor at one model and policy.
#[derive(Clone, Debug, PartialEq)]
pub struct Attractor {
    /// θ at the last [`BIFURCATION_RECORDED`] heel strikes (start states of
    /// the next stride), rad, in order.
    pub thetas: Vec<f64>,
    /// The smallest p of [`PERIODS`] with which `thetas` repeat within
    /// [`PERIOD_TOLERANCE`]; `None` when chaotic, not settled, or fallen.
    pub period: Option<usize>,
    /// Why the walker fell before the end, if it did.
    pub fall: Option<&'static str>,
    /// Strides walked before the recorded ones.
    pub transient: usize,
    /// Where the walk started.
    pub start: State,
    /// Walked at tight tolerances (see [`Attractor::compute_with`]), else the thesis'.
    pub tight: bool,
}

impl Attractor {
    /// Walks `model` under `policy` and records its heel strikes, with the
    /// tight-tolerance check under a policy (see [`Self::compute_with`]).
    pub fn compute(model: &Swm, policy: Option<&Policy>) -> Result<Self, String> {
        Self::compute_with(model, policy, true)
    }

    /// As [`Self::compute`]. Under a policy the thesis-tolerance walk is
    /// trusted when it settles to period one; otherwise a walk at tight
    /// tolerances decides (a PF's heel strikes can carry ~10⁻³ rad of
    /// integrator jitter at the thesis', which even looks periodic: period 4
    /// for the slope-modified PF). Without `allow_tight` that case is an error.
    pub fn compute_with(
        model: &Swm,
        policy: Option<&Policy>,
        allow_tight: bool,
    ) -> Result<Self, String> {
        let Some(policy) = policy else {
            let start = match period_one(model, None, false) {
                Ok((fp, _)) => State {
                    theta_dot: fp.state.theta_dot * (1.0 - START_PERTURBATION),
                    ..fp.state
                },
                Err(_) => State::THESIS_X0,
            };
            return walk_until_settled(model, &Passive, start, StepOptions::default());
        };
        let quick = walk_until_settled(model, policy, State::THESIS_X0, StepOptions::default())?;
        if quick.period == Some(1) || quick.fall.is_some() {
            return Ok(quick);
        }
        if !allow_tight {
            return Err("not settled at the thesis tolerances: the tight check is due".to_owned());
        }
        let tight = StepOptions::with_tolerances(Tolerances::TIGHT);
        walk_until_settled(model, policy, State::THESIS_X0, tight)
    }
}

/// Walks from `start` in rounds of [`BIFURCATION_TRANSIENT`] +
/// [`BIFURCATION_RECORDED`] strides until the recorded θ show a period, the
/// walker falls, or [`MAX_TRANSIENT`] strides came before the record.
fn walk_until_settled<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    start: State,
    options: StepOptions,
) -> Result<Attractor, String> {
    let mut attractor = Attractor {
        thetas: Vec::new(),
        period: None,
        fall: None,
        transient: 0,
        start,
        tight: options.tolerances == Tolerances::TIGHT,
    };
    let (mut from, mut walked) = (start, 0);
    loop {
        let steps = BIFURCATION_TRANSIENT + BIFURCATION_RECORDED;
        let w =
            sim::walk(model, controller, from, steps, 0.0, &options).map_err(|e| e.to_string())?;
        walked += w.steps.len();
        let tail = w.steps.len().saturating_sub(BIFURCATION_RECORDED);
        attractor.thetas = w.steps[tail..].iter().map(|s| s.next.theta).collect();
        attractor.transient = walked - attractor.thetas.len();
        attractor.fall = w.fall.as_ref().map(|f| f.reason.as_str());
        if attractor.fall.is_none() {
            attractor.period = period_of(&attractor.thetas, PERIOD_TOLERANCE);
        }
        let settled = attractor.period.is_some() || attractor.fall.is_some();
        match w.final_state() {
            Some(next) if !settled && attractor.transient < MAX_TRANSIENT => from = next,
            _ => return Ok(attractor),
        }
    }
}

/// The smallest p of [`PERIODS`] such that `thetas` repeat with period p
/// within `tolerance` (rad), over at least two full periods.
pub fn period_of(thetas: &[f64], tolerance: f64) -> Option<usize> {
    PERIODS.into_iter().find(|&p| {
        thetas.len() >= 2 * p
            && thetas
                .windows(p + 1)
                .all(|w| (w[0] - w[p]).abs() <= tolerance)
    })
}

/// The attractor of the last model and policy asked for.
#[derive(Debug, Default)]
pub struct AttractorCache {
    refresh: Refresh,
    result: Option<Result<Attractor, String>>,
}

impl AttractorCache {
    /// The attractor of `model` under `policy`, recomputed only when they
    /// changed, at most every [`super::REFRESH_CALLS`] calls (meanwhile the
    /// last result; [`Self::is_current`] tells); the tight check under a
    /// policy waits until the policy has not changed for
    /// [`super::SETTLE_CALLS`] calls.
    /// `None` only when the walk cannot be simulated ([`Self::error`]); a
    /// fall is an attractor with `fall` set and no period.
    pub fn get(&mut self, model: &Swm, policy: Option<&Policy>) -> Option<&Attractor> {
        if let Some(settled) = self.refresh.due(model, policy) {
            let result = Attractor::compute_with(model, policy, settled);
            // The tight check waits until the policy rests: the last result meanwhile.
            let keep = result.is_err() && !settled && policy.is_some() && self.result.is_some();
            if !keep {
                self.result = Some(result);
            }
            self.refresh.computed(!keep);
        }
        self.result.as_ref()?.as_ref().ok()
    }

    /// The last result, without computing anything.
    pub fn last(&self) -> Option<&Attractor> {
        self.result.as_ref()?.as_ref().ok()
    }

    /// Why the last result has no attractor.
    pub fn error(&self) -> Option<&str> {
        self.result.as_ref()?.as_ref().err().map(String::as_str)
    }

    /// True when the result belongs to the last model and policy asked for.
    pub fn is_current(&self) -> bool {
        self.refresh.is_current()
    }

    /// How many times an attractor was computed.
    pub fn computations(&self) -> usize {
        self.refresh.computations()
    }
}
