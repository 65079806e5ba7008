//! The work plot's data (lesson 6): the potential field's work in each stance
//! phase, as the core integrated it, beside that step's bound ψ(q₀) − min ψ
//! (thesis Section 2.2: within one stance phase the field's work is
//! ψ(q₀) − ψ(q) ≤ ψ(q₀) − min ψ), and the running total, which over a walk
//! passes max ψ − min ψ because every step starts again from the same place
//! in ψ. min ψ and max ψ come from a [`PfBudgetScan`] of the walker's policy,
//! a [`Job`] stepped within the frame's budget.

use std::collections::VecDeque;

use crate::app::walker::WalkerSim;
use crate::control::pf_budget::PfBudgetScan;
use crate::control::{Policy, PolicyForm};
use crate::job::{Budget, Job};

/// Nodes per support radius of the ψ scan (the Table 1 reading's).
pub const RESOLUTION: usize = 40;
/// Steps kept for the plot (the total counts every step).
pub const MAX_STEPS: usize = 200;

/// One stance phase.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepWork {
    /// The stride's number since the walker's last reset.
    pub index: usize,
    /// The field's work in it, J (the core's ∫τ·dq/dt dt).
    pub work: f64,
    /// Its start configuration q₀ = (θ, φ), rad.
    pub q0: [f64; 2],
    /// ψ(q₀) − min ψ, J, once the scan is done.
    pub bound: Option<f64>,
}

/// The steps of the walker's current potential field since its last reset.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StepWorkLog {
    policy: Option<Policy>,
    scan: Option<PfBudgetScan>,
    scanned: bool,
    /// The stride now playing (its work is known once simulated).
    playing: Option<StepWork>,
    steps: VecDeque<StepWork>,
    total: f64,
    count: usize,
}

fn same_policy(a: &Policy, b: &Policy) -> bool {
    a.form() == b.form() && std::ptr::eq(a.basis(), b.basis()) && a.weights() == b.weights()
}

impl StepWorkLog {
    /// Takes this frame's look at `sim`: a new policy or a reset starts the
    /// log again; a stride whose heel strike has been played is logged; the
    /// ψ scan advances within `budget`. Nothing is logged without a PF.
    pub fn observe(&mut self, sim: &WalkerSim, budget: &Budget) {
        let Some(policy) = sim.policy().filter(|p| p.form() == PolicyForm::Pf) else {
            *self = Self::default();
            return;
        };
        if !self.policy.as_ref().is_some_and(|p| same_policy(p, policy)) {
            *self = Self {
                policy: Some(policy.clone()),
                scan: PfBudgetScan::new(policy, RESOLUTION),
                ..Self::default()
            };
        }
        if self.playing.is_some_and(|p| sim.steps() < p.index) {
            // The walker was reset.
            let (policy, scan, scanned) = (self.policy.take(), self.scan.take(), self.scanned);
            *self = Self {
                policy,
                scan,
                scanned,
                ..Self::default()
            };
        }
        if let Some(done) = self.playing.filter(|p| sim.steps() > p.index) {
            self.commit(done);
            self.playing = None;
        }
        if self.playing.is_none()
            && let Some(stride) = sim.stride().filter(|s| s.fall.is_none())
            && let Some(first) = stride.samples.first()
        {
            let q0 = [first.state.theta, first.state.phi];
            self.playing = Some(StepWork {
                index: sim.steps(),
                work: stride.work,
                q0,
                bound: None,
            });
        }
        self.advance_scan(policy, budget);
    }

    fn commit(&mut self, step: StepWork) {
        self.total += step.work;
        self.count += 1;
        let bound = self.bound_at(step.q0);
        self.steps.push_back(StepWork { bound, ..step });
        while self.steps.len() > MAX_STEPS {
            self.steps.pop_front();
        }
    }

    fn advance_scan(&mut self, policy: &Policy, budget: &Budget) {
        let Some(scan) = &mut self.scan else {
            return;
        };
        if !self.scanned {
            self.scanned = !scan.step(policy, budget).is_working();
        }
        if self.scanned {
            for i in 0..self.steps.len() {
                if self.steps[i].bound.is_none() {
                    self.steps[i].bound = self.bound_at(self.steps[i].q0);
                }
            }
        }
    }

    /// ψ(q₀) − min ψ, J, once the scan is done.
    pub fn bound_at(&self, q0: [f64; 2]) -> Option<f64> {
        let (policy, scan) = (self.policy.as_ref()?, self.scan.as_ref()?);
        self.scanned
            .then(|| scan.result(policy, q0).map(|(_, start)| start))
            .flatten()
    }

    /// max ψ − min ψ, J, once the scan is done.
    pub fn budget(&self) -> Option<f64> {
        let (policy, scan) = (self.policy.as_ref()?, self.scan.as_ref()?);
        self.scanned
            .then(|| scan.result(policy, [0.0, 0.0]).map(|(b, _)| b))
            .flatten()
    }

    /// The logged steps, oldest first (the last [`MAX_STEPS`]).
    pub fn steps(&self) -> impl Iterator<Item = &StepWork> + '_ {
        self.steps.iter()
    }

    /// The field's work over every logged step since the reset, J.
    pub fn total(&self) -> f64 {
        self.total
    }

    /// Steps logged since the reset.
    pub fn count(&self) -> usize {
        self.count
    }

    /// Every logged step with a known bound stayed under it.
    pub fn all_within_bounds(&self) -> bool {
        self.over_bounds() == 0
    }

    /// How many logged steps did more work than their bound, or have none.
    pub fn over_bounds(&self) -> usize {
        self.steps
            .iter()
            .filter(|s| !s.bound.is_some_and(|b| s.work <= b))
            .count()
    }
}
