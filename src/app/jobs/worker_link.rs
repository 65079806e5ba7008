//! What learning and the fit need from the page's web workers, as a trait
//! the web glue implements (`web::worker_pool`), so the learning and fit jobs
//! run and are tested natively without a browser. Each worker runs a share of
//! every PoWER batch ([`crate::learn::split`]) and sends it to the page and to
//! its peers; worker 0 also runs the page's fits ([`super::FitWorker`]).

use serde::{Deserialize, Serialize};

use crate::learn::split::{Completed, Share};

/// Most workers the page starts.
pub const MAX_WORKERS: usize = 8;

/// A message from a worker, as the page received it.
#[derive(Clone, Debug)]
pub struct Incoming {
    /// Which worker sent it.
    pub worker: usize,
    /// A [`WorkerMessage`] as JSON (completed iterations or an error).
    pub json: String,
    /// Time the worker spent on its shares of these iterations, ms.
    pub busy_ms: f64,
    /// Time since that worker's previous message, ms (`None` after a pause).
    pub interval_ms: Option<f64>,
}

/// What a worker sends to its peers (a share) and to the page (completed
/// iterations), as JSON.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WorkerMessage {
    /// The run (setup) it belongs to.
    pub generation: u32,
    /// The returns of a share, for the peers, or
    #[serde(default)]
    pub share: Option<Share>,
    /// the iterations worker 0 completed, oldest first, for the page, or
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub completed: Vec<Completed>,
    /// why the worker stopped.
    #[serde(default)]
    pub error: Option<String>,
    /// The sender's wasm heap in use with its completed iterations, bytes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heap_bytes: Option<usize>,
}

/// The page's pool of learning and fit workers.
pub trait WorkerLink {
    /// Workers in the pool.
    fn count(&self) -> usize;
    /// True once every worker has loaded the wasm module.
    fn is_ready(&self) -> bool;
    /// Why the pool cannot be used, if it cannot.
    fn failure(&self) -> Option<String>;
    /// A new run's number; messages of earlier runs carry older numbers.
    fn next_generation(&self) -> u32;
    /// Sends worker k its setup JSON `setups[k]`, connected to every other worker.
    fn setup(&self, setups: &[String]) -> Result<(), String>;
    /// Lets the workers run shares of run `generation` up to `iteration` (0 pauses).
    fn set_target(&self, generation: u32, iteration: usize);
    /// The learning messages received since the last call.
    fn drain(&self) -> Vec<Incoming>;
    /// Sends worker 0 a fit request (a [`super::FitRequest`] as JSON).
    fn fit(&self, request: &str) -> Result<(), String>;
    /// The fit messages ([`super::FitMessage`] JSON) received since the last call, oldest first.
    fn drain_fit(&self) -> Vec<String>;
}
