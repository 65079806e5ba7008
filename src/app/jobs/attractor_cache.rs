//! The attractor of the walker's model and policy, cached and throttled like
//! the cycle ([`super::CycleCache`]), walked a few strides per frame.

use super::attractor::Attractor;
use super::attractor_search::AttractorSearch;
use super::control::ControlRef;
use super::sliced_cache::{CacheJob, SlicedCache};
use crate::model::Swm;

impl CacheJob for AttractorSearch {
    type Value = Attractor;

    fn start(model: &Swm, control: ControlRef<'_>, settled: bool) -> Self {
        Self::new(model, control, settled)
    }

    fn control(&self) -> ControlRef<'_> {
        AttractorSearch::control(self)
    }
}

/// The attractor of the last model and controller asked for; `None` only
/// when the walk cannot be simulated (a fall is an attractor with `fall`
/// set and no period).
pub type AttractorCache = SlicedCache<AttractorSearch>;
