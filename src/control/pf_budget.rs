//! The potential field's energy budget (thesis Section 2.2): max ψ − min ψ
//! over the region the RBF supports cover. Within one stance phase the
//! field's work from q₀ is ψ(q₀) − ψ(q) ≤ ψ(q₀) − min ψ ≤ max ψ − min ψ, so
//! E ≤ E(step start) + ψ(q₀) − min ψ. The bound is per step, not per walk:
//! the leg swap at heel strike relabels q, so every step starts again from
//! the same place in ψ and the field can pay again. Sampled on a grid of
//! spacing radius/`resolution` (coarser where that grid would pass
//! [`MAX_BUDGET_NODES`] nodes) plus the centres, as a scan that can run in
//! slices ([`PfBudgetScan::advance`]).

use crate::control::policy::{Policy, PolicyForm};
use crate::job::{Budget, Job, Progress, step_units};

/// Most grid nodes the budget samples (512²). The thesis' 50-centre bases at
/// resolution 40 need about 52 000 (10° support) and 140 000 (5°), so their
/// budgets are sampled at full resolution; only a file's far wider basis is
/// sampled more coarsely, which bounds the evaluations of ψ.
pub const MAX_BUDGET_NODES: usize = 1 << 18;

/// The budget's scan: the grid, then the centres, in a fixed order.
#[derive(Clone, Debug, PartialEq)]
pub struct PfBudgetScan {
    lo: [f64; 2],
    h: f64,
    /// Grid nodes per axis, each axis from 0 to n inclusive.
    n: [usize; 2],
    next: usize,
    min: f64,
    max: f64,
}

impl PfBudgetScan {
    /// A scan of `policy`'s budget at `resolution` nodes per support radius;
    /// `None` for the unconstrained form, which has no potential.
    pub fn new(policy: &Policy, resolution: usize) -> Option<Self> {
        if policy.form() != PolicyForm::Pf {
            return None;
        }
        let r = policy.basis().radius();
        let c = policy.basis().centers();
        let lo = [0, 1].map(|k| c.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min) - r);
        let hi = [0, 1].map(|k| c.iter().map(|p| p[k]).fold(f64::NEG_INFINITY, f64::max) + r);
        let fine = r / resolution.max(1) as f64;
        let area = (hi[0] - lo[0]) * (hi[1] - lo[1]);
        let h = fine.max((area / MAX_BUDGET_NODES as f64).sqrt());
        let n = [0, 1].map(|k| ((hi[k] - lo[k]) / h).ceil() as usize);
        Some(Self {
            lo,
            h,
            n,
            next: 0,
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
        })
    }

    /// Points to visit: the grid's nodes, then the centres of `policy`.
    fn total(&self, policy: &Policy) -> usize {
        (self.n[0] + 1) * (self.n[1] + 1) + policy.basis().len()
    }

    /// (visited, total) points.
    pub fn progress(&self, policy: &Policy) -> (usize, usize) {
        (self.next, self.total(policy))
    }

    /// Visits up to `points` more points of `policy` (the policy the scan was
    /// made for); true once every point is visited.
    pub fn advance(&mut self, policy: &Policy, points: usize) -> bool {
        let grid = (self.n[0] + 1) * (self.n[1] + 1);
        let total = self.total(policy);
        let end = self.next.saturating_add(points).min(total);
        for k in self.next..end {
            let q = if k < grid {
                let (i, j) = (k / (self.n[1] + 1), k % (self.n[1] + 1));
                [
                    self.lo[0] + i as f64 * self.h,
                    self.lo[1] + j as f64 * self.h,
                ]
            } else {
                policy.basis().centers()[k - grid]
            };
            if let Some(psi) = policy.potential(q) {
                self.min = self.min.min(psi);
                self.max = self.max.max(psi);
            }
        }
        self.next = end;
        end == total
    }

    /// Once done: max ψ − min ψ in J, and ψ(q_start) − min ψ, the most
    /// work the field can do in a stance phase that starts at q_start.
    pub fn result(&self, policy: &Policy, q_start: [f64; 2]) -> Option<(f64, f64)> {
        if self.next < self.total(policy) {
            return None;
        }
        let start = policy.potential(q_start).unwrap_or(self.min);
        (self.max >= self.min).then_some((self.max - self.min, start - self.min))
    }
}

/// PF energy budget of `policy`: max ψ − min ψ over the region the supports
/// cover, in J, and ψ(q_start) − min ψ (the bound of a stance phase from
/// q_start); the scan run in one go. `None` for the unconstrained form.
pub fn pf_budget(policy: &Policy, q_start: [f64; 2], resolution: usize) -> Option<(f64, f64)> {
    let mut scan = PfBudgetScan::new(policy, resolution)?;
    scan.advance(policy, usize::MAX);
    scan.result(policy, q_start)
}

/// Points (ψ evaluations) a budget scan's [`Job::step`] visits between looks at its budget: a few µs.
pub const POINTS_PER_CHECK: usize = 16;

impl Job for PfBudgetScan {
    type Input<'a> = &'a Policy;
    /// The budget is read with [`PfBudgetScan::result`].
    type Output = ();

    /// Points of the scan until done or `budget` runs out.
    fn step(&mut self, policy: &Policy, budget: &Budget) -> Progress<()> {
        step_units(budget, || {
            self.advance(policy, POINTS_PER_CHECK).then_some(())
        })
    }
}
