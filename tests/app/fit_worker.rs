//! A fit in a web worker, natively: a fake [`WorkerLink`] runs the worker's
//! side ([`FitWorker`], as `web/worker_entry.rs` does) in slices, one per
//! page frame, and carries every message as JSON. The worker's fit is the
//! page's own to the bit, the basin plot fills from the worker's points, the
//! page keeps no samples, a refit skips the scan, and when the worker fails,
//! never loads or is not there, the page fits by itself.

use std::cell::{Cell, RefCell};
use std::rc::Rc;

use limit_cycle_lab::app::jobs::{FIT_SLICE_MS, FitWorker, Incoming, WorkerLink};
use limit_cycle_lab::app::lab::Lab;
use limit_cycle_lab::app::startup;
use limit_cycle_lab::app::state::{Action, Resources};
use limit_cycle_lab::control::{Policy, PolicyForm};
use limit_cycle_lab::job::Budget;
use limit_cycle_lab::synthesis::training::BasinPoint;

thread_local! {
    /// The page's clock, ms: still unless a test moves it.
    static PAGE_NOW: Cell<f64> = const { Cell::new(0.0) };
    /// The worker's clock, ms: 1 ms per reading, so a slice is 40 units of work.
    static WORKER_NOW: Cell<f64> = const { Cell::new(0.0) };
}

fn page_clock() -> f64 {
    PAGE_NOW.with(Cell::get)
}

fn worker_clock() -> f64 {
    WORKER_NOW.with(|t| {
        let now = t.get();
        t.set(now + 1.0);
        now
    })
}

/// How the fake worker behaves.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Behaviour {
    /// Loads and fits.
    Works,
    /// Fails after sending this many fit messages.
    FailsAfter(usize),
    /// Sends this many messages, then one that is no fit message.
    GarbleAfter(usize),
    /// Never loads.
    NeverReady,
    /// Failed before the fit.
    Failed,
}

/// One worker; each page frame that drains it lets it run one slice.
struct FakeWorker {
    behaviour: Behaviour,
    worker: RefCell<FitWorker>,
    generation: Cell<u32>,
    failure: RefCell<Option<String>>,
    requests: RefCell<Vec<String>>,
    sent: Cell<usize>,
}

impl FakeWorker {
    fn new(behaviour: Behaviour) -> Rc<Self> {
        let failure = (behaviour == Behaviour::Failed).then(|| "web worker 0: no wasm".to_string());
        Rc::new(Self {
            behaviour,
            worker: RefCell::new(FitWorker::default()),
            generation: Cell::new(0),
            failure: RefCell::new(failure),
            requests: RefCell::new(Vec::new()),
            sent: Cell::new(0),
        })
    }
}

impl WorkerLink for FakeWorker {
    fn count(&self) -> usize {
        1
    }
    fn is_ready(&self) -> bool {
        self.behaviour != Behaviour::NeverReady
    }
    fn failure(&self) -> Option<String> {
        self.failure.borrow().clone()
    }
    fn next_generation(&self) -> u32 {
        self.generation.set(self.generation.get() + 1);
        self.generation.get()
    }
    fn setup(&self, _setups: &[String]) -> Result<(), String> {
        Err("this fake only fits".into())
    }
    fn set_target(&self, _generation: u32, _iteration: usize) {}
    fn drain(&self) -> Vec<Incoming> {
        Vec::new()
    }
    fn fit(&self, request: &str) -> Result<(), String> {
        self.requests.borrow_mut().push(request.to_string());
        self.worker.borrow_mut().request(request)
    }
    fn drain_fit(&self) -> Vec<String> {
        if self.failure.borrow().is_some() {
            return Vec::new();
        }
        let sent = self.sent.get();
        match self.behaviour {
            Behaviour::FailsAfter(n) if sent >= n => {
                *self.failure.borrow_mut() = Some("web worker 0: out of memory".into());
                return Vec::new();
            }
            Behaviour::GarbleAfter(n) if sent >= n => return vec!["{\"generation\":".into()],
            _ => {}
        }
        let budget = Budget::from_now(worker_clock, FIT_SLICE_MS);
        let Some(msg) = self.worker.borrow_mut().step(&budget) else {
            return Vec::new();
        };
        self.sent.set(sent + 1);
        vec![serde_json::to_string(&msg).expect("a fit message serializes")]
    }
}

/// A lab in lab mode, with `workers` if any.
fn lab(workers: Option<Rc<FakeWorker>>) -> Lab {
    let (res, error) = Resources::new(page_clock);
    assert_eq!(error, None);
    let mut lab = Lab::new(res, error);
    lab.set_workers(workers.map(|w| w as Rc<dyn WorkerLink>));
    startup::start(&mut lab, None, "?mode=lab");
    lab
}

/// What a fit showed while it ran, frame by frame.
#[derive(Debug, Default)]
struct Seen {
    frames: usize,
    /// Frames in which the fit ran in a worker.
    in_worker: usize,
    /// The progress bar's readings.
    progress: Vec<usize>,
    /// Start states the basin plot had, each frame.
    scanned: Vec<usize>,
    /// Stages shown.
    stages: Vec<&'static str>,
}

/// Fits `form` (frames until the policy is on the walker; `step_ms` of page
/// time per frame) and returns what was shown.
fn fit(lab: &mut Lab, form: PolicyForm, step_ms: f64) -> Seen {
    lab.apply(Action::SetForm(form));
    lab.apply(Action::Fit);
    let mut seen = Seen::default();
    while let Some(job) = &lab.state.policy.fit {
        assert!(seen.frames < 2000, "the fit did not end: {seen:?}");
        seen.in_worker += job.workers();
        seen.progress.push(job.progress().0);
        seen.scanned.push(job.scanned().map_or(0, <[_]>::len));
        if seen.stages.last() != Some(&job.stage()) {
            seen.stages.push(job.stage());
        }
        PAGE_NOW.with(|t| t.set(t.get() + step_ms));
        lab.frame(1.0 / 60.0);
        seen.frames += 1;
    }
    assert_eq!(lab.state.notes.error, None, "the fit failed");
    seen
}

