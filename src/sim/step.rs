//! One step of the SWM: integrate the stance phase (eq. 14) until a valid heel
//! strike, then apply the impact B-18 and the leg swap. Work and ∫τ² ride along
//! as quadrature components of the integrated state, so they are integrated on
//! the accepted steps to the integrator's order and cut exactly at the event.

use std::cell::Cell;
use std::ops::ControlFlow;

use crate::integrate::{self, DenseStep, Outcome, Stats, Tolerances, events};
use crate::model::{State, Swm, dynamics, energy, impact};
use crate::sim::Controller;
use crate::sim::energy_range::EnergyRange;
use crate::sim::{Fall, FallReason, HeelStrike, Sample, SimError, StepOutcome};

/// Integrated state of an actuated step: θ, φ, θ̇, φ̇, then the quadratures W,
/// ∫τ_θ², ∫τ_φ². A passive step integrates only the first four.
const N_ACTUATED: usize = 7;
/// The stance state alone.
const N_PASSIVE: usize = 4;
/// Components under error control.
const N_CONTROLLED: usize = 4;

/// Settings of one step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepOptions {
    /// Integrator tolerances.
    pub tolerances: Tolerances,
    /// A step without heel strike for this long is a fall (`par.dt_I` = 1.6 s).
    pub max_step_time: f64,
    /// Sample the trajectory every this many seconds (for drawing); `None` = no samples.
    pub sample_dt: Option<f64>,
    /// Track E over the step (`energy_start`, `energy_max`, `energy_min`); off,
    /// those are NaN, which saves PoWER's episodes two torque evaluations and
    /// the energy terms of every accepted integrator step.
    pub track_energy: bool,
}

impl Default for StepOptions {
    /// Thesis tolerances, 1.6 s limit, no samples, energy tracked.
    fn default() -> Self {
        Self {
            tolerances: Tolerances::THESIS,
            max_step_time: 1.6,
            sample_dt: None,
            track_energy: true,
        }
    }
}

impl StepOptions {
    /// Default options with the given tolerances.
    pub fn with_tolerances(tolerances: Tolerances) -> Self {
        Self {
            tolerances,
            ..Self::default()
        }
    }
}

/// Component `i` of an integrated state, 0 where a passive state has none.
#[inline(always)]
fn part<const N: usize>(y: &[f64; N], i: usize) -> f64 {
    y.get(i).copied().unwrap_or(0.0)
}

/// Why the observer stopped the integration.
enum Stop<const N: usize> {
    HeelStrike {
        t: f64,
        x: [f64; N],
    },
    Fall {
        reason: FallReason,
        t: f64,
        x: [f64; N],
    },
}

/// Simulates one step from `start` (time 0 at the step start).
pub fn step<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    start: State,
    options: &StepOptions,
) -> Result<StepOutcome, SimError> {
    if controller.is_passive() {
        step_with::<N_PASSIVE, C>(model, controller, start, options)
    } else {
        step_with::<N_ACTUATED, C>(model, controller, start, options)
    }
}

