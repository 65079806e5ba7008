//! The stance phase of one step as the integrator sees it: the right-hand
//! side of the reduced EOM (eq. 14) with the work and ∫τ² quadratures, and the
//! observer of accepted steps that finds the step's end (a valid heel strike,
//! |θ| ≥ π/2, or lift-off), extends the energy range and samples the trajectory.

use std::cell::Cell;
use std::ops::ControlFlow;

use crate::integrate::{DenseStep, crossing, events};
use crate::model::{State, Swm, dynamics, energy};
use crate::sim::energy_range::EnergyRange;
use crate::sim::{Controller, FallReason, Sample, StepOptions};

/// Component `i` of an integrated state, 0 where a passive state has none.
#[inline(always)]
pub(crate) fn part<const N: usize>(y: &[f64; N], i: usize) -> f64 {
    y.get(i).copied().unwrap_or(0.0)
}

/// The right-hand side of the stance phase: (θ̇, φ̇, q̈ of eq. 14), then, for
/// an actuated step, the integrands of the work τ·q̇ (eq. 18), τ_θ² and τ_φ².
/// `last_trig` keeps the trigonometry of the latest evaluation, which the
/// observer reuses at an accepted step's end (the FSAL stage is evaluated there).
#[inline(always)]
pub(crate) fn stance_rhs<'a, const N: usize, C: Controller + ?Sized>(
    model: &'a Swm,
    controller: &'a C,
    last_trig: &'a Cell<dynamics::Trig>,
) -> impl FnMut(f64, &[f64; N]) -> [f64; N] + 'a {
    move |_t: f64, y: &[f64; N]| -> [f64; N] {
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
    }
}

/// Why the observer stopped the integration, with the time and the state.
pub(crate) enum Stop<const N: usize> {
    /// A valid heel strike (pre-impact state).
    HeelStrike { t: f64, x: [f64; N] },
    /// A fall detected at an accepted step's end.
    Fall {
        reason: FallReason,
        t: f64,
        x: [f64; N],
    },
}

/// What the observer keeps over a step.
pub(crate) struct Stance<'a, const N: usize, C: Controller + ?Sized> {
    model: &'a Swm,
    controller: &'a C,
    last_trig: &'a Cell<dynamics::Trig>,
    sample_dt: Option<f64>,
    track_energy: bool,
    energy_start: f64,
    /// The range of E so far (NaN when untracked).
    pub range: EnergyRange,
    /// The samples so far, if requested.
    pub trajectory: Option<Vec<Sample>>,
    next_sample: f64,
    /// Time and state of the last accepted integrator step: the start state
    /// at t = 0 until one is accepted.
    pub last: (f64, [f64; N]),
}

impl<'a, const N: usize, C: Controller + ?Sized> Stance<'a, N, C> {
    /// The watch of a step from `y0` (its first four components the start state).
    pub fn new(
        model: &'a Swm,
        controller: &'a C,
        last_trig: &'a Cell<dynamics::Trig>,
        options: &StepOptions,
        y0: [f64; N],
    ) -> Self {
        let x0 = [y0[0], y0[1], y0[2], y0[3]];
        let (energy_start, range) = if options.track_energy {
            let e0 = energy::total(model, x0);
            (e0, EnergyRange::new(e0, power_at(controller, x0)))
        } else {
            (f64::NAN, EnergyRange::new(f64::NAN, 0.0))
        };
        let trajectory = options.sample_dt.map(|_| {
            let mut v = Vec::with_capacity(64);
            v.push(sample_at(model, controller, 0.0, x0));
            v
        });
        Self {
            model,
            controller,
            last_trig,
            sample_dt: options.sample_dt,
            track_energy: options.track_energy,
            energy_start,
            range,
            trajectory,
            next_sample: options.sample_dt.unwrap_or(0.0),
            last: (0.0, y0),
        }
    }

    /// E at the step start, J (NaN when untracked).
    pub fn energy_start(&self) -> f64 {
        self.energy_start
    }

