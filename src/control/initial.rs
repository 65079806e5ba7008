//! The initial policy of Section 2 and 4.2: scan the reference basin, compute
//! inverse-dynamics torques for the target model, and fit either form.

use serde::{Deserialize, Serialize};

use crate::analysis::passive_gait;
use crate::control::Controller;
use crate::control::centers::{BasisSettings, select_centers};
use crate::control::fit::{self, Row, Weighting};
use crate::control::policy::{Param, Policy};
use crate::control::rbf::RbfBasis;
use crate::control::training::{BasinPoint, BasinScan, Sample, ScanGrid, inverse_dynamics_torques};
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
    let weight = |k: usize, t: f64| match weighting {
        None => 1.0,
        Some(w) => {
            let joint = if k == 0 { w.ankle } else { w.hip };
            joint
                * (1.0
                    - if max[k] > 0.0 {
                        w.torque * t.abs() / max[k]
                    } else {
                        0.0
                    })
        }
    };
    match param {
        Param::Unconstrained => (0..2)
            .map(|k| {
                samples
                    .iter()
                    .zip(tau)
                    .map(|(s, t)| Row {
                        entries: basis.normalized(s.q),
                        target: t[k],
                        weight: weight(k, t[k]),
                    })
                    .filter(|r| !r.entries.is_empty())
                    .collect()
            })
            .collect(),
        Param::Pf => {
            let mut rows = Vec::with_capacity(2 * samples.len() + 1);
            for (s, t) in samples.iter().zip(tau) {
                let g = basis.neg_gradient(s.q);
                if g.is_empty() {
                    continue;
                }
                for k in 0..2 {
                    rows.push(Row {
                        entries: g.iter().map(|&(j, v)| (j, v[k])).collect(),
                        target: t[k],
                        weight: weight(k, t[k]),
                    });
                }
            }
            // ψ is defined up to a constant (Σg = 1): fix it with Σw = N (listing line 40).
            let n = basis.len();
            rows.push(Row {
                entries: (0..n).map(|j| (j, 1.0)).collect(),
                target: n as f64,
                weight: 1.0,
            });
            vec![rows]
        }
    }
}

/// Fits `param` so that `target` follows the reference trajectories.
pub fn fit_policy(
    data: &TrainingData,
    target: &SwmParams,
    param: Param,
    settings: &FitSettings,
) -> Result<FitReport, String> {
    let model = Swm::new(*target).map_err(|e| e.to_string())?;
    if data.samples.is_empty() {
        return Err("no training samples: no scanned run converged".into());
    }
    let basis = basis_for(data, &settings.basis)?;
    let tau = inverse_dynamics_torques(&model, &data.samples);
    let problems = design_rows(param, &basis, &data.samples, &tau, settings.weighting);
    let lambda = problems
        .iter()
        .flatten()
        .map(|r| r.weight)
        .fold(1.0, f64::min)
        * 0.1;
    let mut weights = Vec::new();
    for rows in &problems {
        weights.extend(fit::rls(basis.len(), rows, lambda, PACKET_ROWS)?);
    }
    let policy = Policy::new(param, basis, weights)?;
    let mut sq = [0.0; 2];
    for (s, t) in data.samples.iter().zip(&tau) {
        let fit = policy.torque(s.q);
        for k in 0..2 {
            sq[k] += (fit[k] - t[k]).powi(2);
        }
    }
    let n = data.samples.len() as f64;
    Ok(FitReport {
        policy,
        n_samples: data.samples.len(),
        rms_error: sq.map(|v| (v / n).sqrt()),
    })
}
