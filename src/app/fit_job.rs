//! Fitting the initial policy in slices (thesis Section 2, Section 4.2): the
//! basin scan of the reference walker advances a few dozen initial conditions
//! per frame, then the least-squares fit runs once for the target model.
//!
//! The scanned training data does not depend on the case or the form, so it
//! is kept and later fits skip the scan.

use crate::control::Param;
use crate::control::initial::{FitReport, FitSettings, TrainingData, fit_policy};
use crate::control::training::BasinScan;
use crate::model::SwmParams;

/// Initial conditions scanned per frame (each is a 10-step passive walk).
pub const SCAN_PER_FRAME: usize = 24;

/// A fit in progress.
#[derive(Debug)]
pub struct FitJob {
    target: SwmParams,
    param: Param,
    scan: Option<(BasinScan, Vec<[f64; 2]>)>,
    progress: (usize, usize),
}

/// What a frame of fitting produced.
#[derive(Debug)]
pub enum FitStep {
    /// Still scanning (see [`FitJob::progress`]).
    Scanning,
    /// Finished: the fit (or why it failed), and the training data to keep.
    Done(Result<FitReport, String>, Option<TrainingData>),
}

impl FitJob {
    /// Starts a fit of `param` for `target`; scans unless `have_data`.
    pub fn start(target: SwmParams, param: Param, have_data: bool) -> Result<Self, String> {
        let scan = if have_data {
            None
        } else {
            Some(TrainingData::start()?)
        };
        Ok(Self {
            target,
            param,
            scan,
            progress: (0, 0),
        })
    }

    /// The initial conditions scanned so far, while the scan runs.
    pub fn scanned(&self) -> Option<&[crate::control::training::BasinPoint]> {
        self.scan.as_ref().map(|(scan, _)| scan.points())
    }

    /// Scan progress (done, total); (0, 0) before the first slice.
    pub fn progress(&self) -> (usize, usize) {
        self.progress
    }

    /// One frame's work. `data` is the kept training data, if any.
    pub fn step(&mut self, data: Option<&TrainingData>) -> FitStep {
        if let Some((scan, _)) = &mut self.scan {
            let (done, total) = scan.advance(SCAN_PER_FRAME);
            self.progress = (done, total);
            if done < total {
                return FitStep::Scanning;
            }
        }
        match self.scan.take() {
            Some((scan, reference_path)) => {
                // Copies instead of `BasinScan::finish`, which advances by
                // `usize::MAX` and overflows once the scan has been advanced.
                let data = TrainingData {
                    points: scan.points().to_vec(),
                    samples: scan.samples().to_vec(),
                    reference_path,
                };
                let fit = fit_policy(&data, &self.target, self.param, &FitSettings::default());
                FitStep::Done(fit, Some(data))
            }
            None => match data {
                Some(data) => FitStep::Done(
                    fit_policy(data, &self.target, self.param, &FitSettings::default()),
                    None,
                ),
                None => FitStep::Done(Err("no training data".into()), None),
            },
        }
    }
}
