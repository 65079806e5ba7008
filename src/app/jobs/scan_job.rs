//! The basin scan alone (thesis Section 4.2, Figure 2), a few dozen initial
//! conditions per frame, so the basin map fills in as the student watches;
//! its result is the training data every later fit reuses.

use crate::synthesis::TrainingData;
use crate::synthesis::training::{BasinPoint, BasinScan, ScanGrid};

/// Initial conditions scanned per frame (each is a 10-step passive walk).
const PER_FRAME: usize = 24;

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

    /// One frame's share; the training data once the scan is done.
    pub fn step(&mut self) -> Option<TrainingData> {
        let (done, total) = self.scan.as_mut()?.advance(PER_FRAME);
        if done < total {
            return None;
        }
        let (points, samples) = self.scan.take()?.finish();
        Some(TrainingData {
            points,
            samples,
            reference_path: std::mem::take(&mut self.reference_path),
        })
    }
}
