//! The training data shared by every case and form (Section 4.2): the scanned
//! basin of the reference walker, the samples of its converged runs, and the
//! reference limit-cycle step that places the RBF centres.

use crate::gait::{GaitError, passive_gait};
use crate::integrate::Tolerances;
use crate::model::{State, Swm};
use crate::sim::{Passive, SimError, StepOptions, StepOutcome, step};
use crate::synthesis::training::{BasinOutcome, BasinPoint, BasinScan, Sample, ScanGrid};

/// Why the training data could not be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TrainingError {
    /// The reference model's passive gait was not found.
    #[error(transparent)]
    Gait(#[from] GaitError),
    /// The reference step could not be simulated.
    #[error(transparent)]
    Sim(#[from] SimError),
    /// The reference gait fell (the reason) on its sampled step.
    #[error("the reference gait fell ({0})")]
    ReferenceFell(&'static str),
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
    /// Runs the whole scan of Section 4.2 (1281 initial conditions of 10
    /// steps each) on the reference model at thesis tolerances.
    pub fn generate() -> Result<Self, TrainingError> {
        Self::generate_with(ScanGrid::default())
    }

    /// [`generate`](Self::generate) on another grid of initial conditions.
    pub fn generate_with(grid: ScanGrid) -> Result<Self, TrainingError> {
        let (job, path) = Self::start_with(grid)?;
        let (points, samples) = job.finish();
        Ok(Self {
            points,
            samples,
            reference_path: path,
        })
    }

    /// A resumable scan plus the reference path, for callers that show progress.
    pub fn start() -> Result<(BasinScan, Vec<[f64; 2]>), TrainingError> {
        Self::start_with(ScanGrid::default())
    }

    /// [`start`](Self::start) on another grid of initial conditions.
    pub fn start_with(grid: ScanGrid) -> Result<(BasinScan, Vec<[f64; 2]>), TrainingError> {
        let reference = Swm::reference();
        let options = StepOptions::with_tolerances(Tolerances::THESIS);
        let gait = passive_gait(*reference.params(), options)?;
        let path = reference_path(&reference, gait.state)?;
        Ok((
            BasinScan::new(reference, gait.state, grid, Tolerances::THESIS),
            path,
        ))
    }

    /// Number of converged runs.
    pub fn n_converged(&self) -> usize {
        self.points
            .iter()
            .filter(|p| p.outcome == BasinOutcome::Converged)
            .count()
    }
}

/// The reference step from `start` in (θ, φ), sampled every 5 ms, ending at heel strike.
fn reference_path(reference: &Swm, start: State) -> Result<Vec<[f64; 2]>, TrainingError> {
    let options = StepOptions {
        sample_dt: Some(0.005),
        ..StepOptions::with_tolerances(Tolerances::THESIS)
    };
    match step(reference, &Passive, start, &options)? {
        StepOutcome::HeelStrike(hs) => Ok(hs
            .trajectory
            .unwrap_or_default()
            .iter()
            .map(|s| [s.state.theta, s.state.phi])
            .chain(std::iter::once([hs.end.theta, hs.end.phi]))
            .collect()),
        StepOutcome::Fall(f) => Err(TrainingError::ReferenceFell(f.reason.as_str())),
    }
}
