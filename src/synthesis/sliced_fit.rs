//! The initial-policy fit of Section 4.2 as a resumable job, so a UI can run
//! it in slices and show progress: inverse-dynamics torques (eq. 15), the
//! design rows, the packet RLS of Algorithm 1 (Appendix C) and the RMS error.
//!
//! Slicing changes no number: each stage visits the samples in order, and the
//! RLS folds in the same packets of [`PACKET_ROWS`] rows as
//! [`rls`](crate::synthesis::least_squares::rls).
//! [`fit_policy`](crate::synthesis::fit_policy) is this job run in one call.

use crate::job::{Budget, Job, Progress, step_units};
use std::ops::Range;

use crate::control::policy::{Policy, PolicyForm};
use crate::control::rbf::RbfBasis;
use crate::model::{Swm, SwmParams};
use crate::sim::Controller;
use crate::synthesis::design::{
    PACKET_ROWS, RowWeights, empty_problems, push_gauge_row, push_sample_rows,
};
use crate::synthesis::fit::{FitError, FitReport, FitSettings, basis_for};
use crate::synthesis::least_squares::{Rls, Row, initial_lambda};
use crate::synthesis::training::{Sample, inverse_dynamics_torques};
use crate::synthesis::training_data::TrainingData;

/// Work units of one sample's inverse dynamics, the cheapest item: the
/// units of the stages are weighed so that a unit takes about the same time
/// in each, and a budget of units is a budget of time.
pub const COST_TORQUES: usize = 1;
/// Work units of one sample's design rows (basis values or gradients).
pub const COST_ROWS: usize = 16;
/// Work units of one design row in the RLS (Π⁻¹ update of its entries).
pub const COST_RLS_ROW: usize = 20;
/// Work units of one sample's fitted torque in the RMS error pass.
pub const COST_ERROR: usize = 4;

/// A fit in progress. Work is counted in units that cost about the same
/// time in every stage (see [`COST_ROWS`] and the others).
#[derive(Clone, Debug)]
pub struct PolicyFit {
    model: Swm,
    param: PolicyForm,
    basis: RbfBasis,
    q: RowWeights,
    n_samples: usize,
    /// Most design rows: every sample inside a support (+ the PF gauge row).
    row_bound: usize,
    /// τ₀ at each sample, filled by the first pass.
    tau: Vec<[f64; 2]>,
    /// Row lists of the least-squares problems (one for PF, two unconstrained).
    problems: Vec<Vec<Row>>,
    stage: Stage,
    done: usize,
    total: usize,
}

/// The stages in order, each with its cursor.
#[derive(Clone, Debug)]
enum Stage {
    Torques {
        next: usize,
    },
    Rows {
        next: usize,
    },
    Rls {
        problem: usize,
        next: usize,
        rls: Rls,
        lambda: f64,
        weights: Vec<f64>,
    },
    Errors {
        policy: Policy,
        next: usize,
        sq: [f64; 2],
    },
    Done(Result<FitReport, FitError>),
}

impl PolicyFit {
    /// Prepares the fit of `param` for `target` on `data` (the basis comes
    /// from its reference path); no sample is touched yet.
    pub fn new(
        data: &TrainingData,
        target: &SwmParams,
        param: PolicyForm,
        settings: &FitSettings,
    ) -> Result<Self, FitError> {
        let model = Swm::new(*target)?;
        let n = data.samples.len();
        if n == 0 {
            return Err(FitError::NoSamples);
        }
        let basis = basis_for(data, &settings.basis)?;
        let row_bound = match param {
            PolicyForm::Pf => 2 * n + 1,
            PolicyForm::Unconstrained => 2 * n,
        };
        Ok(Self {
            model,
            param,
            basis,
            q: RowWeights {
                max: [0.0; 2],
                weighting: settings.weighting,
            },
            n_samples: n,
            row_bound,
            tau: Vec::with_capacity(n),
            problems: empty_problems(param, n),
            stage: Stage::Torques { next: 0 },
            done: 0,
            total: n * (COST_TORQUES + COST_ROWS + COST_ERROR) + row_bound * COST_RLS_ROW,
        })
    }

