//! The attractor of the walker's model and policy, cached and throttled like
//! the cycle ([`super::CycleCache`]), walked a few strides per frame.

use super::attractor::Attractor;
use super::attractor_search::AttractorSearch;
use super::control::ControlRef;
use super::refresh::{CacheKey, Refresh};
use super::work_budget::WorkBudget;
use crate::model::Swm;

/// The attractor of the last model and policy asked for.
#[derive(Debug, Default)]
pub struct AttractorCache {
    refresh: Refresh,
    result: Option<Result<Attractor, String>>,
    /// The walk under way, for the key it was started for.
    work: Option<(CacheKey, bool, AttractorSearch)>,
}

impl AttractorCache {
    /// The attractor of `model` under `policy`, recomputed only when they
    /// changed, at most every [`super::REFRESH_CALLS`] calls (meanwhile the
    /// last result; [`Self::is_current`] tells); the tight check under a
    /// policy waits until the policy has not changed for
    /// [`super::SETTLE_CALLS`] calls.
    /// `None` only when the walk cannot be simulated ([`Self::error`]); a
    /// fall is an attractor with `fall` set and no period.
    pub fn get<'a>(
        &mut self,
        model: &Swm,
        policy: impl Into<ControlRef<'a>>,
    ) -> Option<&Attractor> {
        self.get_within(model, policy, &WorkBudget::UNLIMITED)
    }

    /// As [`Self::get`], walking only until `budget` runs out (at least one
    /// stride); see [`super::CycleCache::get_within`].
    pub fn get_within<'a>(
        &mut self,
        model: &Swm,
        policy: impl Into<ControlRef<'a>>,
        budget: &WorkBudget,
    ) -> Option<&Attractor> {
        let policy = policy.into();
        let due = self.refresh.due(model, policy);
        if let (None, Some(settled)) = (&self.work, due) {
            let search = AttractorSearch::new(model, policy, settled);
            self.work = Some((CacheKey::of(model, policy), settled, search));
        }
        if let Some((key, settled, search)) = &mut self.work
            && let Some(result) = search.run(budget)
        {
            // The tight check waits until the policy rests: the last result meanwhile.
            let keep = result.is_err() && !*settled && !search.control().is_passive();
            let keep = keep && self.result.is_some();
            let current = self.refresh.is_asked(key);
            if !keep {
                self.result = Some(result);
            }
            self.refresh.computed(!keep && current);
            self.work = None;
        }
        self.result.as_ref()?.as_ref().ok()
    }

    /// True while a walk is under way.
    pub fn is_working(&self) -> bool {
        self.work.is_some()
    }

    /// The last result, without computing anything.
    pub fn last(&self) -> Option<&Attractor> {
        self.result.as_ref()?.as_ref().ok()
    }

    /// Why the last result has no attractor.
    pub fn error(&self) -> Option<&str> {
        self.result.as_ref()?.as_ref().err().map(String::as_str)
    }

    /// True when the result belongs to the last model and policy asked for.
    pub fn is_current(&self) -> bool {
        self.refresh.is_current()
    }

    /// How many times an attractor was computed.
    pub fn computations(&self) -> usize {
        self.refresh.computations()
    }
}
