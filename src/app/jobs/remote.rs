//! The page's side of learning in web workers: sends each worker its setup,
//! tells them how far to run, and adopts into the page's own copy of the
//! trials each iteration worker 0 completed ([`crate::learn::split::Completed`]),
//! so the page's curves and policies are the same as when it learns by
//! itself, and it can go on alone from any of them. The page runs no episode.

use std::rc::Rc;

use super::worker_link::{WorkerLink, WorkerMessage};
use crate::learn::split_setup::{RunStart, SplitSetup};
use crate::learn::{IterReport, Power};

/// The page's time for adopting completed iterations per frame, ms; in
/// "learn fast, draw less" the page draws rarely and takes [`ADOPT_FAST_MS`].
const ADOPT_MS: f64 = 1.0;
/// The same in "learn fast, draw less", ms.
const ADOPT_FAST_MS: f64 = 40.0;
/// Iteration intervals kept for the median.
const TIMED: usize = 20;
/// How long the workers may take to load before the page learns by itself, ms.
pub(super) const START_LIMIT_MS: f64 = 15_000.0;

/// A learning run carried out by the page's workers.
pub struct Remote {
    pool: Rc<dyn WorkerLink>,
    /// Messages received and not yet folded in (oldest first).
    inbox: std::collections::VecDeque<super::worker_link::Incoming>,
    generation: u32,
    /// The setups, until they are sent (the workers may still be loading).
    setups: Option<Vec<String>>,
    target: usize,
    /// Time per iteration between worker 0's messages while it ran without pause, ms.
    intervals: Vec<f64>,
    /// Worker 0's time per iteration on its shares, ms, for the CPU cost per iteration.
    busy: Vec<f64>,
    /// Episodes completed by the last poll.
    last_episodes: usize,
    /// When the page first waited for the workers to load, ms.
    asked_ms: Option<f64>,
    /// Worker 0's wasm heap in use when it last sent iterations, bytes.
    heap_bytes: Option<usize>,
}

impl Remote {
    /// A run on the pool's workers, paused.
    pub fn new(pool: Rc<dyn WorkerLink>, start: &RunStart<'_>) -> Self {
        let generation = pool.next_generation();
        let count = pool.count();
        let setups = (0..count)
            .map(|k| SplitSetup::new(generation, k, count, start).to_json())
            .collect();
        Self {
            pool,
            inbox: std::collections::VecDeque::new(),
            generation,
            setups: Some(setups),
            target: 0,
            intervals: Vec::new(),
            busy: Vec::new(),
            last_episodes: 0,
            asked_ms: None,
            heap_bytes: None,
        }
    }

    /// Workers running the shares.
    pub fn workers(&self) -> usize {
        self.pool.count()
    }

    /// Lets the workers run up to `iteration` (0 pauses at the end of their current share).
    pub fn set_target(&mut self, iteration: usize) {
        if iteration != self.target {
            self.target = iteration;
            if self.setups.is_none() {
                self.pool.set_target(self.generation, iteration);
            }
        }
    }

    /// The iteration the workers may run to.
    pub fn target(&self) -> usize {
        self.target
    }

    /// True until the workers have their setups.
    pub fn is_starting(&self) -> bool {
        self.setups.is_some()
    }

    /// Sends the setups once the workers are ready, then adopts the
    /// iterations worker 0 completed, adding them to `done`. An
    /// error means the workers cannot go on (the page then learns by itself
    /// from where it is); `done` still holds what completed before it.
    /// `clock` is a millisecond clock (for the start-up time limit and the
    /// frame's time for adopting); `fast` is "learn fast, draw less".
    pub fn poll<T: AsMut<Power>>(
        &mut self,
        trials: &mut [T],
        clock: &impl Fn() -> f64,
        fast: bool,
        done: &mut Vec<(usize, IterReport)>,
    ) -> Result<(), String> {
        let now_ms = clock();
        self.last_episodes = 0;
        if let Some(why) = self.pool.failure() {
            // What arrived before the failure is kept: the page goes on from there.
            if self.setups.is_none() {
                self.receive_all(trials, done, f64::INFINITY, clock)?;
            }
            return Err(why);
        }
        if self.setups.is_some() {
            if !self.pool.is_ready() {
                let since = *self.asked_ms.get_or_insert(now_ms);
                if now_ms - since > START_LIMIT_MS {
                    return Err(format!("not ready after {:.0} s", START_LIMIT_MS / 1000.0));
                }
                return Ok(());
            }
            let setups = self.setups.take().unwrap_or_default();
            self.pool.setup(&setups)?;
            self.pool.set_target(self.generation, self.target);
        }
        let before = done.len();
        let budget = if fast { ADOPT_FAST_MS } else { ADOPT_MS };
        let result = self.receive_all(trials, done, now_ms + budget, clock);
        self.last_episodes = done[before..]
            .iter()
            .map(|(t, _)| trials[*t].as_mut().settings().batch + 1)
            .sum();
        result
    }

