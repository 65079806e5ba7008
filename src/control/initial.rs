//! The initial policy of Section 2 and 4.2: scan the reference basin, compute
//! inverse-dynamics torques for the target model, and fit either form.

use serde::{Deserialize, Serialize};

use crate::analysis::passive_gait;
use crate::control::centers::{BasisSettings, select_centers};
use crate::control::fit::{Row, Weighting};
use crate::control::fit_steps::PolicyFit;
use crate::control::policy::{Param, Policy};
use crate::control::rbf::RbfBasis;
use crate::control::training::{BasinPoint, BasinScan, Sample, ScanGrid};
use crate::integrate::Tolerances;
use crate::model::{State, Swm, SwmParams};
use crate::sim::{StepOptions, StepOutcome, step};

/// Rows per RLS packet.
pub const PACKET_ROWS: usize = 1024;

/// Everything the fit depends on besides the target model.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FitSettings {
    /// Centres and support.
    pub basis: BasisSettings,
    /// `None`: unit weights, as the listing runs (`par.weightings = 0`).
    pub weighting: Option<Weighting>,
}

/// Training data shared by every case and form: the scanned basin and its samples.
#[derive(Clone, Debug)]
pub struct TrainingData {
    /// Every scanned initial condition.
    pub points: Vec<BasinPoint>,
    /// Samples of the converged runs.
    pub samples: Vec<Sample>,
    /// The reference limit-cycle step in (θ, φ), for centre selection and drawing.
    pub reference_path: Vec<[f64; 2]>,
}

impl TrainingData {
    /// Runs the whole scan on the reference model at thesis tolerances.
    pub fn generate() -> Result<Self, String> {
        let (job, path) = Self::start()?;
        let (points, samples) = job.finish();
        Ok(Self {
            points,
            samples,
            reference_path: path,
        })
    }

    /// A resumable scan plus the reference path, for callers that show progress.
    pub fn start() -> Result<(BasinScan, Vec<[f64; 2]>), String> {
        let reference = Swm::reference();
        let options = StepOptions::with_tolerances(Tolerances::THESIS);
        let gait = passive_gait(*reference.params(), options).map_err(|e| e.to_string())?;
        let path = reference_path(&reference, gait.state)?;
        Ok((
            BasinScan::new(
                reference,
                gait.state,
                ScanGrid::default(),
                Tolerances::THESIS,
            ),
            path,
        ))
    }

    /// Number of converged runs.
    pub fn n_converged(&self) -> usize {
        self.points
            .iter()
            .filter(|p| p.outcome == crate::control::training::BasinOutcome::Converged)
            .count()
    }
}

fn reference_path(reference: &Swm, start: State) -> Result<Vec<[f64; 2]>, String> {
    let options = StepOptions {
        sample_dt: Some(0.005),
        ..StepOptions::with_tolerances(Tolerances::THESIS)
    };
    match step(reference, &crate::control::Passive, start, &options).map_err(|e| e.to_string())? {
        StepOutcome::HeelStrike(hs) => Ok(hs
            .trajectory
            .unwrap_or_default()
            .iter()
            .map(|s| [s.state.theta, s.state.phi])
            .chain(std::iter::once([hs.end.theta, hs.end.phi]))
            .collect()),
        StepOutcome::Fall(f) => Err(format!("the reference gait fell ({})", f.reason.as_str())),
    }
}

/// A fitted policy and how well it fits.
#[derive(Clone, Debug)]
pub struct FitReport {
    /// The policy.
    pub policy: Policy,
    /// Training samples used.
    pub n_samples: usize,
    /// RMS of τ_fit − τ₀ over the samples, N·m, [ankle, hip].
    pub rms_error: [f64; 2],
}

/// Builds the RBF basis from the reference path.
pub fn basis_for(data: &TrainingData, settings: &BasisSettings) -> Result<RbfBasis, String> {
    RbfBasis::new(
        select_centers(&data.reference_path, settings.n_centers),
        settings.scale(),
    )
}

/// The design rows of one form, for torques `tau` at the training samples.
pub fn design_rows(
    param: Param,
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
    /// q of joint `k` (0 ankle, 1 hip) for torque `t`.
    fn q(&self, k: usize, t: f64) -> f64 {
        match self.weighting {
            None => 1.0,
            Some(w) => {
                let joint = if k == 0 { w.ankle } else { w.hip };
                let rel = if self.max[k] > 0.0 {
                    w.torque * t.abs() / self.max[k]
                } else {
                    0.0
                };
                joint * (1.0 - rel)
            }
        }
    }
}

/// One row list per least-squares problem: two for unconstrained (one per
/// joint), one for PF; room for `n` samples.
pub(crate) fn empty_problems(param: Param, n: usize) -> Vec<Vec<Row>> {
    match param {
        Param::Unconstrained => vec![Vec::with_capacity(n), Vec::with_capacity(n)],
        Param::Pf => vec![Vec::with_capacity(2 * n + 1)],
    }
}

/// Appends one sample's rows (none outside every support): G-row gᵀ per joint
/// (eq. 4), or −∂g/∂q per joint (eq. 9).
pub(crate) fn push_sample_rows(
    param: Param,
    basis: &RbfBasis,
    s: &Sample,
    t: [f64; 2],
    q: &RowWeights,
    problems: &mut [Vec<Row>],
) {
    match param {
        Param::Unconstrained => {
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
                weight: q.q(0, t[0]),
            });
            hip.push(Row {
                entries: g,
                target: t[1],
                weight: q.q(1, t[1]),
            });
        }
        Param::Pf => {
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
                    weight: q.q(k, t[k]),
                });
            }
        }
    }
}

/// PF only: ψ is defined up to a constant (Σg = 1), fixed by the row Σw = N
/// (listing line 40), last.
pub(crate) fn push_gauge_row(param: Param, basis: &RbfBasis, problems: &mut [Vec<Row>]) {
    if let (Param::Pf, Some(rows)) = (param, problems.first_mut()) {
        let n = basis.len();
        rows.push(Row {
            entries: (0..n).map(|j| (j, 1.0)).collect(),
            target: n as f64,
            weight: 1.0,
        });
    }
}

/// Fits `param` so that `target` follows the reference trajectories: a
/// [`PolicyFit`] run to the end in one call.
pub fn fit_policy(
    data: &TrainingData,
    target: &SwmParams,
    param: Param,
    settings: &FitSettings,
) -> Result<FitReport, String> {
    let mut fit = PolicyFit::new(data, target, param, settings)?;
    loop {
        if let Some(result) = fit.advance(data, usize::MAX) {
            return result;
        }
    }
}
