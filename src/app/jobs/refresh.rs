//! When a cached analysis of the walker's model and policy recomputes: on a
//! change, at most every [`REFRESH_CALLS`] calls, and with the slow
//! tight-tolerance check only once they have rested [`SETTLE_CALLS`] calls.

use super::control::ControlRef;
use crate::control::PolicyForm;
use crate::model::{Swm, SwmParams};

/// Calls between two computations of a cache (1/3 s at 60 frames/s).
pub const REFRESH_CALLS: usize = 20;
/// Calls without a change after which the model and policy count as settled
/// (2 s at 60 frames/s; PoWER in the page changes the policy far more often).
pub const SETTLE_CALLS: usize = 120;

/// What a cached result was computed for: compared every frame, cheaply.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct CacheKey {
    params: SwmParams,
    /// Form, number of centres and weights of the policy; `None` without one.
    policy: Option<(PolicyForm, usize, Vec<f64>)>,
    /// The virtual slope of a virtual-gravity controller, rad.
    virtual_slope: Option<f64>,
}

impl CacheKey {
    /// True when `model` and `control` are what this key was made of.
    fn matches(&self, model: &Swm, control: ControlRef<'_>) -> bool {
        *model.params() == self.params
            && self.virtual_slope == virtual_slope(control)
            && match (&self.policy, control.policy()) {
                (None, None) => true,
                (Some((form, n, w)), Some(p)) => {
                    *form == p.form() && *n == p.basis().len() && w[..] == *p.weights()
                }
                _ => false,
            }
    }

    pub(super) fn of(model: &Swm, control: ControlRef<'_>) -> Self {
        Self {
            params: *model.params(),
            policy: control
                .policy()
                .map(|p| (p.form(), p.basis().len(), p.weights().to_vec())),
            virtual_slope: virtual_slope(control),
        }
    }
}

fn virtual_slope(control: ControlRef<'_>) -> Option<f64> {
    match control {
        ControlRef::VirtualGravity(v) => Some(v.virtual_slope()),
        _ => None,
    }
}

/// When a cache recomputes: on a change of the model or policy, at most once
/// every [`REFRESH_CALLS`] calls (a slider drag or PoWER, which updates the
/// policy every frame or two, costs a computation a few times a second).
#[derive(Debug, Default)]
pub(super) struct Refresh {
    asked: Option<CacheKey>,
    /// The result belongs to `asked`.
    fresh: bool,
    since_compute: usize,
    unchanged: usize,
    computations: usize,
}

impl Refresh {
    /// Notes a call for `model` and `policy`; `Some(settled)` when a
    /// computation is due, `settled` when they have not changed for
    /// [`SETTLE_CALLS`] calls (or nothing was computed yet).
    pub(super) fn due(&mut self, model: &Swm, policy: ControlRef<'_>) -> Option<bool> {
        self.since_compute = self.since_compute.saturating_add(1);
        if self
            .asked
            .as_ref()
            .is_some_and(|k| k.matches(model, policy))
        {
            self.unchanged = self.unchanged.saturating_add(1);
        } else {
            self.asked = Some(CacheKey::of(model, policy));
            self.fresh = false;
            self.unchanged = 0;
        }
        let first = self.computations == 0;
        (!self.fresh && (first || self.since_compute >= REFRESH_CALLS))
            .then_some(first || self.unchanged >= SETTLE_CALLS)
    }

    /// A computation ran; `stored` when its result now belongs to the key.
    pub(super) fn computed(&mut self, stored: bool) {
        self.since_compute = 0;
        self.computations += 1;
        self.fresh = stored;
    }

    /// True when `key` is the last one asked for.
    pub(super) fn is_asked(&self, key: &CacheKey) -> bool {
        self.asked.as_ref() == Some(key)
    }

    /// True when the result belongs to the last model and policy asked for.
    pub(super) fn is_current(&self) -> bool {
        self.fresh
    }

    pub(super) fn computations(&self) -> usize {
        self.computations
    }
}
