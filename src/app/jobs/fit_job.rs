//! Fitting the initial policy in slices (thesis Section 2, Section 4.2): the
//! basin scan of the reference walker advances a few dozen initial conditions
//! per frame, then the least-squares fit for the target model (inverse
//! dynamics, design rows, RLS packets, RMS error; Appendix C) advances a few
//! milliseconds of work per frame.
//!
//! The scanned training data does not depend on the case or the form, so it
//! is kept and later fits skip the scan.

use crate::control::PolicyForm;
use crate::model::SwmParams;
use crate::synthesis::sliced_fit::PolicyFit;
use crate::synthesis::training::{BasinPoint, BasinScan};
use crate::synthesis::{FitReport, FitSettings, TrainingData};

/// Initial conditions scanned per frame (each is a 10-step passive walk).
pub const SCAN_PER_FRAME: usize = 24;

/// Fit work units per slice: two RLS packets, a few ms of work. A frame runs
/// slices until [`FIT_FRAME_MS`] is spent (at least one).
pub const FIT_PER_FRAME: usize = 40_960;

/// Time a frame spends on the fit, ms (the learning slices' budget).
pub const FIT_FRAME_MS: f64 = super::frame_budget::FRAME_BUDGET_MS;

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

/// What a frame of fitting produced.
#[derive(Debug)]
pub enum FitStep {
    /// Still working: scanning, then fitting (see [`FitJob::progress`]).
    Working,
    /// Finished: the fit (or why it failed), and the training data to keep.
    Done(Result<FitReport, String>, Option<TrainingData>),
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

    /// One frame's work. `data` is the kept training data, if any; `now_ms`
    /// is a millisecond clock for the fit's time budget.
    pub fn step(&mut self, data: Option<&TrainingData>, now_ms: impl Fn() -> f64) -> FitStep {
        if let Some((scan, _)) = &mut self.scan {
            let (done, total) = scan.advance(SCAN_PER_FRAME);
            self.progress.0 = scaled(done, total, 0, self.fit_from);
            if done < total {
                return FitStep::Working;
            }
            if let Some((scan, reference_path)) = self.scan.take() {
                let (points, samples) = scan.finish();
                self.data = Some(TrainingData {
                    points,
                    samples,
                    reference_path,
                });
            }
            // The fit starts next frame.
            return FitStep::Working;
        }
        let Some(data) = self.data.as_ref().or(data) else {
            return FitStep::Done(Err("no training data".into()), None);
        };
        let fit = match &mut self.fit {
            Some(fit) => fit,
            None => {
                let settings = FitSettings::default();
                match PolicyFit::new(data, &self.target, self.param, &settings) {
                    Ok(fit) => self.fit.insert(fit),
                    Err(e) => return FitStep::Done(Err(e.to_string()), self.data.take()),
                }
            }
        };
        // Slices while another one still fits in the frame's time.
        let t0 = now_ms();
        let mut result = fit.advance(data, FIT_PER_FRAME);
        let mut last = now_ms();
        let mut slice = last - t0;
        while result.is_none() && (last - t0) + slice <= FIT_FRAME_MS {
            result = fit.advance(data, FIT_PER_FRAME);
            let now = now_ms();
            slice = now - last;
            last = now;
        }
        let (done, total) = fit.progress();
        self.progress.0 = scaled(done, total, self.fit_from, PROGRESS_TOTAL);
        match result {
            Some(result) => FitStep::Done(result.map_err(|e| e.to_string()), self.data.take()),
            None => FitStep::Working,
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