    /// Called after every accepted integrator step `d`: stops at the step's end.
    #[inline(always)]
    pub fn observe(&mut self, d: &DenseStep<N>) -> ControlFlow<Stop<N>> {
        let stop = heel_strike_in(d);
        let t_stop = stop.map_or(d.t1(), |(t, _)| t);
        // Energy over the accepted step up to the stop; the end point shares its
        // trigonometry with the lift-off check, its rate is the FSAL stage's power.
        let y_stop = stop.map_or(d.y1, |(_, y)| y);
        let x_stop = [y_stop[0], y_stop[1], y_stop[2], y_stop[3]];
        let cached = self.last_trig.get();
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits();
        let terms = if same(cached.at[0], x_stop[0]) && same(cached.at[1], x_stop[1]) {
            dynamics::stance_terms_with(self.model, x_stop, cached)
        } else {
            dynamics::stance_terms(self.model, x_stop)
        };
        if self.track_energy {
            let p_stop = if stop.is_some() {
                power_at(self.controller, x_stop)
            } else {
                part(&d.f1, 4)
            };
            let e_stop = terms.potential(self.model) + terms.kinetic(x_stop);
            self.range.extend(t_stop - d.t0, e_stop, p_stop);
        }
        // The step ends in this accepted step at a heel strike or a detected fall.
        let end = match stop {
            Some((t, x)) => Some(Stop::HeelStrike { t, x }),
            None if d.y1[0].abs() >= std::f64::consts::FRAC_PI_2 => Some(Stop::Fall {
                reason: FallReason::Angle,
                t: d.t1(),
                x: d.y1,
            }),
            None if terms
                .contact_force(self.model, x_stop, [d.f1[2], d.f1[3]])
                .y
                <= 0.0 =>
            {
                Some(Stop::Fall {
                    reason: FallReason::Liftoff,
                    t: d.t1(),
                    x: d.y1,
                })
            }
            None => None,
        };
        self.sample(d, t_stop, x_stop, end.is_some());
        if let Some(end) = end {
            return ControlFlow::Break(end);
        }
        self.last = (d.t1(), d.y1);
        ControlFlow::Continue(())
    }

    /// Samples every `sample_dt` up to `t_stop`, and the exact end state when the step ends here.
    #[inline(always)]
    fn sample(&mut self, d: &DenseStep<N>, t_stop: f64, x_stop: [f64; 4], ends: bool) {
        let (Some(traj), Some(dt)) = (self.trajectory.as_mut(), self.sample_dt) else {
            return;
        };
        while self.next_sample <= t_stop {
            let y = d.eval(self.next_sample);
            let x = [y[0], y[1], y[2], y[3]];
            traj.push(sample_at(self.model, self.controller, self.next_sample, x));
            self.next_sample = (traj.len() as f64) * dt;
        }
        if ends && traj.last().is_some_and(|s| s.t < t_stop) {
            traj.push(sample_at(self.model, self.controller, t_stop, x_stop));
        }
    }
}

/// dE/dt = τ·q̇ at x, W.
fn power_at<C: Controller + ?Sized>(controller: &C, x: [f64; 4]) -> f64 {
    energy::actuator_power(controller.torque([x[0], x[1]]), x)
}

/// A valid heel strike inside the accepted step `d`, if any: the guard θ − φ/2
/// crosses from + to − with θ < 0 and θ̇ < 0 (docs/conventions.md). Crossings at double
/// support (θ > 0) and mid-stance scuffing fail these conditions and are skipped.
///
/// Where the step's ends do not bracket a crossing, the step's first
/// downward crossing on the dense output is searched
/// ([`crossing::first_downward`]; polynomial only, no right-hand side): at
/// the thesis' tolerances one step can hold both the swing foot's rise in
/// front and its strike (guard − + −), or a dip below ground and back (+ − +).
/// Where they bracket one, that is located on the whole step as before (with
/// three crossings in one step it may not be the first).
#[inline(always)]
fn heel_strike_in<const N: usize>(d: &DenseStep<N>) -> Option<(f64, [f64; N])> {
    let guard = |y: &[f64; N]| y[0] - 0.5 * y[1];
    let guard_at = |t: f64| d.component(0, t) - 0.5 * d.component(1, t);
    let (g0, g1) = (guard(&d.y0), guard(&d.y1));
    let ((a, ga), (b, gb)) = if g0 > 0.0 && g1 <= 0.0 {
        ((d.t0, g0), (d.t1(), g1))
    } else {
        let (b_theta, b_phi) = (d.bernstein(0), d.bernstein(1));
        let (lo, hi) =
            crossing::first_downward(std::array::from_fn(|k| b_theta[k] - 0.5 * b_phi[k]))?;
        let at = |s: f64, end: (f64, f64)| {
            let t = d.t0 + s * d.h;
            if s == 0.0 || s == 1.0 {
                end
            } else {
                (t, guard_at(t))
            }
        };
        (at(lo, (d.t0, g0)), at(hi, (d.t1(), g1)))
    };
    // Signs that rounding turned (a graze within ~1e-16 of the ground).
    if !(ga > 0.0 && gb <= 0.0) {
        return None;
    }
    let tol = 4.0 * f64::EPSILON * d.t1().abs().max(1.0);
    let t = events::locate(guard_at, a, b, ga, gb, tol);
    let y = if t >= d.t1() { d.y1 } else { d.eval(t) };
    (y[0] < 0.0 && y[2] < 0.0).then_some((t, y))
}

/// A trajectory sample at time `t` and stance state `x`.
pub(crate) fn sample_at<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    t: f64,
    x: [f64; 4],
) -> Sample {
    Sample {
        t,
        state: State::from_array(x),
        torque: controller.torque([x[0], x[1]]),
        potential: energy::potential(model, x[0], x[1]),
        kinetic: energy::kinetic(model, x),
    }
}
