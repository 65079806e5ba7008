//! A PoWER learning run of N seeded trials (thesis Section 3), a [`Job`]
//! stepped each frame for [`FrameBudget::learn_ms`]. With web workers
//! ([`Remote`]) the workers run the episodes and this job completes the same
//! iterations from their returns; if they fail, it goes on by itself from the
//! last complete iteration. The walker shows trial 0.

use std::rc::Rc;

use super::frame_budget::FrameBudget;
use super::remote::Remote;
use super::trial::{CurvePoint, Trial};
use super::trials::Trials;
use super::worker_link::WorkerLink;
use crate::control::Policy;
use crate::job::{Budget, Job, Progress};
use crate::learn::split_run::new_trials;
use crate::learn::split_setup::RunStart;
use crate::learn::{IterReport, Power, PowerSettings, TrialCurve};
use crate::model::Swm;

/// A learning run of one or more trials.
#[derive(Debug)]
pub struct LearnJob {
    trials: Trials,
    running: bool,
    /// How much learning each frame does.
    pub budget: FrameBudget,
    /// The workers running the episodes, if the page has them.
    remote: Option<Remote>,
    /// Why the workers stopped, once they did.
    note: Option<String>,
}

impl LearnJob {
    /// Starts `trials` PoWER trials on `model` from `initial` with `settings`,
    /// trial t with noise seed `seed + t` (runs each noise-free initial episode),
    /// on `workers` if given.
    pub fn new(
        model: Swm,
        initial: Policy,
        settings: PowerSettings,
        seed: u64,
        trials: usize,
        workers: Option<Rc<dyn WorkerLink>>,
    ) -> Result<Self, String> {
        let start = RunStart {
            model: &model,
            initial: &initial,
            settings,
            seed,
            trials: trials.max(1),
        };
        let remote = workers.map(|pool| Remote::new(pool, &start));
        let list = new_trials(model, &initial, settings, seed, start.trials)
            .map_err(|e| e.to_string())?
            .into_iter()
            .zip(0..)
            .map(|(power, t)| Trial::new(seed.wrapping_add(t), power))
            .collect();
        Ok(Self {
            trials: Trials::new(list),
            running: false,
            budget: FrameBudget::default(),
            remote,
            note: None,
        })
    }

    fn primary(&self) -> &Power {
        &self.trials.primary().power
    }

    /// True while learning runs frame by frame.
    pub fn is_running(&self) -> bool {
        self.running && !self.is_finished()
    }

    /// Starts or pauses.
    pub fn set_running(&mut self, running: bool) {
        self.running = running;
        let total = self.settings().iterations;
        if let Some(r) = &mut self.remote {
            r.set_target(if running { total } else { 0 });
        }
    }

    /// Notes the time since the previous frame began, ms: fast mode's
    /// budget follows the rest of the frame.
    pub fn note_interval(&mut self, interval_ms: Option<f64>) {
        if let Some(interval) = interval_ms
            && self.is_running()
        {
            self.budget.note_interval(interval);
        }
    }

    /// How long this frame may learn, ms.
    pub fn learn_ms(&self) -> f64 {
        self.budget.learn_ms()
    }

    /// A step on `clock` (ms) until `budget` runs out (at least one episode
    /// when running), across iteration ends (so that the fast mode's larger
    /// budget is spent); with workers, it takes the iterations they completed.
    fn step_on(&mut self, clock: fn() -> f64, budget: &Budget) -> Progress<Option<IterReport>> {
        if let Some(report) = self.poll_remote(&clock) {
            return Progress::Done(report);
        }
        if !self.is_running() {
            return Progress::Done(None);
        }
        let frame_start = clock();
        let (ran, primary) = self.trials.run(budget, &clock);
        self.budget.ran(clock() - frame_start, ran);
        match primary {
            Some(report) => Progress::Done(Some(report)),
            None => Progress::Working,
        }
    }

    /// Finishes trial 0's current iteration at once (the other trials catch
    /// up in [`frame`](Self::frame)); with workers, asks them for one more.
    pub fn one_iteration(&mut self, now_ms: impl Fn() -> f64) -> Option<IterReport> {
        let (done, total) = (self.primary().iteration(), self.settings().iterations);
        if let Some(r) = &mut self.remote {
            // The iteration arrives in a later frame; a second request before it asks for one more.
            let target = if r.target() > done {
                r.target() + 1
            } else {
                done + 1
            };
            r.set_target(target.min(total));
            return None;
        }
        self.trials.one_iteration(&now_ms)
    }

