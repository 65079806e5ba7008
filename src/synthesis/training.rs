//! Training data for the impedance fit (Section 4.2): the basin-of-attraction
//! scan of the reference SWM (Figure 2), the joint trajectories of the runs that
//! converge to the passive limit cycle sampled every 0.01 s, their accelerations
//! from the reference model (eq. 14), and the torques that would produce the same
//! motion on the modified model, by inverse dynamics (eq. 15).
//!
//! The scan is a resumable job ([`BasinScan::advance`]) so a UI can run it in
//! slices and show progress.

use crate::job::{Budget, Job, Progress, step_units};
use crate::sim::WalkSpec;
use serde::Serialize;

use crate::model::{State, Swm, dynamics};
use crate::sim::{Passive, StepOptions, walk};

/// The scan grid of Section 4.2: θ ∈ [0.1, 0.2] and θ̇ ∈ [−0.68, −0.38], step 0.005, φ = 2θ, φ̇ = 0.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ScanGrid {
    /// θ range and step, rad.
    pub theta: [f64; 3],
    /// θ̇ range and step, rad/s.
    pub theta_dot: [f64; 3],
    /// Steps each run must walk.
    pub steps: usize,
    /// Convergence test on the state after `steps`: |Δθ| (rad) and |Δθ̇| (rad/s) to the fixed point.
    pub tolerance: [f64; 2],
    /// Sample interval of the kept trajectories, s.
    pub sample_dt: f64,
}

impl Default for ScanGrid {
    fn default() -> Self {
        Self {
            theta: [0.1, 0.2, 0.005],
            theta_dot: [-0.68, -0.38, 0.005],
            steps: 10,
            tolerance: [1e-3, 1e-2],
            sample_dt: 0.01,
        }
    }
}

impl ScanGrid {
    fn count(range: [f64; 3]) -> usize {
        ((range[1] - range[0]) / range[2] + 1e-9).floor() as usize + 1
    }

    /// Number of initial conditions (1281 for the default grid).
    pub fn len(&self) -> usize {
        Self::count(self.theta) * Self::count(self.theta_dot)
    }

    /// False for any valid grid.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The i-th initial condition, θ-major.
    pub fn initial_condition(&self, i: usize) -> State {
        let n_td = Self::count(self.theta_dot);
        let theta = self.theta[0] + (i / n_td) as f64 * self.theta[2];
        let theta_dot = self.theta_dot[0] + (i % n_td) as f64 * self.theta_dot[2];
        State::on_section(theta, theta_dot, 0.0)
    }
}

/// What one initial condition did.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum BasinOutcome {
    /// Walked all steps and ended near the fixed point: used for training.
    Converged,
    /// Walked all steps but did not converge.
    Walked,
    /// Fell.
    Fell,
}

/// One scanned initial condition.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct BasinPoint {
    /// Initial θ, rad.
    pub theta: f64,
    /// Initial θ̇, rad/s.
    pub theta_dot: f64,
    /// Outcome.
    pub outcome: BasinOutcome,
}

/// A training sample on the reference trajectory: q, q̇, q̈ (rad, rad/s, rad/s²).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// (θ, φ).
    pub q: [f64; 2],
    /// (θ̇, φ̇).
    pub qd: [f64; 2],
    /// (θ̈, φ̈) from the reference EOM.
    pub qdd: [f64; 2],
    /// Distance of the start of the sample's step from the passive fixed
    /// point, max(|Δθ|/tol_θ, |Δθ̇|/tol_θ̇) in units of the scan's
    /// convergence tolerance (`ScanGrid::tolerance`): ≤ 1 on the cycle.
    pub cycle_distance: f64,
}

impl Sample {
    /// The sample's step starts on the passive cycle (the listing's block p
    /// of [`Weighting`](crate::synthesis::least_squares::Weighting)).
    pub fn on_cycle(&self) -> bool {
        self.cycle_distance <= 1.0
    }
}

/// The basin scan as a resumable job.
#[derive(Clone, Debug)]
pub struct BasinScan {
    reference: Swm,
    fixed_point: State,
    grid: ScanGrid,
    options: StepOptions,
    next: usize,
    points: Vec<BasinPoint>,
    samples: Vec<Sample>,
}