    /// Takes the workers' messages and adopts their completed iterations,
    /// oldest first, until `until_ms` ([`ADOPT_MS`] of the frame, or more in
    /// fast mode); the rest wait for the next frame, so a burst of completed
    /// iterations never holds up the drawing.
    fn receive_all<T: AsMut<Power>>(
        &mut self,
        trials: &mut [T],
        done: &mut Vec<(usize, IterReport)>,
        until_ms: f64,
        clock: &impl Fn() -> f64,
    ) -> Result<(), String> {
        self.inbox.extend(self.pool.drain());
        while let Some(m) = self.inbox.pop_front() {
            if clock() > until_ms {
                self.inbox.push_front(m);
                break;
            }
            let msg: WorkerMessage = serde_json::from_str(&m.json)
                .map_err(|e| format!("web worker {}: bad message: {e}", m.worker))?;
            if msg.generation != self.generation {
                continue;
            }
            if let Some(e) = msg.error {
                return Err(format!("web worker {}: {e}", m.worker));
            }
            self.heap_bytes = msg.heap_bytes.or(self.heap_bytes);
            let n = msg.completed.len().max(1) as f64;
            if let Some(dt) = m.interval_ms {
                push_capped(&mut self.intervals, dt / n);
            }
            push_capped(&mut self.busy, m.busy_ms / n);
            for c in msg.completed {
                done.push(c.adopt_into(trials).map_err(|e| e.to_string())?);
            }
        }
        Ok(())
    }

    /// Median wall time of one iteration while the workers run, ms: the
    /// interval between worker 0's completed iterations.
    pub fn iteration_ms(&self) -> Option<f64> {
        crate::math::stats::median(&self.intervals)
    }

    /// Worker time on one iteration, ms: worker 0's time on its share times
    /// the workers (with the update and the noise-free episode when its own
    /// share was the last of the batch, as with one worker).
    pub fn iteration_cpu_ms(&self) -> Option<f64> {
        (!self.busy.is_empty())
            .then(|| self.busy.iter().sum::<f64>() / self.busy.len() as f64 * self.workers() as f64)
    }

    /// Where learning runs and how fast, one line for the controls.
    pub fn pace(&self) -> String {
        let n = self.workers();
        let workers = if n == 1 {
            "1 web worker".to_owned()
        } else {
            format!("{n} web workers")
        };
        if self.is_starting() {
            return format!("starting {workers}…");
        }
        match (self.iteration_ms(), self.iteration_cpu_ms()) {
            (Some(wall), Some(cpu)) => {
                // Whole ms: a figure that changes every iteration cannot be read.
                format!("{workers}: {wall:.0} ms/iteration ({cpu:.0} ms CPU)")
            }
            _ => format!("in {workers}"),
        }
    }

    /// Worker 0's wasm heap in use when it last sent iterations, bytes.
    pub fn worker_heap_bytes(&self) -> Option<usize> {
        self.heap_bytes
    }

    /// Episodes the last poll completed.
    pub fn last_episodes(&self) -> usize {
        self.last_episodes
    }
}

impl Drop for Remote {
    /// Pauses the workers: a new run's setup replaces this one.
    fn drop(&mut self) {
        if self.setups.is_none() {
            self.pool.set_target(self.generation, 0);
        }
    }
}

fn push_capped(v: &mut Vec<f64>, x: f64) {
    if v.len() == TIMED {
        v.remove(0);
    }
    v.push(x);
}

impl std::fmt::Debug for Remote {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Remote")
            .field("workers", &self.pool.count())
            .field("generation", &self.generation)
            .field("target", &self.target)
            .finish()
    }
}