    /// With workers: the iterations they completed since the last frame.
    /// `None` without workers, or once they failed (the page then goes on by
    /// itself; the completed iterations are kept and the note says why).
    fn poll_remote(&mut self, clock: &impl Fn() -> f64) -> Option<Option<IterReport>> {
        let remote = self.remote.as_mut()?;
        let mut done = Vec::new();
        let fast = self.budget.fast;
        let result = remote.poll(&mut self.trials.list, clock, fast, &mut done);
        let mut primary = None;
        for (t, report) in done {
            if let Some(r) = self.trials.list[t].record(Some(report))
                && t == 0
            {
                primary = Some(r);
            }
        }
        match result {
            Ok(()) => Some(primary),
            Err(e) => {
                self.note = Some(format!(
                    "web workers stopped ({e}); learning goes on in the page"
                ));
                self.remote = None;
                // The page takes over now; its first report comes from its own slice.
                primary.map(Some)
            }
        }
    }

    /// True while there is work in flight (running, or a requested iteration
    /// the workers have not finished): the page keeps repainting.
    pub fn is_busy(&self) -> bool {
        let behind = self
            .trials
            .list
            .iter()
            .filter(|t| !t.power.is_finished())
            .map(|t| t.power.iteration())
            .min();
        self.is_running()
            || self
                .remote
                .as_ref()
                .zip(behind)
                .is_some_and(|(r, i)| r.target() > i)
    }

    /// Web workers running the episodes (0: the page itself).
    pub fn workers(&self) -> usize {
        self.remote.as_ref().map_or(0, Remote::workers)
    }

    /// Where and how fast learning runs, one line.
    pub fn pace(&self) -> String {
        match &self.remote {
            Some(r) => r.pace(),
            None => {
                let (episodes, ms) = self.load();
                format!("{episodes} episodes/frame ({ms:.1} ms)")
            }
        }
    }

    /// Why the workers stopped, if they did (learning then went on in the page).
    pub fn note(&self) -> Option<&str> {
        self.note.as_deref()
    }

    /// Trial 0's current mean policy.
    pub fn policy(&self) -> &Policy {
        self.primary().policy()
    }

    /// Trial 0's best policy and its noise-free return.
    pub fn best(&self) -> (&Policy, f64) {
        self.primary().best()
    }

    /// The model the run learns on.
    pub fn model(&self) -> &Swm {
        self.primary().model()
    }

    /// Trial 0's seed (trial t has seed + t).
    pub fn seed(&self) -> u64 {
        self.trials.primary().seed
    }

    /// The settings of the run.
    pub fn settings(&self) -> &PowerSettings {
        self.primary().settings()
    }

    /// Trial 0's completed iterations and the planned total.
    pub fn iteration(&self) -> (usize, usize) {
        (self.primary().iteration(), self.settings().iterations)
    }

    /// Fraction of trial 0's current iteration done, 0..1 (with web
    /// workers, of the whole run: the page sees only complete iterations).
    pub fn iteration_progress(&self) -> f32 {
        if self.remote.is_some() {
            let (i, n) = self.iteration();
            return i as f32 / n.max(1) as f32;
        }
        let total = self.settings().batch + 1;
        let left = self.primary().episodes_left_in_iteration().min(total);
        (total - left) as f32 / total as f32
    }

    /// True when every trial has done all its iterations.
    pub fn is_finished(&self) -> bool {
        self.trials.is_finished()
    }

    /// Trial 0's noise-free return and its best so far.
    pub fn returns(&self) -> (f64, f64) {
        (self.primary().noise_free_return(), self.primary().best().1)
    }

    /// Current σ² of trial 0's exploration.
    pub fn variance(&self) -> f64 {
        self.primary().variance()
    }

    /// Episodes the last frame ran (with workers: completed) and its learning time, ms.
    pub fn load(&self) -> (usize, f64) {
        match &self.remote {
            Some(r) => (r.last_episodes(), 0.0),
            None => self.budget.last_frame(),
        }
    }

    /// Median time of one iteration in the page, ms: the sum of its slices,
    /// or with workers the wall time between iterations.
    pub fn iteration_ms(&self) -> Option<f64> {
        match &self.remote {
            Some(r) => r.iteration_ms(),
            None => self.trials.iteration_ms(),
        }
    }

    /// Worker 0's wasm heap in use when it last sent iterations, bytes.
    pub fn worker_heap_bytes(&self) -> Option<usize> {
        self.remote.as_ref().and_then(Remote::worker_heap_bytes)
    }

    /// The number of trials.
    pub fn trial_count(&self) -> usize {
        self.trials.list.len()
    }

    /// Trial 0's learning curve, iteration 0 first.
    pub fn curve(&self) -> &[CurvePoint] {
        &self.trials.primary().curve
    }

    /// Every trial's curve, for export and the mean ± std band.
    pub fn trial_curves(&self) -> Vec<TrialCurve> {
        self.trials.curves()
    }
}

impl Job for LearnJob {
    /// The page's millisecond clock (the workers' messages are read within the budget too).
    type Input<'a> = fn() -> f64;
    /// A stream of iterations: trial 0's report when it completed one in
    /// this step, `None` when there was nothing to do (paused, finished);
    /// step again for more.
    type Output = Option<IterReport>;

    fn step(&mut self, clock: fn() -> f64, budget: &Budget) -> Progress<Self::Output> {
        self.step_on(clock, budget)
    }
}
