//! The web worker's side of a split learning run and of a fit:
//! `web/learn_worker.js` loads this same wasm module in a worker and calls
//! these exports. Each worker instance holds one [`SplitRun`] and one
//! [`FitWorker`]; the page's side is [`super::worker_pool`].

use std::cell::RefCell;

use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

use crate::app::jobs::{FIT_SLICE_MS, FitWorker, WorkerMessage};
use crate::job::Budget;
use crate::learn::split::Share;
use crate::learn::split_run::SplitRun;
use crate::learn::split_setup::SplitSetup;

thread_local! {
    static RUN: RefCell<Option<(u32, SplitRun)>> = const { RefCell::new(None) };
    /// Why this worker's run cannot go on, for the page (the peers ignore errors).
    static FAILED: RefCell<Option<String>> = const { RefCell::new(None) };
    static FIT: RefCell<FitWorker> = RefCell::new(FitWorker::default());
    /// The worker's `performance` (a worker has no `window`).
    static PERFORMANCE: Option<web_sys::Performance> =
        js_sys::Reflect::get(&js_sys::global(), &JsValue::from_str("performance"))
            .ok()
            .and_then(|p| p.dyn_into().ok());
}

/// The worker's millisecond clock (`performance.now()`, else `Date.now()`).
fn worker_now_ms() -> f64 {
    PERFORMANCE.with(|p| {
        p.as_ref()
            .map_or_else(js_sys::Date::now, web_sys::Performance::now)
    })
}

/// Takes the page's fit request (a `FitRequest` JSON): "" or why it is none.
#[wasm_bindgen]
pub fn lcl_worker_fit(json: &str) -> String {
    FIT.with(|f| f.borrow_mut().request(json).err().unwrap_or_default())
}

/// Runs the fit for one slice: its `FitMessage` JSON for the page, or ""
/// when no fit runs.
#[wasm_bindgen]
pub fn lcl_worker_fit_step() -> String {
    let budget = Budget::from_now(worker_now_ms, FIT_SLICE_MS);
    FIT.with(|f| {
        (f.borrow_mut().step(&budget))
            .and_then(|m| serde_json::to_string(&m).ok())
            .unwrap_or_default()
    })
}

/// True while a fit runs (the worker steps it again).
#[wasm_bindgen]
pub fn lcl_worker_fit_busy() -> bool {
    FIT.with(|f| f.borrow().is_working())
}

fn reply(generation: u32, share: Option<Share>, error: Option<String>) -> String {
    message(WorkerMessage {
        generation,
        share,
        completed: Vec::new(),
        error,
        heap_bytes: None,
    })
}

fn message(m: WorkerMessage) -> String {
    serde_json::to_string(&m).unwrap_or_default()
}

/// Builds this worker's participant from a [`SplitSetup`] JSON; "" or an
/// error. Worker 0 keeps the iterations it completes for the page.
#[wasm_bindgen]
pub fn lcl_worker_setup(json: &str) -> String {
    match SplitSetup::build(json) {
        Ok((setup, mut run)) => {
            FAILED.with(|f| *f.borrow_mut() = None);
            if setup.index == 0 {
                run.report_completions();
            }
            RUN.with(|r| *r.borrow_mut() = Some((setup.generation, run)));
            String::new()
        }
        Err(e) => {
            RUN.with(|r| *r.borrow_mut() = None);
            e.to_string()
        }
    }
}

/// Runs shares of run `generation`'s iterations up to `iteration` (0 pauses
/// after the current share); ignored if this worker holds another run.
#[wasm_bindgen]
pub fn lcl_worker_target(generation: u32, iteration: usize) {
    RUN.with(|r| {
        if let Some((g, run)) = r.borrow_mut().as_mut()
            && *g == generation
        {
            run.set_target(iteration);
        }
    });
}

/// Runs this worker's next due share: its [`WorkerMessage`] JSON for the
/// peers, or "" when nothing is due. An error is kept for the page
/// ([`lcl_worker_completed`]).
#[wasm_bindgen]
pub fn lcl_worker_compute() -> String {
    RUN.with(|r| {
        let mut slot = r.borrow_mut();
        let Some((generation, run)) = slot.as_mut() else {
            return String::new();
        };
        match run.compute_next() {
            Ok(Some(share)) => reply(*generation, Some(share), None),
            Ok(None) => String::new(),
            Err(e) => {
                let why = reply(*generation, None, Some(e.to_string()));
                FAILED.with(|f| *f.borrow_mut() = Some(why));
                String::new()
            }
        }
    })
}

/// Records a peer's [`WorkerMessage`]: "" when done, or an error message JSON
/// for the page. Messages of other runs are ignored.
#[wasm_bindgen]
pub fn lcl_worker_receive(json: &str) -> String {
    RUN.with(|r| {
        let mut slot = r.borrow_mut();
        let Some((generation, run)) = slot.as_mut() else {
            return String::new();
        };
        let msg: WorkerMessage = match serde_json::from_str(json) {
            Ok(m) => m,
            Err(e) => return reply(*generation, None, Some(format!("bad peer message: {e}"))),
        };
        match msg.share {
            Some(share) if msg.generation == *generation => match run.receive(share) {
                Ok(_) => String::new(),
                Err(e) => reply(*generation, None, Some(e.to_string())),
            },
            _ => String::new(),
        }
    })
}

/// What the page should have since the last call, as a [`WorkerMessage`]
/// JSON: why this worker failed, or the iterations worker 0 completed; ""
/// when there is nothing (on the other workers, unless they failed).
#[wasm_bindgen]
pub fn lcl_worker_completed() -> String {
    if let Some(why) = FAILED.with(|f| f.borrow_mut().take()) {
        return why;
    }
    RUN.with(|r| {
        let mut slot = r.borrow_mut();
        let Some((generation, run)) = slot.as_mut() else {
            return String::new();
        };
        let completed = run.take_completed();
        if completed.is_empty() {
            return String::new();
        }
        message(WorkerMessage {
            generation: *generation,
            share: None,
            completed,
            error: None,
            heap_bytes: Some(super::heap::bytes_in_use()),
        })
    })
}