    /// Work units (done, total). The total is fixed at the start; samples
    /// outside every support have no rows, whose RLS units count as done once
    /// the rows are built.
    pub fn progress(&self) -> (usize, usize) {
        (self.done, self.total)
    }

    /// Does about `budget` units of work on `data`, which must be the data
    /// given to [`PolicyFit::new`]; returns the result once finished (and
    /// again on later calls). Work comes in whole items, a sample or an RLS
    /// packet of [`PACKET_ROWS`] rows, run if any budget is left: a call may
    /// overrun by less than one item. A budget of 0 does nothing.
    pub fn advance(
        &mut self,
        data: &TrainingData,
        budget: usize,
    ) -> Option<Result<FitReport, FitError>> {
        if data.samples.len() != self.n_samples && !matches!(self.stage, Stage::Done(_)) {
            self.finish(Err(FitError::DataChanged {
                started: self.n_samples,
                got: data.samples.len(),
            }));
        }
        let mut left = budget;
        while left > 0 && !matches!(self.stage, Stage::Done(_)) {
            match self.slice(&data.samples, left) {
                Ok(used) => {
                    self.done = self.done.saturating_add(used).min(self.total);
                    left = left.saturating_sub(used);
                }
                Err(e) => self.finish(Err(e)),
            }
        }
        match &self.stage {
            Stage::Done(result) => Some(result.clone()),
            _ => None,
        }
    }

    fn finish(&mut self, result: Result<FitReport, FitError>) {
        self.done = self.total;
        self.tau = Vec::new();
        self.problems = Vec::new();
        self.stage = Stage::Done(result);
    }

    /// About `budget` (≥ 1) units of the current stage, at least one item,
    /// or a move to the next stage (0 units); returns the units used.
    fn slice(&mut self, samples: &[Sample], budget: usize) -> Result<usize, FitError> {
        match self.stage {
            Stage::Torques { next } => Ok(self.torques(samples, next, budget)),
            Stage::Rows { next } => Ok(self.rows(samples, next, budget)),
            Stage::Rls { .. } => self.rls_packet(),
            Stage::Errors { next, .. } => Ok(self.errors(samples, next, budget)),
            Stage::Done(_) => Ok(0),
        }
    }

    /// The next items of `cost` units each from `next`: at least one, at most
    /// what `budget` pays for, up to the last sample.
    fn items(&self, next: usize, cost: usize, budget: usize) -> Range<usize> {
        next..next
            .saturating_add((budget / cost).max(1))
            .min(self.n_samples)
    }

    /// τ₀ by inverse dynamics (eq. 15) at the next samples, and max |τ₀| per joint.
    fn torques(&mut self, samples: &[Sample], next: usize, budget: usize) -> usize {
        let range = self.items(next, COST_TORQUES, budget);
        let tau = inverse_dynamics_torques(&self.model, &samples[range.clone()]);
        for t in &tau {
            for (max, v) in self.q.max.iter_mut().zip(t) {
                *max = max.max(v.abs());
            }
        }
        self.tau.extend(tau);
        self.stage = if range.end == self.n_samples {
            Stage::Rows { next: 0 }
        } else {
            Stage::Torques { next: range.end }
        };
        range.len() * COST_TORQUES
    }

    /// The design rows of the next samples (eq. 4 or 9).
    fn rows(&mut self, samples: &[Sample], next: usize, budget: usize) -> usize {
        let range = self.items(next, COST_ROWS, budget);
        for (s, t) in samples[range.clone()].iter().zip(&self.tau[range.clone()]) {
            push_sample_rows(self.param, &self.basis, s, *t, &self.q, &mut self.problems);
        }
        if range.end == self.n_samples {
            self.end_rows();
        } else {
            self.stage = Stage::Rows { next: range.end };
        }
        range.len() * COST_ROWS
    }

