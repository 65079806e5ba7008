//! The fit worker's side of a fit (thesis Section 4.2): it runs the page's
//! [`FitRequest`] as a [`LocalFit`] in slices, keeps the training data it
//! scans (later fits skip the scan, as in the page), and after each slice
//! says where it stands in a [`FitMessage`]. `web/worker_entry.rs` holds one
//! in each web worker; natively it stands in for a worker in tests.

use super::fit_message::{
    FitDone, FitMessage, FitOrder, FitRequest, FittedPolicy, ScanSummary, WirePoint,
};
use super::local_fit::LocalFit;
use crate::job::{Budget, Job, Progress};
use crate::synthesis::TrainingData;

/// A worker's slice of a fit, ms: the progress bar moves at this pace, and
/// a new request or a stop waits at most this long.
pub const FIT_SLICE_MS: f64 = 40.0;

/// A fit worker: its training data and the fit it runs.
#[derive(Debug, Default)]
pub struct FitWorker {
    training: Option<TrainingData>,
    running: Option<Running>,
}

#[derive(Debug)]
struct Running {
    generation: u32,
    order: FitOrder,
    /// The fit, or why it could not start (sent at the next step).
    fit: Result<LocalFit, String>,
    /// Scanned start states already sent.
    sent: usize,
}

impl FitWorker {
    /// Takes a [`FitRequest`] JSON: starts its fit (dropping any other) or
    /// stops the fit it names. An error says why the text is no request.
    pub fn request(&mut self, json: &str) -> Result<(), String> {
        let request: FitRequest =
            serde_json::from_str(json).map_err(|e| format!("bad fit request: {e}"))?;
        match request.fit {
            Some(order) => {
                let have_data = self.training.is_some();
                self.running = Some(Running {
                    generation: request.generation,
                    order,
                    fit: LocalFit::start(order.model, order.form, have_data),
                    sent: 0,
                });
            }
            None => {
                if self.running.as_ref().map(|r| r.generation) == Some(request.generation) {
                    self.running = None;
                }
            }
        }
        Ok(())
    }

    /// True while a fit runs.
    pub fn is_working(&self) -> bool {
        self.running.is_some()
    }

    /// True once the worker holds training data (its fits skip the scan).
    pub fn has_training_data(&self) -> bool {
        self.training.is_some()
    }

    /// Runs the fit until `budget` runs out; the [`FitMessage`] for the page
    /// (`None` without a fit).
    pub fn step(&mut self, budget: &Budget) -> Option<FitMessage> {
        let run = self.running.as_mut()?;
        let generation = run.generation;
        let fit = match &mut run.fit {
            Ok(fit) => fit,
            Err(e) => {
                let done = FitDone {
                    result: Err(e.clone()),
                    scanned: None,
                };
                self.running = None;
                return Some(finished(generation, Vec::new(), done));
            }
        };
        match fit.step(self.training.as_ref(), budget) {
            Progress::Working => {
                let scanned = fit.scanned().unwrap_or(&[]);
                let points = scanned.get(run.sent..).unwrap_or(&[]);
                run.sent = scanned.len();
                Some(FitMessage {
                    generation,
                    progress: fit.progress().0,
                    scanning: fit.is_scanning(),
                    points: points.iter().map(WirePoint::from).collect(),
                    done: None,
                })
            }
            Progress::Done((result, data)) => {
                let (sent, model) = (run.sent, run.order.model);
                self.running = None;
                let (points, scanned) = match &data {
                    Some(d) => (
                        d.points
                            .get(sent..)
                            .unwrap_or(&[])
                            .iter()
                            .map(WirePoint::from)
                            .collect(),
                        Some(ScanSummary {
                            points: d.points.len(),
                            reference_path: d.reference_path.clone(),
                        }),
                    ),
                    None => (Vec::new(), None),
                };
                if data.is_some() {
                    self.training = data;
                }
                let result = result.map(|r| FittedPolicy::of(&r, model));
                Some(finished(generation, points, FitDone { result, scanned }))
            }
        }
    }
}

fn finished(generation: u32, points: Vec<WirePoint>, done: FitDone) -> FitMessage {
    FitMessage {
        generation,
        progress: super::local_fit::PROGRESS_TOTAL,
        scanning: false,
        points,
        done: Some(done),
    }
}
