//! The design rows of the least-squares fit (Section 2, Appendix C): one row
//! per sample and joint, gᵀ (eq. 4) or −∂g/∂q (eq. 9), with the listing's
//! optional row weights, and the PF gauge row Σw = N.

use crate::control::policy::PolicyForm;
use crate::control::rbf::RbfBasis;
use crate::synthesis::least_squares::{Row, Weighting};
use crate::synthesis::training::Sample;

/// Rows per RLS packet.
pub const PACKET_ROWS: usize = 1024;

/// The design rows of one form, for torques `tau` at the training samples.
pub fn design_rows(
    param: PolicyForm,
    basis: &RbfBasis,
    samples: &[Sample],
    tau: &[[f64; 2]],
    weighting: Option<Weighting>,
) -> Vec<Vec<Row>> {
    let max = [0, 1].map(|k| tau.iter().map(|t| t[k].abs()).fold(0.0, f64::max));
    let q = RowWeights { max, weighting };
    let mut problems = empty_problems(param, samples.len());
    for (s, t) in samples.iter().zip(tau) {
        push_sample_rows(param, basis, s, *t, &q, &mut problems);
    }
    push_gauge_row(param, basis, &mut problems);
    problems
}

/// Row weights q: unit, or the listing's weighting given max|τ| per joint.
#[derive(Clone, Copy, Debug)]
pub(crate) struct RowWeights {
    /// max |τ₀| over the samples, [ankle, hip].
    pub max: [f64; 2],
    /// `None`: unit weights.
    pub weighting: Option<Weighting>,
}

impl RowWeights {
    /// q of joint `k` (0 ankle, 1 hip) for torque `t` at sample `s`.
    fn q(&self, k: usize, t: f64, s: &Sample) -> f64 {
        match self.weighting {
            None => 1.0,
            Some(w) => {
                let joint = if k == 0 { w.ankle } else { w.hip };
                let rel = if self.max[k] > 0.0 {
                    w.torque * t.abs() / self.max[k]
                } else {
                    0.0
                };
                let block = if s.on_cycle() {
                    w.cycle_samples
                } else {
                    w.transient_samples
                };
                block * joint * (1.0 - rel)
            }
        }
    }
}

/// One row list per least-squares problem: two for unconstrained (one per
/// joint), one for PF; room for `n` samples.
pub(crate) fn empty_problems(param: PolicyForm, n: usize) -> Vec<Vec<Row>> {
    match param {
        PolicyForm::Unconstrained => vec![Vec::with_capacity(n), Vec::with_capacity(n)],
        PolicyForm::Pf => vec![Vec::with_capacity(2 * n + 1)],
    }
}

/// Appends one sample's rows (none outside every support): G-row gᵀ per joint
/// (eq. 4), or −∂g/∂q per joint (eq. 9).
pub(crate) fn push_sample_rows(
    param: PolicyForm,
    basis: &RbfBasis,
    s: &Sample,
    t: [f64; 2],
    q: &RowWeights,
    problems: &mut [Vec<Row>],
) {
    match param {
        PolicyForm::Unconstrained => {
            let g = basis.normalized(s.q);
            let [ankle, hip, ..] = problems else {
                return;
            };
            if g.is_empty() {
                return;
            }
            ankle.push(Row {
                entries: g.clone(),
                target: t[0],
                weight: q.q(0, t[0], s),
            });
            hip.push(Row {
                entries: g,
                target: t[1],
                weight: q.q(1, t[1], s),
            });
        }
        PolicyForm::Pf => {
            let g = basis.neg_gradient(s.q);
            let Some(rows) = problems.first_mut() else {
                return;
            };
            if g.is_empty() {
                return;
            }
            for k in 0..2 {
                rows.push(Row {
                    entries: g.iter().map(|&(j, v)| (j, v[k])).collect(),
                    target: t[k],
                    weight: q.q(k, t[k], s),
                });
            }
        }
    }
}

/// PF only: ψ is defined up to a constant (Σg = 1), fixed by the row Σw = N
/// (listing line 40), last.
pub(crate) fn push_gauge_row(param: PolicyForm, basis: &RbfBasis, problems: &mut [Vec<Row>]) {
    if let (PolicyForm::Pf, Some(rows)) = (param, problems.first_mut()) {
        let n = basis.len();
        rows.push(Row {
            entries: (0..n).map(|j| (j, 1.0)).collect(),
            target: n as f64,
            weight: 1.0,
        });
    }
}