    /// One RLS packet of the current problem, or the move to the next problem
    /// (and after the last, to the error pass with the solved policy).
    fn rls_packet(&mut self) -> Result<usize, FitError> {
        let Stage::Rls {
            problem,
            next,
            rls,
            lambda,
            weights,
        } = &mut self.stage
        else {
            return Ok(0);
        };
        let Some(rows) = self.problems.get_mut(*problem) else {
            let weights = std::mem::take(weights);
            let policy = Policy::new(self.param, self.basis.clone(), weights)?;
            self.problems = Vec::new();
            self.stage = Stage::Errors {
                policy,
                next: 0,
                sq: [0.0; 2],
            };
            return Ok(0);
        };
        if *next >= rows.len() {
            // This problem is solved: keep its weights, free its rows.
            let solved = std::mem::replace(rls, Rls::new(self.basis.len(), *lambda));
            weights.extend(solved.into_weights());
            *rows = Vec::new();
            (*problem, *next) = (*problem + 1, 0);
            return Ok(0);
        }
        let end = next.saturating_add(PACKET_ROWS).min(rows.len());
        let packet = &mut rows[*next..end];
        rls.packet(packet)?;
        // Free the packet's entries now, not all rows in one slice.
        packet.iter_mut().for_each(|r| r.entries = Vec::new());
        *next += packet.len();
        Ok(packet.len() * COST_RLS_ROW)
    }

    /// The fitted torque's squared error at the next samples; the report after the last.
    fn errors(&mut self, samples: &[Sample], next: usize, budget: usize) -> usize {
        let range = self.items(next, COST_ERROR, budget);
        let n = self.n_samples;
        let Stage::Errors { policy, next, sq } = &mut self.stage else {
            return 0;
        };
        for (s, t) in samples[range.clone()].iter().zip(&self.tau[range.clone()]) {
            let fit = policy.torque(s.q);
            for k in 0..2 {
                sq[k] += (fit[k] - t[k]).powi(2);
            }
        }
        *next = range.end;
        if range.end == n {
            let report = FitReport {
                policy: policy.clone(),
                n_samples: n,
                rms_error: sq.map(|v| (v / n as f64).sqrt()),
            };
            self.finish(Ok(report));
        }
        range.len() * COST_ERROR
    }

    /// After the last sample's rows: the PF gauge row, λ, and the rows that
    /// fell outside every support counted as done.
    fn end_rows(&mut self) {
        push_gauge_row(self.param, &self.basis, &mut self.problems);
        let built: usize = self.problems.iter().map(Vec::len).sum();
        let skipped = self.row_bound.saturating_sub(built) * COST_RLS_ROW;
        self.done = self.done.saturating_add(skipped).min(self.total);
        // λ = 0.1·min(q) over all problems (Algorithm 1); 0.1·x is monotone in x,
        // so the least per-problem λ is 0.1 times the least q, to the bit.
        let lambda = self
            .problems
            .iter()
            .map(|rows| initial_lambda(rows))
            .fold(initial_lambda(&[]), f64::min);
        self.stage = Stage::Rls {
            problem: 0,
            next: 0,
            rls: Rls::new(self.basis.len(), lambda),
            lambda,
            weights: Vec::with_capacity(self.param.n_weights(self.basis.len())),
        };
    }
}

/// Work units a fit's [`Job::step`] does between looks at its budget (about
/// a millisecond: a tenth of an RLS packet, or some hundreds of samples).
pub const UNITS_PER_CHECK: usize = 4096;

impl Job for PolicyFit {
    type Input<'a> = &'a TrainingData;
    type Output = Result<FitReport, FitError>;

    /// Slices of [`UNITS_PER_CHECK`] units until done or `budget` runs out.
    fn step(&mut self, data: &TrainingData, budget: &Budget) -> Progress<Self::Output> {
        step_units(budget, || self.advance(data, UNITS_PER_CHECK))
    }
}
