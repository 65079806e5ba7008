//! Fitting the initial policy in slices (thesis Section 2, Section 4.2): the
//! basin scan of the reference walker, then the least-squares fit for the
//! target model (inverse dynamics, design rows, RLS packets, RMS error;
//! Appendix C), each a [`Job`] stepped within a frame's budget.
//!
//! The scanned training data does not depend on the case or the form, so it
//! is kept and later fits skip the scan.

use crate::control::PolicyForm;
use crate::job::{Budget, Job, Progress};
use crate::model::SwmParams;
use crate::synthesis::sliced_fit::PolicyFit;
use crate::synthesis::training::{BasinPoint, BasinScan, ScanGrid};
use crate::synthesis::{FitReport, FitSettings, TrainingData};

/// [`FitJob::progress`] counts to this (per mille of the whole job).
pub const PROGRESS_TOTAL: usize = 1000;

/// The scan's share of [`PROGRESS_TOTAL`] when the job scans: its 54 frames
/// against the fit's ~150.
const SCAN_SHARE: usize = 250;

/// A fit in progress.
#[derive(Debug)]
pub struct FitJob {
    target: SwmParams,
    param: PolicyForm,
    scan: Option<(BasinScan, Vec<[f64; 2]>)>,
    /// The data this job scanned, handed over with the result.
    data: Option<TrainingData>,
    /// Started on the first frame after the scan (or the first frame).
    fit: Option<PolicyFit>,
    /// Where the fit's part of the progress starts.
    fit_from: usize,
    progress: (usize, usize),
}

impl FitJob {
    /// Starts a fit of `param` for `target`; scans unless `have_data`.
    pub fn start(target: SwmParams, param: PolicyForm, have_data: bool) -> Result<Self, String> {
        let scan = if have_data {
            None
        } else {
            Some(TrainingData::start().map_err(|e| e.to_string())?)
        };
        Ok(Self {
            target,
            param,
            fit_from: if scan.is_some() { SCAN_SHARE } else { 0 },
            scan,
            data: None,
            fit: None,
            progress: (0, PROGRESS_TOTAL),
        })
    }

    /// The initial conditions this job scanned so far (also while it fits).
    pub fn scanned(&self) -> Option<&[BasinPoint]> {
        match (&self.scan, &self.data) {
            (Some((scan, _)), _) => Some(scan.points()),
            (None, Some(data)) => Some(&data.points),
            (None, None) => None,
        }
    }

    /// What the job does now, for the progress bar.
    pub fn stage(&self) -> &'static str {
        if self.scan.is_some() {
            "basin scan"
        } else {
            "least-squares fit"
        }
    }

    /// Progress of the whole job, scan and fit: (done, [`PROGRESS_TOTAL`]).
    pub fn progress(&self) -> (usize, usize) {
        self.progress
    }

    /// The scan's share of a step: its data once the scan is done.
    fn scan_step(&mut self, budget: &Budget) -> Progress<()> {
        let Some((scan, _)) = &mut self.scan else {
            return Progress::Done(());
        };
        let scanned = scan.step((), budget);
        let (done, total) = (scan.points().len(), ScanGrid::default().len());
        self.progress.0 = scaled(done, total, 0, self.fit_from);
        if scanned.is_working() {
            return Progress::Working;
        }
        if let Some((scan, reference_path)) = self.scan.take() {
            let (points, samples) = scan.finish();
            self.data = Some(TrainingData {
                points,
                samples,
                reference_path,
            });
        }
        Progress::Done(())
    }
}

impl Job for FitJob {
    /// The kept training data, if any.
    type Input<'a> = Option<&'a TrainingData>;
    /// The fit (or why it failed), and the training data this job scanned, to keep.
    type Output = (Result<FitReport, String>, Option<TrainingData>);

    /// Scans until `budget` runs out (the fit starts at the next step), then fits.
    fn step(&mut self, data: Option<&TrainingData>, budget: &Budget) -> Progress<Self::Output> {
        if self.scan.is_some() {
            // The fit starts at the next step.
            let _ = self.scan_step(budget);
            return Progress::Working;
        }
        let Some(data) = self.data.as_ref().or(data) else {
            return Progress::Done((Err("no training data".into()), None));
        };
        let fit = match &mut self.fit {
            Some(fit) => fit,
            None => {
                let settings = FitSettings::default();
                match PolicyFit::new(data, &self.target, self.param, &settings) {
                    Ok(fit) => self.fit.insert(fit),
                    Err(e) => return Progress::Done((Err(e.to_string()), self.data.take())),
                }
            }
        };
        let result = fit.step(data, budget);
        let (done, total) = fit.progress();
        self.progress.0 = scaled(done, total, self.fit_from, PROGRESS_TOTAL);
        match result {
            Progress::Done(r) => Progress::Done((r.map_err(|e| e.to_string()), self.data.take())),
            Progress::Working => Progress::Working,
        }
    }
}

/// `done` of `total` mapped onto `from..to`.
fn scaled(done: usize, total: usize, from: usize, to: usize) -> usize {
    if total == 0 {
        return from;
    }
    let f = (done as f64 / total as f64).clamp(0.0, 1.0);
    from + (f * (to - from) as f64) as usize
}