/// The walker's policy, as bits: weights and RBF centres.
fn bits(lab: &Lab) -> (PolicyForm, Vec<u64>, Vec<[u64; 2]>) {
    let p: &Policy = lab.state.walker.policy().expect("a fitted policy");
    let weights = p.weights().iter().map(|w| w.to_bits()).collect();
    let centers = (p.basis().centers().iter())
        .map(|c| [c[0].to_bits(), c[1].to_bits()])
        .collect();
    (p.form(), weights, centers)
}

fn point_bits(points: &[BasinPoint]) -> Vec<(u64, u64, String)> {
    (points.iter())
        .map(|p| {
            (
                p.theta.to_bits(),
                p.theta_dot.to_bits(),
                format!("{:?}", p.outcome),
            )
        })
        .collect()
}

fn page_points(lab: &Lab) -> Vec<(u64, u64, String)> {
    point_bits(&lab.res.training.as_ref().expect("training data").points)
}

#[test]
fn a_worker_fit_is_the_pages_fit_to_the_bit_and_a_refit_skips_the_scan() {
    let mut page = lab(None);
    let page_seen = fit(&mut page, PolicyForm::Pf, 0.0);
    assert_eq!(page_seen.in_worker, 0);
    let worker = FakeWorker::new(Behaviour::Works);
    let mut remote = lab(Some(worker.clone()));
    let seen = fit(&mut remote, PolicyForm::Pf, 0.0);

    assert_eq!(bits(&remote), bits(&page), "the worker's PF policy");
    assert_eq!(
        page_points(&remote),
        page_points(&page),
        "the basin's start states"
    );
    let kept = remote.res.training.as_ref().expect("training data");
    assert!(kept.samples.is_empty(), "the page holds no samples");
    assert_eq!(
        kept.reference_path,
        page.res.training.as_ref().expect("data").reference_path
    );
    assert_eq!(remote.state.policy.provenance, page.state.policy.provenance);
    assert!(
        worker.worker.borrow().has_training_data(),
        "the worker keeps its scan"
    );
    // The first frame chooses where the fit runs; every later one waits on the worker.
    assert_eq!(seen.in_worker, seen.frames - 1, "frames in the worker");
    assert!(
        seen.frames > 20,
        "the worker ran in slices: {} frames",
        seen.frames
    );
    assert!(
        seen.progress.windows(2).all(|w| w[0] <= w[1]),
        "{:?}",
        seen.progress
    );
    let moving = seen.progress.windows(2).filter(|w| w[0] < w[1]).count();
    assert!(moving > 10, "the bar moved in {moving} frames");
    let filling = seen.scanned.windows(2).filter(|w| w[0] < w[1]).count();
    assert!(
        filling > 10,
        "the basin filled in {filling} frames: {:?}",
        seen.scanned
    );
    assert!(seen.stages.contains(&"basin scan"), "{:?}", seen.stages);

    // A refit of another form: no scan, in the worker or the page.
    let page_refit = fit(&mut page, PolicyForm::Unconstrained, 0.0);
    let refit = fit(&mut remote, PolicyForm::Unconstrained, 0.0);
    assert_eq!(
        bits(&remote),
        bits(&page),
        "the worker's unconstrained policy"
    );
    assert!(!refit.stages.contains(&"basin scan"), "{:?}", refit.stages);
    assert!(!page_refit.stages.contains(&"basin scan"));
    assert_eq!(refit.in_worker, refit.frames - 1);
    assert_eq!(worker.requests.borrow().len(), 2, "one request per fit");
    assert!(
        remote
            .res
            .training
            .as_ref()
            .is_some_and(|t| t.samples.is_empty()),
        "still no samples in the page"
    );
}

/// The page's own PF fit on a fresh lab.
fn page_fit() -> (PolicyForm, Vec<u64>, Vec<[u64; 2]>) {
    let mut page = lab(None);
    fit(&mut page, PolicyForm::Pf, 0.0);
    bits(&page)
}

#[test]
fn without_a_working_worker_the_page_fits_by_itself() {
    let reference = page_fit();
    for behaviour in [
        Behaviour::Failed,
        Behaviour::FailsAfter(5),
        Behaviour::GarbleAfter(5),
        Behaviour::NeverReady,
    ] {
        let worker = FakeWorker::new(behaviour);
        let mut lab = lab(Some(worker.clone()));
        let seen = fit(&mut lab, PolicyForm::Pf, 1000.0);
        assert_eq!(bits(&lab), reference, "{behaviour:?}");
        let samples = lab.res.training.as_ref().map_or(0, |t| t.samples.len());
        assert!(samples > 0, "{behaviour:?}: the page scanned for itself");
        let note = lab.state.policy.fit_note.clone().unwrap_or_default();
        match behaviour {
            Behaviour::Failed => {
                assert_eq!(seen.in_worker, 0, "{behaviour:?}");
                assert!(worker.requests.borrow().is_empty(), "{behaviour:?}");
            }
            _ => {
                assert!(seen.in_worker > 0, "{behaviour:?}");
                assert!(
                    note.contains("the page fitted by itself"),
                    "{behaviour:?}: {note}"
                );
            }
        }
        if let Behaviour::FailsAfter(n) | Behaviour::GarbleAfter(n) = behaviour {
            assert_eq!(worker.sent.get(), n, "{behaviour:?}");
        }
    }
}
