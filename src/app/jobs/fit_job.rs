//! A fit of the initial policy (thesis Section 2, Section 4.2), where it
//! runs: with web workers, in worker 0 ([`RemoteFit`]), so the page only
//! draws; without them, or once the worker cannot go on, in slices of the
//! page's frames ([`LocalFit`]), from what the page has. The core is
//! deterministic, so both give the same policy to the bit.
//!
//! Training data: the page keeps what a fit scanned so later fits skip the
//! scan. A worker keeps its own copy and sends the page only what the page
//! draws: the start states and the reference step, no samples. The page's own
//! fit scans again when it has no samples.

use std::rc::Rc;

use super::fit_message::FitOrder;
use super::local_fit::{LocalFit, PROGRESS_TOTAL};
use super::remote_fit::{RemoteDone, RemoteFit};
use super::worker_link::WorkerLink;
use crate::control::PolicyForm;
use crate::job::{Budget, Job, Progress};
use crate::model::SwmParams;
use crate::synthesis::training::BasinPoint;
use crate::synthesis::{FitReport, TrainingData};

/// What a fit reads each step.
#[derive(Clone, Copy)]
pub struct FitInput<'a> {
    /// The page's training data, if any (maybe without samples: see the module doc).
    pub data: Option<&'a TrainingData>,
    /// The page's web workers, if it has them.
    pub workers: Option<&'a Rc<dyn WorkerLink>>,
    /// The page's millisecond clock.
    pub clock: fn() -> f64,
}

/// A fit in progress.
#[derive(Debug)]
pub struct FitJob {
    target: SwmParams,
    form: PolicyForm,
    place: Place,
    /// Why the worker stopped, once it did.
    note: Option<String>,
}

#[derive(Debug)]
enum Place {
    /// Not stepped yet: where it runs is chosen at the first step.
    New,
    /// In the page's frames.
    Page(Box<LocalFit>),
    /// In worker 0; `show_scan`: the page had no start states to draw.
    Worker { fit: RemoteFit, show_scan: bool },
}

/// True if `data` holds the samples the page's own fit needs.
fn has_samples(data: Option<&TrainingData>) -> bool {
    data.is_some_and(|d| !d.samples.is_empty())
}

impl FitJob {
    /// A fit of `form` for `target`; it starts at its first step.
    pub fn start(target: SwmParams, form: PolicyForm) -> Self {
        Self {
            target,
            form,
            place: Place::New,
            note: None,
        }
    }

    /// The initial conditions this job scanned so far (also while it fits).
    pub fn scanned(&self) -> Option<&[BasinPoint]> {
        match &self.place {
            Place::New => None,
            Place::Page(fit) => fit.scanned(),
            Place::Worker { fit, show_scan } => {
                (*show_scan && !fit.points().is_empty()).then(|| fit.points())
            }
        }
    }

    /// What the job does now, for the progress bar.
    pub fn stage(&self) -> &'static str {
        match &self.place {
            Place::New => "starting",
            Place::Page(fit) => fit.stage(),
            Place::Worker { fit, .. } if fit.is_starting() => "starting the web worker",
            Place::Worker { fit, .. } if fit.is_scanning() => "basin scan",
            Place::Worker { .. } => "least-squares fit",
        }
    }

    /// Progress of the whole job, scan and fit: (done, [`PROGRESS_TOTAL`]).
    pub fn progress(&self) -> (usize, usize) {
        match &self.place {
            Place::New => (0, PROGRESS_TOTAL),
            Place::Page(fit) => fit.progress(),
            Place::Worker { fit, .. } => (fit.progress(), PROGRESS_TOTAL),
        }
    }

    /// Web workers running the fit (0: the page itself).
    pub fn workers(&self) -> usize {
        usize::from(matches!(self.place, Place::Worker { .. }))
    }

    /// Why the web worker stopped, if it did (the page then fitted by itself).
    pub fn note(&self) -> Option<&str> {
        self.note.as_deref()
    }

    /// The first step's choice: worker 0 if the pool has not failed.
    fn place_for(&self, input: &FitInput<'_>) -> Place {
        match input.workers.filter(|w| w.failure().is_none()) {
            Some(pool) => Place::Worker {
                fit: RemoteFit::new(
                    pool.clone(),
                    FitOrder {
                        model: self.target,
                        form: self.form,
                    },
                ),
                show_scan: input.data.is_none(),
            },
            None => Place::New,
        }
    }

    /// The worker's fit as the page's own would end: the training data the
    /// page keeps is the worker's scan without samples, if the page had none.
    fn from_worker(done: RemoteDone, show_scan: bool) -> <Self as Job>::Output {
        let data = done
            .scanned
            .filter(|_| show_scan)
            .map(|(points, reference_path)| TrainingData {
                points,
                samples: Vec::new(),
                reference_path,
            });
        (done.report, data)
    }
}

impl Job for FitJob {
    type Input<'a> = FitInput<'a>;
    /// The fit (or why it failed), and the training data this job scanned, to keep.
    type Output = (Result<FitReport, String>, Option<TrainingData>);

    /// In the worker: takes its messages. In the page: scans until `budget`
    /// runs out (the fit starts at the next step), then fits.
    fn step(&mut self, input: FitInput<'_>, budget: &Budget) -> Progress<Self::Output> {
        if matches!(self.place, Place::New) {
            self.place = self.place_for(&input);
        }
        if let Place::Worker { fit, show_scan } = &mut self.place {
            match fit.poll((input.clock)()) {
                Ok(None) => return Progress::Working,
                Ok(Some(done)) => return Progress::Done(Self::from_worker(done, *show_scan)),
                Err(why) => {
                    self.note = Some(format!(
                        "the web worker stopped ({why}); the page fitted by itself"
                    ));
                    self.place = Place::New;
                }
            }
        }
        if matches!(self.place, Place::New) {
            match LocalFit::start(self.target, self.form, has_samples(input.data)) {
                Ok(fit) => self.place = Place::Page(Box::new(fit)),
                Err(e) => return Progress::Done((Err(e), None)),
            }
        }
        match &mut self.place {
            Place::Page(fit) => fit.step(input.data, budget),
            _ => Progress::Working,
        }
    }
}
