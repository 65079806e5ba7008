//! One step of the SWM: integrate the stance phase (eq. 14) until a valid heel
//! strike, then apply the impact B-18 and the leg swap. Work and ∫τ² ride along
//! as quadrature components of the integrated state, so they are integrated on
//! the accepted steps to the integrator's order and cut exactly at the event.

use std::cell::Cell;

use crate::integrate::{self, Outcome, Stats};
use crate::model::{State, Swm, dynamics, impact};
use crate::sim::stance::{Stance, Stop, part, stance_rhs};
use crate::sim::{Controller, Fall, FallReason, HeelStrike, SimError, StepOptions, StepOutcome};

/// Integrated state of an actuated step: θ, φ, θ̇, φ̇, then the quadratures W,
/// ∫τ_θ², ∫τ_φ². A passive step integrates only the first four.
const N_ACTUATED: usize = 7;
/// The stance state alone.
const N_PASSIVE: usize = 4;
/// Components under error control.
const N_CONTROLLED: usize = 4;

/// Simulates one step from `start` (time 0 at the step start).
///
/// Input that cannot be simulated (a non-finite start, bad options) is an
/// error; everything else ends in a heel strike or a named fall.
///
/// ```
/// use limit_cycle_lab::prelude::*;
///
/// let out = step(&Swm::reference(), &Passive, State::THESIS_X0, &StepOptions::default())?;
/// let StepOutcome::HeelStrike(hs) = out else { panic!("the passive walker falls") };
/// assert!((hs.step_time - State::THESIS_STEP_TIME).abs() < 5e-3);
/// # Ok::<(), limit_cycle_lab::sim::SimError>(())
/// ```
pub fn step<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    start: State,
    options: &StepOptions,
) -> Result<StepOutcome, SimError> {
    if !start.is_finite() {
        return Err(SimError::NonFiniteState);
    }
    if let Some(dt) = options.sample_dt
        && !(dt.is_finite() && dt > 0.0)
    {
        return Err(SimError::InvalidOptions("sample_dt must be positive"));
    }
    if !(options.max_step_time.is_finite() && options.max_step_time > 0.0) {
        return Err(SimError::InvalidOptions("max_step_time must be positive"));
    }
    let run = |options: &StepOptions| {
        if controller.is_passive() {
            step_with::<N_PASSIVE, C>(model, controller, start, options)
        } else {
            step_with::<N_ACTUATED, C>(model, controller, start, options)
        }
    };
    let first = run(options);
    match (&first, options.retry) {
        (StepOutcome::Fall(f), Some(tolerances))
            if f.reason == FallReason::Integrator && tolerances != options.tolerances =>
        {
            let again = StepOptions {
                tolerances,
                retry: None,
                ..*options
            };
            Ok(retried(run(&again), f.stats))
        }
        _ => Ok(first),
    }
}

/// The outcome of a retried step: marked, with the failed attempt's work added.
fn retried(mut outcome: StepOutcome, failed: Stats) -> StepOutcome {
    let (flag, stats) = match &mut outcome {
        StepOutcome::HeelStrike(h) => (&mut h.retried, &mut h.stats),
        StepOutcome::Fall(f) => (&mut f.retried, &mut f.stats),
    };
    *flag = true;
    stats.rhs_evals += failed.rhs_evals;
    stats.accepted += failed.accepted;
    stats.rejected += failed.rejected;
    outcome
}

/// [`step`] on the validated input, integrating N components.
fn step_with<const N: usize, C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    start: State,
    options: &StepOptions,
) -> StepOutcome {
    let last_trig = Cell::new(dynamics::Trig::of(f64::NAN, f64::NAN));
    let mut y0 = [0.0; N];
    y0[..4].copy_from_slice(&start.to_array());
    let mut stance = Stance::new(model, controller, &last_trig, options, y0);
    let mut stats = Stats::default();
    let result = integrate::integrate(
        stance_rhs::<N, C>(model, controller, &last_trig),
        0.0,
        y0,
        options.max_step_time,
        &options.tolerances,
        N_CONTROLLED,
        &mut stats,
        |d| stance.observe(d),
    );
    let end = match result {
        Ok(Outcome::Stopped(Stop::HeelStrike { t, x })) => {
            let before = State::from_array([x[0], x[1], x[2], x[3]]);
            match impact::heel_strike(model, before) {
                Some(imp) => {
                    return StepOutcome::HeelStrike(HeelStrike {
                        start,
                        end: before,
                        next: imp.next,
                        step_time: t,
                        energy_start: stance.energy_start(),
                        energy_max: stance.range.max,
                        energy_min: stance.range.min,
                        impact_loss: imp.loss(),
                        work: part(&x, 4),
                        torque_sq_integral: [part(&x, 5), part(&x, 6)],
                        trajectory: stance.trajectory,
                        stats,
                        retried: false,
                    });
                }
                // A singular impact system B-18: the integrator's kind of breakdown.
                None => (FallReason::Integrator, t, x),
            }
        }
        Ok(Outcome::Stopped(Stop::Fall { reason, t, x })) => (reason, t, x),
        Ok(Outcome::ReachedEnd(y)) => (FallReason::Timeout, options.max_step_time, y),
        // The last accepted state (the start state if none was accepted).
        Err(_) => (FallReason::Integrator, stance.last.0, stance.last.1),
    };
    let (reason, time, y) = end;
    StepOutcome::Fall(Fall {
        reason,
        start,
        state: State::from_array([y[0], y[1], y[2], y[3]]),
        time,
        energy_start: stance.energy_start(),
        energy_max: stance.range.max,
        work: part(&y, 4),
        trajectory: stance.trajectory,
        stats,
        retried: false,
    })
}
