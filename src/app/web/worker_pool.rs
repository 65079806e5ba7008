//! Web workers that run the page's learning and fits beside the drawing. Each
//! worker loads this same wasm module (the compiled `WebAssembly.Module`,
//! through the page's JS glue) in `web/learn_worker.js` and runs a share of
//! every PoWER batch ([`crate::learn::split`]); the workers send their shares
//! to each other over `MessageChannel`s, so no batch waits for the page's
//! frames. Worker 0 sends the page the iterations it completed
//! (`jobs::LearnJob` adopts them), and runs the page's fits
//! (`jobs::FitWorker`; the page's side is `jobs::FitJob`). Nothing here
//! touches the physics.

use std::cell::{Cell, RefCell};
use std::rc::Rc;

use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

use super::files::js_error;
use crate::app::jobs::{Incoming, MAX_WORKERS, WorkerLink};

/// The worker script, next to `index.html` (Trunk copies it from `web/`).
const SCRIPT: &str = "learn_worker.js";

#[derive(Debug, Default)]
struct Inbox {
    ready: usize,
    failure: Option<String>,
    messages: Vec<Incoming>,
    /// Worker 0's fit messages.
    fits: Vec<String>,
}

/// The page's workers.
pub struct WorkerPool {
    workers: Vec<web_sys::Worker>,
    inbox: Rc<RefCell<Inbox>>,
    generation: Cell<u32>,
    /// Wake the app on every share (off while it draws at a slower rate).
    wake_on_share: Rc<Cell<bool>>,
    _handlers: Vec<Closure<dyn FnMut(web_sys::MessageEvent)>>,
    _error_handlers: Vec<Closure<dyn FnMut(web_sys::Event)>>,
}

impl std::fmt::Debug for WorkerPool {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("WorkerPool")
            .field("workers", &self.workers.len())
            .field("inbox", &self.inbox)
            .finish()
    }
}

/// Workers to start when the URL does not say: one per core beyond the
/// page's own, at least one, at most four.
pub fn default_count() -> usize {
    let cores = web_sys::window().map_or(1.0, |w| w.navigator().hardware_concurrency());
    ((cores as usize).saturating_sub(1)).clamp(1, 4)
}

/// The URL of the page's wasm-bindgen glue (Trunk preloads it).
fn glue_url() -> Option<String> {
    let document = web_sys::window()?.document()?;
    let href = document
        .query_selector("link[rel=modulepreload]")
        .ok()??
        .get_attribute("href")?;
    let base = document.base_uri().ok()??;
    Some(web_sys::Url::new_with_base(&href, &base).ok()?.href())
}

fn set(target: &js_sys::Object, key: &str, value: &JsValue) {
    let _ = js_sys::Reflect::set(target, &JsValue::from_str(key), value);
}

fn get(target: &JsValue, key: &str) -> JsValue {
    js_sys::Reflect::get(target, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED)
}

impl WorkerPool {
    /// Starts `count` workers; `wake` is called when a message arrives (for
    /// shares only while [`set_wake_on_share`](Self::set_wake_on_share) is on).
    pub fn spawn(count: usize, wake: impl Fn() + Clone + 'static) -> Result<Self, String> {
        let glue = glue_url().ok_or("the page has no wasm-bindgen glue link")?;
        let options = web_sys::WorkerOptions::new();
        options.set_type(web_sys::WorkerType::Module);
        let inbox = Rc::new(RefCell::new(Inbox::default()));
        let wake_on_share = Rc::new(Cell::new(true));
        let mut pool = Self {
            workers: Vec::new(),
            inbox: inbox.clone(),
            generation: Cell::new(0),
            wake_on_share: wake_on_share.clone(),
            _handlers: Vec::new(),
            _error_handlers: Vec::new(),
        };
        for k in 0..count.clamp(1, MAX_WORKERS) {
            let worker = web_sys::Worker::new_with_options(SCRIPT, &options)
                .map_err(|e| format!("could not start a web worker: {}", js_error(&e)))?;
            let (inbox_m, wake_m, share_wakes) =
                (inbox.clone(), wake.clone(), wake_on_share.clone());
            let on_message = Closure::<dyn FnMut(_)>::new(move |e: web_sys::MessageEvent| {
                if !receive(&inbox_m, k, &e.data()) || share_wakes.get() {
                    wake_m();
                }
            });
            worker.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
            let (inbox_e, wake_e) = (inbox.clone(), wake.clone());
            let on_error = Closure::<dyn FnMut(_)>::new(move |_e: web_sys::Event| {
                inbox_e
                    .borrow_mut()
                    .failure
                    .get_or_insert_with(|| format!("web worker {k} failed to load {SCRIPT}"));
                wake_e();
            });
            worker.set_onerror(Some(on_error.as_ref().unchecked_ref()));
            // A message that cannot be cloned (e.g. the module) is a failure too.
            worker.set_onmessageerror(Some(on_error.as_ref().unchecked_ref()));
            let init = js_sys::Object::new();
            set(&init, "init", &JsValue::TRUE);
            set(&init, "glue", &JsValue::from_str(&glue));
            set(&init, "module", &wasm_bindgen::module());
            worker
                .post_message(&init)
                .map_err(|e| format!("web worker: {}", js_error(&e)))?;
            pool.workers.push(worker);
            pool._handlers.push(on_message);
            pool._error_handlers.push(on_error);
        }
        Ok(pool)
    }

