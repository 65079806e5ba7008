//! "Walks" as Table 1 means it: the walker reaches a stable period-one limit
//! cycle of its own stride map. Newton (`gait::find_fixed_point`) from a state
//! the walker reached, in tight mode, with the eigenvalues; where Newton fails
//! or finds an unstable cycle, the map iterated until |x_{k+1} − x_k|∞ < 1e-6
//! within 100 steps. The energy bound and the work come from one step on that
//! cycle, as the thesis' Figs. 6, 8, 11 and 15 show one limit-cycle step.

use crate::sim::WalkSpec;
use serde::{Serialize, Serializer};

use crate::benchmark::retraction::Retraction;
use crate::gait::{GaitError, find_fixed_point, stride_map, stride_map_jacobian};
use crate::integrate::Tolerances;
use crate::linalg::{Complex, eigenvalues_3x3};
use crate::model::{State, Swm};
use crate::sim::{Controller, SimError, StepOptions, StepOutcome, step, walk};

/// Steps of the fallback iteration where Newton fails.
pub const FALLBACK_STEPS: usize = 100;
/// Sample interval of the cycle's step for [`Retraction`]'s closing angle, s
/// (sampling reads the dense output; the integration is the same).
pub const RETRACTION_SAMPLE_DT: f64 = 1e-3;
/// The fallback's convergence test on |x_{k+1} − x_k|∞ over (θ, θ̇, φ̇), rad and rad/s.
pub const FALLBACK_TOLERANCE: f64 = 1e-6;

/// How the cycle was found.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum CycleMethod {
    /// Newton's method on the stride map.
    Newton,
    /// The stride map iterated (Newton failed or found an unstable cycle).
    Iteration,
}

/// A stable period-one limit cycle and one step on it, in tight mode.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LimitCycle {
    /// Start state x* of the cycle's step (φ = 2θ), `[θ, φ, θ̇, φ̇]` in JSON.
    #[serde(serialize_with = "as_array")]
    pub fixed_point: State,
    /// Step time, s.
    pub step_time: f64,
    /// Eigenvalues of ∂P/∂x at x*, by decreasing modulus (`None` where the
    /// iterated cycle's Jacobian could not be formed).
    #[serde(skip)]
    pub eigenvalues: Option<[Complex; 3]>,
    /// Largest |λ|.
    pub spectral_radius: Option<f64>,
    /// Max E = V + T over the cycle's step, J (the thesis' energy bound).
    pub energy_bound: f64,
    /// Actuator work ∫τ·dq over the cycle's step (eq. 18), J.
    pub work: f64,
    /// Kinetic energy lost at the cycle's heel strike, J.
    pub impact_loss: f64,
    /// E = V + T at the cycle's step start, J (E − E₀ over the step is the work so far).
    pub energy_start: f64,
    /// The swing leg's motion just before the cycle's heel strike.
    pub retraction: Retraction,
    /// Newton or iteration.
    pub method: CycleMethod,
}

fn as_array<S: Serializer>(s: &State, ser: S) -> Result<S::Ok, S::Error> {
    s.to_array().serialize(ser)
}

/// The tight options of the cycle search: `options` with
/// [`Tolerances::TIGHT`], energy tracked, no samples and no retry.
pub fn tight_options(options: &StepOptions) -> StepOptions {
    StepOptions {
        tolerances: Tolerances::TIGHT,
        sample_dt: None,
        track_energy: true,
        retry: None,
        ..*options
    }
}

/// The stable period-one cycle of `controller` on `model` near `guess` (a
/// start state the walker reached), or `None` if there is none; an error only
/// for input that cannot be simulated.
pub fn limit_cycle<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    guess: State,
    options: &StepOptions,
) -> Result<Option<LimitCycle>, SimError> {
    if !guess.is_finite() {
        return Err(SimError::NonFiniteState);
    }
    let tight = tight_options(options);
    match find_fixed_point(model, controller, guess, &tight) {
        Ok(fp) if fp.stable() => {
            let eig = Some(fp.eigenvalues);
            return Ok(on_cycle(
                model,
                controller,
                fp.state,
                eig,
                CycleMethod::Newton,
                &tight,
            ));
        }
        Err(GaitError::Sim(e)) => return Err(e),
        _ => {}
    }
    let mut x = [guess.theta, guess.theta_dot, guess.phi_dot];
    for _ in 0..FALLBACK_STEPS {
        let Ok((next, _)) = stride_map(model, controller, x, &tight) else {
            return Ok(None);
        };
        let change = next
            .iter()
            .zip(&x)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        x = next;
        if change < FALLBACK_TOLERANCE {
            let eig = stride_map_jacobian(model, controller, x, &tight)
                .ok()
                .map(|j| eigenvalues_3x3(&j));
            let start = State::on_section(x[0], x[1], x[2]);
            return Ok(on_cycle(
                model,
                controller,
                start,
                eig,
                CycleMethod::Iteration,
                &tight,
            ));
        }
    }
    Ok(None)
}

/// The walk of `steps` steps from x0 at `options`, then [`limit_cycle`] from
/// the state it reached; `None` when it falls before.
pub fn limit_cycle_from_x0<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    steps: usize,
    options: &StepOptions,
) -> Result<Option<LimitCycle>, SimError> {
    let w = walk(
        model,
        controller,
        WalkSpec::new(State::THESIS_X0, steps),
        options,
    )?;
    match w.final_state().filter(|_| w.walked()) {
        Some(x) => limit_cycle(model, controller, x, options),
        None => Ok(None),
    }
}

/// One step from the cycle's start state `start`, read as the cycle.
fn on_cycle<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    start: State,
    eigenvalues: Option<[Complex; 3]>,
    method: CycleMethod,
    tight: &StepOptions,
) -> Option<LimitCycle> {
    let sampled = StepOptions {
        sample_dt: Some(RETRACTION_SAMPLE_DT),
        ..*tight
    };
    let Ok(StepOutcome::HeelStrike(hs)) = step(model, controller, start, &sampled) else {
        return None;
    };
    let samples = hs.trajectory.as_deref().unwrap_or_default();
    Some(LimitCycle {
        fixed_point: start,
        step_time: hs.step_time,
        spectral_radius: eigenvalues.map(|e| e[0].abs()),
        eigenvalues,
        energy_bound: hs.energy_max,
        work: hs.work,
        impact_loss: hs.impact_loss,
        energy_start: hs.energy_start,
        retraction: Retraction::at_heel_strike(&hs.end, samples, hs.step_time),
        method,
    })
}
