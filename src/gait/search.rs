//! Newton's search for the period-one gait, with a finite-difference
//! Jacobian, as a [`Job`] that computes strides until its time budget runs
//! out (one per [`FixedPointSearch::next_stride`]): a caller with a time
//! budget, such as a frame of the page, spreads the search over as many
//! steps as it needs. [`find_fixed_point`] runs it to the end, so
//! both give the same gait bit for bit.

use crate::gait::stride_map::stride_map;
use crate::gait::{FixedPoint, GaitError};
use crate::job::{Budget, Job, Progress, step_units};
use crate::linalg;
use crate::linalg::eigenvalues_3x3;
use crate::model::{State, Swm};
use crate::sim::{Controller, Fall, StepOptions};

mod jacobian;

/// The period-one gait of `controller` on `model`: Newton iteration on
/// r(x) = P(x) − x from `guess` (its φ is ignored: φ = 2θ), then the
/// eigenvalues of ∂P/∂x at x*. It runs a [`FixedPointSearch`] to the end.
///
/// ```
/// use limit_cycle_lab::prelude::*;
///
/// let options = StepOptions::default();
/// let gait = find_fixed_point(&Swm::reference(), &Passive, State::THESIS_X0, &options)?;
/// assert!(gait.stable(), "|λ| = {}", gait.spectral_radius);
/// assert!((gait.state.phi - 2.0 * gait.state.theta).abs() < 1e-15);
/// # Ok::<(), limit_cycle_lab::gait::GaitError>(())
/// ```
pub fn find_fixed_point<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    guess: State,
    options: &StepOptions,
) -> Result<FixedPoint, GaitError> {
    let mut search = FixedPointSearch::new(model, guess, options);
    loop {
        if let Some(result) = search.next_stride(model, controller, options) {
            return result;
        }
    }
}

/// Newton's largest number of iterations.
const MAX_ITERATIONS: usize = 40;
/// A damped Newton step is halved down to this fraction before it counts as stalled.
const MIN_SCALE: f64 = 1e-3;
/// What the next stride is for.
#[derive(Clone, Debug)]
enum Phase {
    /// P(x) at the guess.
    First,
    /// Column `k / 2` of ∂P/∂x by central differences (`k` even: x + h,
    /// odd: x − h); `last` when it is the Jacobian at x* (for the eigenvalues).
    Jacobian {
        k: usize,
        plus: [f64; 3],
        jac: [[f64; 3]; 3],
        last: bool,
        /// The largest second difference so far, and the largest as a fraction of h.
        noise: Noise,
    },
    /// The damped step x − scale·δ.
    Damped { delta: [f64; 3], scale: f64 },
    /// The step from x*, for its step time and energies.
    Final { jac: [[f64; 3]; 3] },
}

/// Newton on r(x) = P(x) − x from a guess, one stride map evaluation per
/// call (see the module doc).
#[derive(Clone, Debug)]
pub struct FixedPointSearch {
    slope: f64,
    tol: f64,
    x: [f64; 3],
    px: [f64; 3],
    residual: f64,
    iterations: usize,
    phase: Phase,
    strides: usize,
    /// Growth of the difference steps, fixed by the first Jacobian (`None` before it).
    step_growth: Option<f64>,
    /// The map's noise: the largest second difference of the first Jacobian.
    noise_floor: f64,
}

/// Second differences of one Jacobian's columns.
#[derive(Clone, Copy, Debug, Default)]
struct Noise {
    /// max |P_i(x+h) + P_i(x−h) − 2P_i(x)|.
    largest: f64,
    /// max of that over h, per column.
    relative: f64,
}

impl FixedPointSearch {
    /// A search from `guess` (its φ is ignored: φ = 2θ) on `model`, with
    /// the tolerances of `options` (converged at 10⁻⁶ × rtol, at least 10⁻¹⁰).
    pub fn new(model: &Swm, guess: State, options: &StepOptions) -> Self {
        Self {
            slope: model.params().slope,
            tol: (options.tolerances.rtol * 1e-6).max(1e-10),
            x: [guess.theta, guess.theta_dot, guess.phi_dot],
            px: [0.0; 3],
            residual: f64::INFINITY,
            iterations: 0,
            phase: Phase::First,
            strides: 0,
            step_growth: None,
            noise_floor: 0.0,
        }
    }

    /// Stride map evaluations so far.
    pub fn strides(&self) -> usize {
        self.strides
    }

    /// Computes one stride of the search: `None` while it goes on, then its
    /// result. Call it with the same model, controller and options each time.
    pub fn next_stride<C: Controller + ?Sized>(
        &mut self,
        model: &Swm,
        controller: &C,
        options: &StepOptions,
    ) -> Option<Result<FixedPoint, GaitError>> {
        let slope = self.slope;
        let falls = |f: Box<Fall>| GaitError::Falls {
            slope,
            reason: f.reason.as_str(),
        };
        let input = self.stride_input();
        self.strides += 1;
        let mapped = stride_map(model, controller, input, options);
        if let Phase::Final { jac } = self.phase {
            return Some(mapped.map_err(falls).map(|(_, hs)| self.finish(jac, &hs)));
        }
        let mut pending = match self.take(input, mapped) {
            Ok(next) => next,
            Err(f) => return Some(Err(falls(f))),
        };
        // Steps that need no stride, up to the next one.
        loop {
            match pending {
                Step::Stride(phase) => {
                    self.phase = phase;
                    return None;
                }
                Step::Converged => pending = Step::Stride(Phase::jacobian_start(true)),
                Step::Check => match self.check() {
                    Ok(next) => pending = next,
                    Err(e) => return Some(Err(e)),
                },
                Step::Solve(jac) => match self.solve(jac) {
                    Ok(next) => pending = next,
                    Err(e) => return Some(Err(e)),
                },
            }
        }
    }

