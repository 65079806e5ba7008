//! The basin scan alone (thesis Section 4.2, Figure 2), a [`Job`] stepped
//! within each frame's budget, so the basin map fills in as the student watches;
//! its result is the training data every later fit reuses.

use crate::job::{Budget, Job, Progress};
use crate::synthesis::TrainingData;
use crate::synthesis::training::{BasinPoint, BasinScan, ScanGrid};

/// A scan in progress.
#[derive(Debug)]
pub struct ScanJob {
    /// `None` once finished.
    scan: Option<BasinScan>,
    reference_path: Vec<[f64; 2]>,
}

impl ScanJob {
    /// Starts the scan of the reference walker's basin.
    pub fn start() -> Result<Self, String> {
        let (scan, reference_path) = TrainingData::start().map_err(|e| e.to_string())?;
        Ok(Self {
            scan: Some(scan),
            reference_path,
        })
    }

    /// Start states scanned and to scan.
    pub fn progress(&self) -> (usize, usize) {
        (self.scanned().len(), ScanGrid::default().len())
    }

    /// The initial conditions scanned so far.
    pub fn scanned(&self) -> &[BasinPoint] {
        self.scan.as_ref().map_or(&[], BasinScan::points)
    }
}

impl Job for ScanJob {
    type Input<'a> = ();
    /// The training data (once; a finished scan steps to an empty one).
    type Output = TrainingData;

    /// Start states until `budget` runs out (at least one).
    fn step(&mut self, (): (), budget: &Budget) -> Progress<TrainingData> {
        if let Some(scan) = &mut self.scan
            && scan.step((), budget).is_working()
        {
            return Progress::Working;
        }
        let (points, samples) = self.scan.take().map(BasinScan::finish).unwrap_or_default();
        Progress::Done(TrainingData {
            points,
            samples,
            reference_path: std::mem::take(&mut self.reference_path),
        })
    }
}