impl BasinScan {
    /// A scan of `grid` on the `reference` model, judged against its passive `fixed_point`.
    pub fn new(
        reference: Swm,
        fixed_point: State,
        grid: ScanGrid,
        tolerances: crate::integrate::Tolerances,
    ) -> Self {
        let options = StepOptions {
            sample_dt: Some(grid.sample_dt),
            ..StepOptions::with_tolerances(tolerances)
        };
        Self {
            reference,
            fixed_point,
            grid,
            options,
            next: 0,
            points: Vec::new(),
            samples: Vec::new(),
        }
    }

    /// Scans up to `budget` more initial conditions; returns (done, total).
    pub fn advance(&mut self, budget: usize) -> (usize, usize) {
        let total = self.grid.len();
        let end = self.next.saturating_add(budget).min(total);
        for i in self.next..end {
            let start = self.grid.initial_condition(i);
            let outcome = match walk(
                &self.reference,
                &Passive,
                WalkSpec::new(start, self.grid.steps),
                &self.options,
            ) {
                Ok(w) if w.walked() => {
                    let last = w.final_state().unwrap_or(start);
                    let near = (last.theta - self.fixed_point.theta).abs()
                        <= self.grid.tolerance[0]
                        && (last.theta_dot - self.fixed_point.theta_dot).abs()
                            <= self.grid.tolerance[1];
                    if near {
                        self.keep_samples(&w);
                        BasinOutcome::Converged
                    } else {
                        BasinOutcome::Walked
                    }
                }
                _ => BasinOutcome::Fell,
            };
            self.points.push(BasinPoint {
                theta: start.theta,
                theta_dot: start.theta_dot,
                outcome,
            });
        }
        self.next = end;
        (end, total)
    }

    /// Keeps the samples of a converged run: the 0.01 s grid of Section 4.2,
    /// without each trajectory's closing heel-strike sample.
    fn keep_samples(&mut self, w: &crate::sim::Walk) {
        let tol = self.grid.tolerance;
        for h in &w.steps {
            let Some(traj) = h.trajectory.as_ref() else {
                continue;
            };
            let cycle_distance = ((h.start.theta - self.fixed_point.theta).abs() / tol[0])
                .max((h.start.theta_dot - self.fixed_point.theta_dot).abs() / tol[1]);
            for s in traj.iter().filter(|s| s.t < h.step_time) {
                let x = s.state.to_array();
                let qdd = dynamics::stance_terms(&self.reference, x).accelerations([0.0, 0.0]);
                self.samples.push(Sample {
                    q: [x[0], x[1]],
                    qd: [x[2], x[3]],
                    qdd,
                    cycle_distance,
                });
            }
        }
    }

    /// All initial conditions scanned.
    pub fn is_done(&self) -> bool {
        self.next >= self.grid.len()
    }

    /// The points scanned so far (for drawing Figure 2 as it fills in).
    pub fn points(&self) -> &[BasinPoint] {
        &self.points
    }

    /// Samples of the converged runs so far.
    pub fn samples(&self) -> &[Sample] {
        &self.samples
    }

    /// Runs the rest of the scan and returns the points and samples.
    pub fn finish(mut self) -> (Vec<BasinPoint>, Vec<Sample>) {
        self.advance(usize::MAX);
        (self.points, self.samples)
    }
}

/// Torques τ₀ = M_mod q̈ − h_mod(q, q̇) (eq. 15) that make the `modified` model follow each sample.
pub fn inverse_dynamics_torques(modified: &Swm, samples: &[Sample]) -> Vec<[f64; 2]> {
    samples
        .iter()
        .map(|s| {
            dynamics::stance_terms(modified, [s.q[0], s.q[1], s.qd[0], s.qd[1]])
                .inverse_dynamics(s.qdd)
        })
        .collect()
}

impl Job for BasinScan {
    type Input<'a> = ();
    /// The scan's points and samples are taken with [`BasinScan::finish`].
    type Output = ();

    /// Initial conditions, one at a time (a 10-step walk each), until done
    /// or `budget` runs out.
    fn step(&mut self, (): (), budget: &Budget) -> Progress<()> {
        step_units(budget, || {
            let (done, total) = self.advance(1);
            (done == total).then_some(())
        })
    }
}