    /// The state the next stride starts from.
    fn stride_input(&self) -> [f64; 3] {
        match &self.phase {
            Phase::First | Phase::Final { .. } => self.x,
            Phase::Jacobian { k, .. } => {
                let (j, sign) = (k / 2, if k % 2 == 0 { 1.0 } else { -1.0 });
                let mut x = self.x;
                x[j] += sign * self.step(j);
                x
            }
            Phase::Damped { delta, scale } => [
                self.x[0] - scale * delta[0],
                self.x[1] - scale * delta[1],
                self.x[2] - scale * delta[2],
            ],
        }
    }

    /// Takes the stride P(`input`) into the phase: what comes next.
    fn take(
        &mut self,
        input: [f64; 3],
        mapped: Result<([f64; 3], crate::sim::HeelStrike), Box<Fall>>,
    ) -> Result<Step, Box<Fall>> {
        match self.phase.clone() {
            Phase::First => {
                let (px, _) = mapped?;
                self.px = px;
                self.residual = max_abs_diff(&px, &self.x);
                Ok(Step::Check)
            }
            Phase::Jacobian {
                k,
                plus,
                jac,
                last,
                noise,
            } => self.take_jacobian(mapped?.0, k, plus, jac, last, noise),
            Phase::Damped { delta, scale } => self.take_damped(input, mapped, delta, scale),
            // Taken by `next_stride` before this; the step from x* again.
            Phase::Final { jac } => Ok(Step::Stride(Phase::Final { jac })),
        }
    }

    /// The damped step's stride: taken when the map is defined and the
    /// residual drops, or the scale fell below [`MIN_SCALE`]; else halved.
    fn take_damped(
        &mut self,
        trial: [f64; 3],
        mapped: Result<([f64; 3], crate::sim::HeelStrike), Box<Fall>>,
        delta: [f64; 3],
        scale: f64,
    ) -> Result<Step, Box<Fall>> {
        match mapped {
            Ok((pt, _)) if max_abs_diff(&pt, &trial) < self.residual || scale < MIN_SCALE => {
                (self.x, self.px, self.residual) = (trial, pt, max_abs_diff(&pt, &trial));
                // The map's own floor (the integrator's step choices jump with
                // the start state) is a few 1e-10 at tight tolerances, and
                // the impact's rounding grows as m_h/m_f: where Newton can no
                // longer reduce the residual, within 10 × tol or the measured
                // noise counts as converged.
                if scale < MIN_SCALE && self.residual <= self.stalled_tolerance() {
                    return Ok(Step::Converged);
                }
                Ok(Step::Check)
            }
            Err(f) if scale < MIN_SCALE => Err(f),
            _ => Ok(Step::Stride(Phase::Damped {
                delta,
                scale: scale * 0.5,
            })),
        }
    }

    /// After a new iterate: converged, failed, or the next Newton iteration.
    fn check(&mut self) -> Result<Step, GaitError> {
        if self.residual <= self.tol {
            return Ok(Step::Converged);
        }
        let stalled = matches!(self.phase, Phase::Damped { scale, .. } if scale < MIN_SCALE);
        if stalled || self.iterations == MAX_ITERATIONS {
            return Err(GaitError::NoConvergence {
                slope: self.slope,
                iterations: self.iterations,
                residual: self.residual,
            });
        }
        self.iterations += 1;
        Ok(Step::Stride(Phase::jacobian_start(false)))
    }

    /// The Newton step δ = (∂P/∂x − I)⁻¹ r.
    fn solve(&mut self, mut a: [[f64; 3]; 3]) -> Result<Step, GaitError> {
        for (i, row) in a.iter_mut().enumerate() {
            row[i] -= 1.0;
        }
        let (x, px) = (self.x, self.px);
        let r = [px[0] - x[0], px[1] - x[1], px[2] - x[2]];
        let delta = linalg::solve(a, r).ok_or(GaitError::SingularJacobian { slope: self.slope })?;
        Ok(Step::Stride(Phase::Damped { delta, scale: 1.0 }))
    }

    fn finish(&self, jac: [[f64; 3]; 3], hs: &crate::sim::HeelStrike) -> FixedPoint {
        let eigenvalues = eigenvalues_3x3(&jac);
        FixedPoint {
            state: State::on_section(self.x[0], self.x[1], self.x[2]),
            step_time: hs.step_time,
            spectral_radius: eigenvalues[0].abs(),
            eigenvalues,
            energy: hs.energy_start,
            impact_loss: hs.impact_loss,
            iterations: self.iterations,
            residual: self.residual,
        }
    }
}

/// What follows a stride.
enum Step {
    /// Another stride, in this phase.
    Stride(Phase),
    /// A new iterate to check.
    Check,
    /// Converged: the Jacobian at x* next.
    Converged,
    /// The Jacobian is complete: solve for the Newton step.
    Solve([[f64; 3]; 3]),
}

fn max_abs_diff(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max)
}

impl Job for FixedPointSearch {
    type Input<'a> = (&'a Swm, &'a (dyn Controller + 'a), &'a StepOptions);
    type Output = Result<FixedPoint, GaitError>;

    /// Strides of the search until `budget` runs out (at least one).
    fn step(
        &mut self,
        (model, controller, options): Self::Input<'_>,
        budget: &Budget,
    ) -> Progress<Self::Output> {
        step_units(budget, || self.next_stride(model, controller, options))
    }
}
