//! The page's side of a fit in a web worker: sends worker 0 the
//! [`FitRequest`] once the pool has loaded, and folds in the worker's
//! [`FitMessage`]s (its progress, the basin's start states as they are
//! scanned, and the fitted policy). The page does no fit work; an error
//! means the worker cannot fit, and the page then fits by itself.

use std::rc::Rc;

use super::fit_message::{FitDone, FitMessage, FitOrder, FitRequest};
use super::local_fit::PROGRESS_TOTAL;
use super::remote::START_LIMIT_MS;
use super::worker_link::WorkerLink;
use crate::synthesis::FitReport;
use crate::synthesis::training::BasinPoint;

/// A fit carried out by the pool's worker 0.
pub struct RemoteFit {
    pool: Rc<dyn WorkerLink>,
    generation: u32,
    order: FitOrder,
    /// True once the request is sent (the workers may still be loading).
    sent: bool,
    /// True once the worker's answer arrived.
    answered: bool,
    /// When the page first waited for the workers to load, ms.
    asked_ms: Option<f64>,
    progress: usize,
    scanning: bool,
    /// The start states the worker scanned so far, in scan order.
    points: Vec<BasinPoint>,
}

/// A fit the worker finished.
#[derive(Debug)]
pub struct RemoteDone {
    /// The fit, or why it failed (as the page's own fit would).
    pub report: Result<FitReport, String>,
    /// When the worker scanned: every start state and the reference step in (θ, φ).
    pub scanned: Option<(Vec<BasinPoint>, Vec<[f64; 2]>)>,
}

impl RemoteFit {
    /// A fit of `order` on the pool's worker 0 (the request goes at the first poll).
    pub fn new(pool: Rc<dyn WorkerLink>, order: FitOrder) -> Self {
        Self {
            generation: pool.next_generation(),
            pool,
            order,
            sent: false,
            answered: false,
            asked_ms: None,
            progress: 0,
            scanning: false,
            points: Vec::new(),
        }
    }

    /// True until the request is sent.
    pub fn is_starting(&self) -> bool {
        !self.sent
    }

    /// True while the worker scans the basin.
    pub fn is_scanning(&self) -> bool {
        self.scanning
    }

    /// Progress of the whole fit, of [`PROGRESS_TOTAL`].
    pub fn progress(&self) -> usize {
        self.progress
    }

    /// The start states the worker scanned so far.
    pub fn points(&self) -> &[BasinPoint] {
        &self.points
    }

    /// Sends the request once the workers are ready, then takes the worker's
    /// messages: the finished fit, or `None` while it runs. `now_ms` is the
    /// page's clock (for the start-up time limit). An error means the worker
    /// cannot fit (it failed, did not load, or sent what is no answer).
    pub fn poll(&mut self, now_ms: f64) -> Result<Option<RemoteDone>, String> {
        if let Some(why) = self.pool.failure() {
            return Err(why);
        }
        if !self.sent {
            if !self.pool.is_ready() {
                let since = *self.asked_ms.get_or_insert(now_ms);
                if now_ms - since > START_LIMIT_MS {
                    return Err(format!("not ready after {:.0} s", START_LIMIT_MS / 1000.0));
                }
                return Ok(None);
            }
            self.pool.fit(&self.request(Some(self.order)))?;
            self.sent = true;
        }
        for json in self.pool.drain_fit() {
            let msg: FitMessage = serde_json::from_str(&json)
                .map_err(|e| format!("web worker 0: bad fit message: {e}"))?;
            if msg.generation != self.generation {
                continue;
            }
            self.progress = msg.progress.min(PROGRESS_TOTAL);
            self.scanning = msg.scanning;
            self.points
                .extend(msg.points.into_iter().map(BasinPoint::from));
            if let Some(done) = msg.done {
                self.answered = true;
                return self.finish(done).map(Some);
            }
        }
        Ok(None)
    }

    fn request(&self, fit: Option<FitOrder>) -> String {
        let request = FitRequest {
            generation: self.generation,
            fit,
        };
        serde_json::to_string(&request).unwrap_or_default()
    }

    /// The worker's result, checked: every scanned start state arrived, and
    /// the policy file makes a policy.
    fn finish(&mut self, done: FitDone) -> Result<RemoteDone, String> {
        let scanned = match done.scanned {
            Some(summary) if summary.points != self.points.len() => {
                return Err(format!(
                    "web worker 0 scanned {} start states but sent {}",
                    summary.points,
                    self.points.len()
                ));
            }
            Some(summary) => Some((std::mem::take(&mut self.points), summary.reference_path)),
            None => None,
        };
        let report = match done.result {
            Ok(fitted) => Ok(fitted
                .into_report()
                .map_err(|e| format!("web worker 0 sent a bad policy: {e}"))?),
            Err(e) => Err(e),
        };
        Ok(RemoteDone { report, scanned })
    }
}

impl Drop for RemoteFit {
    /// Stops the worker's fit if it still runs: nobody waits for it.
    fn drop(&mut self) {
        if self.sent && !self.answered {
            let _ = self.pool.fit(&self.request(None));
        }
    }
}

impl std::fmt::Debug for RemoteFit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RemoteFit")
            .field("generation", &self.generation)
            .field("sent", &self.sent)
            .field("progress", &self.progress)
            .finish()
    }
}
