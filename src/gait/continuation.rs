//! Continuation of the passive long-period gait (Garcia et al. 1998) in foot
//! mass and slope. Newton starts from the converged state of a passive walk on
//! the reference slope γ = 0.004 from x0; other slopes are reached in steps of at
//! most 0.001 rad from the nearest solved slope, so Newton never jumps to the
//! unstable short-period branch (docs/conventions.md "Which gait").

use crate::gait::GaitError;
use crate::gait::fixed_point::FixedPoint;
use crate::gait::search::find_fixed_point;
use crate::math;
use crate::model::{State, Swm, SwmParams};
use crate::sim::WalkSpec;
use crate::sim::{Passive, StepOptions, walk};

/// Slope where continuation starts, rad.
pub const BASE_SLOPE: f64 = 0.004;
/// Foot mass where continuation starts, kg.
pub const BASE_FOOT_MASS: f64 = 0.001;
/// Largest slope increment between solved gaits, rad.
pub const MAX_SLOPE_STEP: f64 = 0.001;
/// Largest foot-mass ratio between solved gaits.
const MAX_MASS_RATIO: f64 = 1.25;
/// Smallest foot-mass ratio a failed continuation step is halved to.
const MIN_MASS_RATIO: f64 = 1.0 + 1e-4;
/// Largest change of the gait's (θ, θ̇, φ̇) over one foot-mass step (rad,
/// rad/s); a larger one is Newton jumping to another branch (the
/// short-period gait), and the step is halved. One step of the long-period
/// branch moves it by about 0.015 at most (measured up to 1 kg).
const MAX_BRANCH_JUMP: f64 = 0.05;
/// Passive steps from x0 before Newton starts.
const SETTLE_STEPS: usize = 60;

/// Solved passive gaits at one foot mass, keyed by slope.
#[derive(Clone, Debug)]
pub struct GaitTracker {
    params: SwmParams,
    options: StepOptions,
    solved: Vec<(f64, FixedPoint)>,
}

impl GaitTracker {
    /// Solves the gait at γ = 0.004 for `params.foot_mass` (other parameters as given; the slope is ignored).
    pub fn new(params: SwmParams, options: StepOptions) -> Result<Self, GaitError> {
        let base = SwmParams {
            slope: BASE_SLOPE,
            foot_mass: BASE_FOOT_MASS,
            ..params
        };
        // The target's parameters (slope aside) are checked before any work.
        SwmParams {
            slope: BASE_SLOPE,
            ..params
        }
        .validate()?;
        let model = Swm::new(base)?;
        let settle = walk(
            &model,
            &Passive,
            WalkSpec::new(State::THESIS_X0, SETTLE_STEPS),
            &options,
        )?;
        if let Some(f) = settle.fall {
            return Err(GaitError::Falls {
                slope: BASE_SLOPE,
                reason: f.reason.as_str(),
            });
        }
        let guess = settle.final_state().unwrap_or(State::THESIS_X0);
        let fp = find_fixed_point(&model, &Passive, guess, &options)?;
        let fp = continue_in_foot_mass(base, fp, params.foot_mass, &options)?;
        Ok(Self {
            params: SwmParams {
                slope: BASE_SLOPE,
                ..params
            },
            options,
            solved: vec![(BASE_SLOPE, fp)],
        })
    }

    /// The model parameters (foot mass etc.) this tracker follows.
    pub fn params(&self) -> &SwmParams {
        &self.params
    }

    /// The long-period gait at `slope`, continued from the nearest solved slope.
    pub fn solve(&mut self, slope: f64) -> Result<FixedPoint, GaitError> {
        let model = Swm::new(SwmParams {
            slope,
            ..self.params
        })?;
        // `new` solved the base slope, so there is always a nearest solved gait.
        let Some((from_slope, from)) = self
            .solved
            .iter()
            .min_by(|a, b| (a.0 - slope).abs().total_cmp(&(b.0 - slope).abs()))
            .map(|(s, fp)| (*s, fp.clone()))
        else {
            return find_fixed_point(&model, &Passive, State::THESIS_X0, &self.options);
        };
        let span = slope - from_slope;
        let n = ((span.abs() / MAX_SLOPE_STEP) - 1e-9).ceil().max(0.0) as usize;
        let mut fp = from;
        for i in 1..=n {
            let s = from_slope + span * (i as f64 / n as f64);
            let m = if i == n {
                model
            } else {
                Swm::new(SwmParams {
                    slope: s,
                    ..self.params
                })?
            };
            fp = find_fixed_point(&m, &Passive, fp.state, &self.options)?;
            self.solved.push((s, fp.clone()));
        }
        if n == 0 {
            fp = find_fixed_point(&model, &Passive, fp.state, &self.options)?;
        }
        Ok(fp)
    }
}

/// The gait at `target` kg from `fp`, the gait of `base`, in log steps of
/// foot mass of at most [`MAX_MASS_RATIO`]; a step that fails is halved (in
/// log mass) down to [`MIN_MASS_RATIO`] before the continuation gives up.
fn continue_in_foot_mass(
    base: SwmParams,
    mut fp: FixedPoint,
    target: f64,
    options: &StepOptions,
) -> Result<FixedPoint, GaitError> {
    let span = math::ln(target / base.foot_mass);
    let n = ((span.abs() / math::ln(MAX_MASS_RATIO)) - 1e-9)
        .ceil()
        .max(0.0) as usize;
    if n == 0 {
        return Ok(fp);
    }
    // Step i of n in log mass; a failed step doubles n (halves the step).
    let (mut i, mut n) = (0_usize, n);
    while i < n {
        let foot_mass =
            base.foot_mass * math::powf(target / base.foot_mass, (i + 1) as f64 / n as f64);
        let model = Swm::new(SwmParams { foot_mass, ..base })?;
        let solved = find_fixed_point(&model, &Passive, fp.state, options).and_then(|s| {
            let jump = branch_jump(&fp, &s);
            if jump > MAX_BRANCH_JUMP {
                Err(GaitError::BranchJump { foot_mass, jump })
            } else {
                Ok(s)
            }
        });
        match solved {
            Ok(solved) => (fp, i) = (solved, i + 1),
            Err(e) if span.abs() / n as f64 <= math::ln(MIN_MASS_RATIO) => return Err(e),
            Err(_) => (i, n) = (2 * i, 2 * n),
        }
    }
    Ok(fp)
}

/// ‖x_b − x_a‖∞ over the free coordinates (θ, θ̇, φ̇) of two gaits.
fn branch_jump(a: &FixedPoint, b: &FixedPoint) -> f64 {
    let (x, y) = (a.state, b.state);
    [
        x.theta - y.theta,
        x.theta_dot - y.theta_dot,
        x.phi_dot - y.phi_dot,
    ]
    .iter()
    .fold(0.0, |m, d| m.max(d.abs()))
}

/// The passive long-period gait for `params` (slope and foot mass), by continuation.
///
/// ```
/// use limit_cycle_lab::prelude::*;
///
/// let gait = passive_gait(SwmParams::default(), StepOptions::default())?;
/// assert!(gait.stable());
/// // Garcia's long-period gait at γ = 0.004 rad: a step of about 1.2 s.
/// assert!((gait.step_time - 1.2).abs() < 0.05, "{} s", gait.step_time);
/// # Ok::<(), limit_cycle_lab::gait::GaitError>(())
/// ```
pub fn passive_gait(params: SwmParams, options: StepOptions) -> Result<FixedPoint, GaitError> {
    let mut tracker = GaitTracker::new(params, options)?;
    tracker.solve(params.slope)
}