fn step_with<const N: usize, C: Controller + ?Sized>(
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
    // The trigonometry of the latest RHS evaluation: the FSAL stage is evaluated
    // at the accepted step's end, so the observer reuses it there.
    let last_trig = Cell::new(dynamics::Trig::of(f64::NAN, f64::NAN));
    let rhs = |_t: f64, y: &[f64; N]| -> [f64; N] {
        let x = [y[0], y[1], y[2], y[3]];
        let tau = controller.torque([y[0], y[1]]);
        let trig = dynamics::Trig::of(y[0], y[1]);
        last_trig.set(trig);
        let qdd = dynamics::stance_terms_with(model, x, trig).accelerations(tau);
        let mut out = [0.0; N];
        out[..4].copy_from_slice(&[y[2], y[3], qdd[0], qdd[1]]);
        if let Some(q) = out.get_mut(4..) {
            q.copy_from_slice(
                &[
                    energy::actuator_power(tau, x),
                    tau[0] * tau[0],
                    tau[1] * tau[1],
                ][..q.len()],
            );
        }
        out
    };
    let x0 = start.to_array();
    let track = options.track_energy;
    let power_at = |x: [f64; 4]| energy::actuator_power(controller.torque([x[0], x[1]]), x);
    let (energy_start, mut range) = if track {
        let e0 = energy::total(model, x0);
        (e0, EnergyRange::new(e0, power_at(x0)))
    } else {
        (f64::NAN, EnergyRange::new(f64::NAN, 0.0))
    };
    let mut trajectory = options.sample_dt.map(|_| {
        let mut v = Vec::with_capacity(64);
        v.push(sample_at(model, controller, 0.0, x0));
        v
    });
    let mut next_sample = options.sample_dt.unwrap_or(0.0);
    let mut last = (0.0, [0.0; N]);
    let mut stats = Stats::default();
    let mut y0 = [0.0; N];
    y0[..4].copy_from_slice(&x0);

    let observer = |d: &DenseStep<N>| -> ControlFlow<Stop<N>> {
        let stop = heel_strike_in(d);
        let t_stop = stop.map_or(d.t1(), |(t, _)| t);
        // Energy over the accepted step up to the stop; the end point shares its
        // trigonometry with the lift-off check, its rate is the FSAL stage's power.
        let y_stop = stop.map_or(d.y1, |(_, y)| y);
        let x_stop = [y_stop[0], y_stop[1], y_stop[2], y_stop[3]];
        let cached = last_trig.get();
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits();
        let terms = if same(cached.at[0], x_stop[0]) && same(cached.at[1], x_stop[1]) {
            dynamics::stance_terms_with(model, x_stop, cached)
        } else {
            dynamics::stance_terms(model, x_stop)
        };
        if track {
            let p_stop = if stop.is_some() {
                power_at(x_stop)
            } else {
                part(&d.f1, 4)
            };
            range.extend(
                t_stop - d.t0,
                terms.potential(model) + terms.kinetic(x_stop),
                p_stop,
            );
        }
        // The step ends in this accepted step at a heel strike or a detected fall.
        let end = match stop {
            Some((t, x)) => Some(Stop::HeelStrike { t, x }),
            None if d.y1[0].abs() >= std::f64::consts::FRAC_PI_2 => Some(Stop::Fall {
                reason: FallReason::Angle,
                t: d.t1(),
                x: d.y1,
            }),
            None if terms.contact_force(model, x_stop, [d.f1[2], d.f1[3]])[1] <= 0.0 => {
                Some(Stop::Fall {
                    reason: FallReason::Liftoff,
                    t: d.t1(),
                    x: d.y1,
                })
            }
            None => None,
        };
        if let (Some(traj), Some(dt)) = (trajectory.as_mut(), options.sample_dt) {
            while next_sample <= t_stop {
                let y = d.eval(next_sample);
                traj.push(sample_at(
                    model,
                    controller,
                    next_sample,
                    [y[0], y[1], y[2], y[3]],
                ));
                next_sample = (traj.len() as f64) * dt;
            }
            // Close the drawing exactly where the step ends.
            if end.is_some() && traj.last().is_some_and(|s| s.t < t_stop) {
                traj.push(sample_at(model, controller, t_stop, x_stop));
            }
        }
        if let Some(end) = end {
            return ControlFlow::Break(end);
        }
        last = (d.t1(), d.y1);
        ControlFlow::Continue(())
    };

    let result = integrate::integrate(
        rhs,
        0.0,
        y0,
        options.max_step_time,
        &options.tolerances,
        N_CONTROLLED,
        &mut stats,
        observer,
    );
    let fall = |reason: FallReason, t: f64, y: [f64; N], trajectory: Option<Vec<Sample>>| {
        StepOutcome::Fall(Fall {
            reason,
            start,
            state: State::from_array([y[0], y[1], y[2], y[3]]),
            time: t,
            energy_start,
            energy_max: range.max,
            work: part(&y, 4),
            trajectory,
            stats,
        })
    };
    Ok(match result {
        Ok(Outcome::Stopped(Stop::HeelStrike { t, x })) => {
            let end = State::from_array([x[0], x[1], x[2], x[3]]);
            match impact::heel_strike(model, end) {
                Some(imp) => StepOutcome::HeelStrike(HeelStrike {
                    start,
                    end,
                    next: imp.next,
                    step_time: t,
                    energy_start,
                    energy_max: range.max,
                    energy_min: range.min,
                    impact_loss: imp.loss(),
                    work: part(&x, 4),
                    torque_sq_integral: [part(&x, 5), part(&x, 6)],
                    trajectory,
                    stats,
                }),
                None => fall(FallReason::Integrator, t, x, trajectory),
            }
        }
        Ok(Outcome::Stopped(Stop::Fall { reason, t, x })) => fall(reason, t, x, trajectory),
        Ok(Outcome::ReachedEnd(y)) => {
            fall(FallReason::Timeout, options.max_step_time, y, trajectory)
        }
        Err(_) => fall(FallReason::Integrator, last.0, last.1, trajectory),
    })
}

/// A valid heel strike inside the accepted step `d`, if any: the guard θ − φ/2
/// crosses from + to − with θ < 0 and θ̇ < 0 (NOTES.md). Crossings at double
/// support (θ > 0) and mid-stance scuffing fail these conditions and are skipped.
#[inline(always)]
fn heel_strike_in<const N: usize>(d: &DenseStep<N>) -> Option<(f64, [f64; N])> {
    let guard = |y: &[f64; N]| y[0] - 0.5 * y[1];
    let (g0, g1) = (guard(&d.y0), guard(&d.y1));
    if !(g0 > 0.0 && g1 <= 0.0) {
        return None;
    }
    let tol = 4.0 * f64::EPSILON * d.t1().abs().max(1.0);
    let t = events::locate(
        |t| d.component(0, t) - 0.5 * d.component(1, t),
        d.t0,
        d.t1(),
        g0,
        g1,
        tol,
    );
    let y = if t >= d.t1() { d.y1 } else { d.eval(t) };
    (y[0] < 0.0 && y[2] < 0.0).then_some((t, y))
}

fn sample_at<C: Controller + ?Sized>(model: &Swm, controller: &C, t: f64, x: [f64; 4]) -> Sample {
    Sample {
        t,
        state: State::from_array(x),
        torque: controller.torque([x[0], x[1]]),
        potential: energy::potential(model, x[0], x[1]),
        kinetic: energy::kinetic(model, x),
    }
}