    /// Whether a share wakes the app (off in "learn fast, draw less").
    pub fn set_wake_on_share(&self, wake: bool) {
        self.wake_on_share.set(wake);
    }
}

impl WorkerLink for WorkerPool {
    /// Workers in the pool.
    fn count(&self) -> usize {
        self.workers.len()
    }

    /// True once every worker has loaded the module.
    fn is_ready(&self) -> bool {
        self.inbox.borrow().ready == self.workers.len()
    }

    /// Why the pool cannot be used, if it cannot.
    fn failure(&self) -> Option<String> {
        self.inbox.borrow().failure.clone()
    }

    /// A new run's number; messages of earlier runs carry older numbers.
    fn next_generation(&self) -> u32 {
        self.generation.set(self.generation.get().wrapping_add(1));
        self.generation.get()
    }

    /// Sends worker k its setup JSON `setups[k]`, with a fresh port to every other worker.
    fn setup(&self, setups: &[String]) -> Result<(), String> {
        let n = self.workers.len();
        let ports: Vec<js_sys::Array> = (0..n).map(|_| js_sys::Array::new()).collect();
        for a in 0..n {
            for b in a + 1..n {
                let channel = web_sys::MessageChannel::new()
                    .map_err(|e| format!("MessageChannel: {}", js_error(&e)))?;
                ports[a].push(&channel.port1());
                ports[b].push(&channel.port2());
            }
        }
        for ((worker, setup), ports) in self.workers.iter().zip(setups).zip(&ports) {
            let msg = js_sys::Object::new();
            set(&msg, "setup", &JsValue::from_str(setup));
            set(&msg, "ports", ports);
            worker
                .post_message_with_transfer(&msg, ports)
                .map_err(|e| format!("web worker setup: {}", js_error(&e)))?;
        }
        Ok(())
    }

    /// Lets the workers run shares of run `generation`'s iterations up to
    /// `iteration` (0 pauses); a worker holding another run ignores it.
    fn set_target(&self, generation: u32, iteration: usize) {
        let msg = js_sys::Object::new();
        set(&msg, "target", &JsValue::from_f64(iteration as f64));
        set(
            &msg,
            "generation",
            &JsValue::from_f64(f64::from(generation)),
        );
        for w in &self.workers {
            let _ = w.post_message(&msg);
        }
    }

    /// The learning messages received since the last call.
    fn drain(&self) -> Vec<Incoming> {
        std::mem::take(&mut self.inbox.borrow_mut().messages)
    }

    /// Sends worker 0 a fit request.
    fn fit(&self, request: &str) -> Result<(), String> {
        let worker = self.workers.first().ok_or("the pool has no worker")?;
        let msg = js_sys::Object::new();
        set(&msg, "fit", &JsValue::from_str(request));
        worker
            .post_message(&msg)
            .map_err(|e| format!("web worker fit: {}", js_error(&e)))
    }

    /// Worker 0's fit messages since the last call.
    fn drain_fit(&self) -> Vec<String> {
        std::mem::take(&mut self.inbox.borrow_mut().fits)
    }
}

impl Drop for WorkerPool {
    fn drop(&mut self) {
        for w in &self.workers {
            // No handler may run once its closure is dropped.
            w.set_onmessage(None);
            w.set_onerror(None);
            w.set_onmessageerror(None);
            w.terminate();
        }
    }
}

/// Sorts one worker message into the inbox; true if it was a share (or a run's error).
/// A fit's progress wakes the page, whose bar shows it.
fn receive(inbox: &RefCell<Inbox>, worker: usize, data: &JsValue) -> bool {
    let mut inbox = inbox.borrow_mut();
    if get(data, "ready").is_truthy() {
        inbox.ready += 1;
    } else if let Some(why) = get(data, "failed").as_string() {
        inbox
            .failure
            .get_or_insert_with(|| format!("web worker {worker}: {why}"));
    } else if let Some(err) = get(data, "setup").as_string() {
        if !err.is_empty() {
            inbox
                .failure
                .get_or_insert_with(|| format!("web worker {worker} setup: {err}"));
        }
    } else if let Some(json) = get(data, "fit").as_string() {
        inbox.fits.push(json);
    } else if let Some(json) = get(data, "msg").as_string() {
        let interval = get(data, "interval").as_f64().filter(|v| *v >= 0.0);
        inbox.messages.push(Incoming {
            worker,
            json,
            busy_ms: get(data, "busy").as_f64().unwrap_or(0.0),
            interval_ms: interval,
        });
        return true;
    }
    false
}
