//! The attractor of the walker's model and policy, cached and throttled like
//! the cycle ([`super::CycleCache`]), walked a few strides per frame.

use super::attractor::Attractor;
use super::attractor_search::AttractorSearch;
use super::control::ControlRef;
use super::sliced_cache::{CacheJob, SlicedCache};
use super::work_budget::WorkBudget;
use crate::model::Swm;

impl CacheJob for AttractorSearch {
    type Output = Attractor;

    fn start(model: &Swm, control: ControlRef<'_>, settled: bool) -> Self {
        Self::new(model, control, settled)
    }

    fn run(&mut self, budget: &WorkBudget) -> Option<Result<Attractor, String>> {
        AttractorSearch::run(self, budget)
    }

    fn control(&self) -> ControlRef<'_> {
        AttractorSearch::control(self)
    }
}

/// The attractor of the last model and controller asked for; `None` only
/// when the walk cannot be simulated (a fall is an attractor with `fall`
/// set and no period).
pub type AttractorCache = SlicedCache<AttractorSearch>;
