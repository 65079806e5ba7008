//! The cache shared by the cycle and the attractor: a result for the last
//! model and controller asked for, recomputed by a job that runs a few
//! strides per call within the frame's budget, throttled by [`Refresh`].

use super::control::ControlRef;
use super::refresh::{CacheKey, Refresh};
use crate::job::{Budget, Job, Progress};
use crate::model::Swm;

/// A [`Job`] the cache runs in slices: one that computes a `Value` (or why
/// there is none) for a model and a controller.
pub trait CacheJob: for<'a> Job<Input<'a> = (), Output = Result<Self::Value, String>> {
    /// What it computes.
    type Value;
    /// Starts it for `model` under `control`; `settled` allows the tight
    /// (slow) check, which waits until the controller stopped changing.
    fn start(model: &Swm, control: ControlRef<'_>, settled: bool) -> Self;
    /// The controller it runs under.
    fn control(&self) -> ControlRef<'_>;
}

/// The result of the last model and controller asked for, and the job under way.
#[derive(Debug)]
pub struct SlicedCache<J: CacheJob> {
    refresh: Refresh,
    result: Option<Result<J::Value, String>>,
    /// The job under way, for the key it was started for.
    work: Option<(CacheKey, bool, J)>,
}

impl<J: CacheJob> Default for SlicedCache<J> {
    fn default() -> Self {
        Self {
            refresh: Refresh::default(),
            result: None,
            work: None,
        }
    }
}

impl<J: CacheJob> SlicedCache<J> {
    /// The result for `model` under `control`, recomputed only when they
    /// changed, at most every [`super::REFRESH_CALLS`] calls (meanwhile the
    /// last result; [`Self::is_current`] tells); the tight check under a
    /// policy waits until it has not changed for [`super::SETTLE_CALLS`]
    /// calls. `None` when the last result is an error ([`Self::error`]).
    pub fn get<'a>(
        &mut self,
        model: &Swm,
        control: impl Into<ControlRef<'a>>,
    ) -> Option<&J::Value> {
        self.get_within(model, control, &Budget::UNLIMITED)
    }

    /// As [`Self::get`], computing only until `budget` runs out (at least
    /// one stride): a job goes on over later calls, for the model and
    /// controller it started with, and its result then counts as current
    /// only if they have not changed since.
    pub fn get_within<'a>(
        &mut self,
        model: &Swm,
        control: impl Into<ControlRef<'a>>,
        budget: &Budget,
    ) -> Option<&J::Value> {
        let control = control.into();
        let due = self.refresh.due(model, control);
        if let (None, Some(settled)) = (&self.work, due) {
            let job = J::start(model, control, settled);
            self.work = Some((CacheKey::of(model, control), settled, job));
        }
        if let Some((key, settled, job)) = &mut self.work
            && let Progress::Done(result) = job.step((), budget)
        {
            // A quick failure under a changing controller keeps the last result.
            let keep = result.is_err() && !*settled && !job.control().is_passive();
            let keep = keep && self.result.is_some();
            let current = self.refresh.is_asked(key);
            if !keep {
                self.result = Some(result);
            }
            self.refresh.computed(!keep && current);
            self.work = None;
        }
        self.last()
    }

    /// True while a job is under way.
    pub fn is_working(&self) -> bool {
        self.work.is_some()
    }

    /// The last result, without computing anything.
    pub fn last(&self) -> Option<&J::Value> {
        self.result.as_ref()?.as_ref().ok()
    }

    /// Why the last result failed.
    pub fn error(&self) -> Option<&str> {
        self.result.as_ref()?.as_ref().err().map(String::as_str)
    }

    /// True when the result belongs to the last model and controller asked for.
    pub fn is_current(&self) -> bool {
        self.refresh.is_current()
    }

    /// How many times a result was computed.
    pub fn computations(&self) -> usize {
        self.refresh.computations()
    }
}
