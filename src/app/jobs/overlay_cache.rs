//! The plots' overlay of the walker's policy, cached: rebuilt in slices when
//! the policy changes (while it is learned, at most every
//! [`REBUILD_EVERY_MS`] and [`REBUILD_EVERY_FRAMES`] frames), with the PF
//! energy budget ([`PfBudgetScan`], up to tens of thousands of ψ
//! evaluations) scanned a slice per frame, quickly while the policy changes
//! and precisely once it is still.

use super::overlay::{Overlay, OverlayBuild};
use crate::control::pf_budget::PfBudgetScan;
use crate::control::{Policy, PolicyForm};
use crate::job::{Budget, Job, Progress};
use crate::model::State;

/// While the policy keeps changing (learning), the overlay is rebuilt at
/// most this often, ms; a still policy is drawn as it is at once.
const REBUILD_EVERY_MS: f64 = 1000.0;
/// ... and at most once in this many frames, so that on a slow machine
/// (a few frames a second) few frames carry a new overlay's drawing ...
const REBUILD_EVERY_FRAMES: u32 = 24;
/// ... but at least this often, ms.
const REBUILD_AT_LEAST_MS: f64 = 5000.0;
/// `pf_budget`'s grid per support radius for a still policy (the Table 1 reading).
const PRECISE_BUDGET: usize = 40;
/// Its grid while the policy changes: 16× fewer ψ evaluations.
const QUICK_BUDGET: usize = 10;
/// A policy unchanged this long, ms, gets the precise budget.
const STILL_MS: f64 = 1000.0;

/// What an overlay was computed for: the policy (holding it keeps its basis
/// alive, so a new basis can never come to the same address) and the plot's box.
#[derive(Clone, Debug, PartialEq)]
struct Key {
    policy: Policy,
    lo: [f64; 2],
    hi: [f64; 2],
}

impl Key {
    fn of(policy: &Policy, lo: [f64; 2], hi: [f64; 2]) -> Self {
        Self {
            policy: policy.clone(),
            lo,
            hi,
        }
    }

    fn same_basis(&self, policy: &Policy) -> bool {
        same_basis(&self.policy, policy)
    }

    fn matches(&self, policy: &Policy, lo: [f64; 2], hi: [f64; 2]) -> bool {
        same_policy(&self.policy, policy) && self.lo == lo && self.hi == hi
    }
}

/// The same form on the same basis (by identity: copies share it; both
/// policies are alive, so their bases are too).
fn same_basis(a: &Policy, b: &Policy) -> bool {
    a.form() == b.form() && std::ptr::eq(a.basis(), b.basis())
}

/// The same basis (as [`same_basis`]) and the same weights: the same policy,
/// without comparing the bases' centres.
fn same_policy(a: &Policy, b: &Policy) -> bool {
    same_basis(a, b) && a.weights() == b.weights()
}

/// The PF budget of the cached policy: its scan, or the value once done.
#[derive(Clone, Debug, PartialEq)]
pub enum PfBudget {
    /// Not a potential field.
    None,
    /// Being scanned: the fraction done.
    Scanning(f32),
    /// max ψ − min ψ, J.
    Done(f64),
    /// max ψ − min ψ of an earlier policy on the same basis, J: the current
    /// policy's is not known yet (it is being learned, or its overlay built).
    Earlier(f64),
}

/// When the policy last changed, to tell a policy being learned.
#[derive(Debug)]
struct Changes {
    seen: Option<Policy>,
    /// The last two changes' times, ms (the latest second; −∞ before).
    at_ms: [f64; 2],
}

impl Default for Changes {
    fn default() -> Self {
        Self {
            seen: None,
            at_ms: [f64::NEG_INFINITY; 2],
        }
    }
}

impl Changes {
    fn note(&mut self, policy: &Policy, now_ms: f64) {
        if !(self.seen.as_ref()).is_some_and(|s| same_policy(s, policy)) {
            self.at_ms = [self.at_ms[1], now_ms];
            self.seen = Some(policy.clone());
        }
    }

    /// Changed twice within 2 [`STILL_MS`], the last time within [`STILL_MS`] of `now_ms`.
    fn is_learning(&self, now_ms: f64) -> bool {
        self.at_ms[1] - self.at_ms[0] < 2.0 * STILL_MS && now_ms - self.at_ms[1] < STILL_MS
    }
}

/// A scan of the PF budget of one overlay's policy. While the policy is
/// learned, a scan runs to its end even when newer overlays are built, so
/// that a budget is shown on a slow machine too; the next starts from the
/// newest overlay's policy.
#[derive(Debug)]
struct BudgetScan {
    scan: PfBudgetScan,
    policy: Policy,
    precise: bool,
    done: bool,
}

/// The overlay of the last policy seen: rebuilt when the policy changes,
/// but while it changes every few milliseconds (learning), at most every
/// [`REBUILD_EVERY_MS`]; its budget scanned in slices, quickly while the
/// policy changes and precisely once it is still.
#[derive(Debug, Default)]
pub struct OverlayCache {
    key: Option<Key>,
    overlay: Option<Overlay>,
    built_ms: f64,
    /// Frames since the overlay was built.
    frames_since_built: u32,
    /// The budget's scan, of the policy of an overlay built.
    scan: Option<BudgetScan>,
    /// The last scan's budget, J, and the policy it is of: while the
    /// policy is learned, an overlay a scan or two ago (as the overlay drawn
    /// is a rebuild old).
    budget: Option<(f64, Policy)>,
    /// The cached overlay's policy was changing when it was built.
    key_changing: bool,
    changes: Changes,
    /// The overlay being built, and whether its policy was changing then.
    build: Option<(OverlayBuild, bool)>,
    /// Overlays built so far (each gets the next number as its id).
    built: u64,
}

impl OverlayCache {
    /// Brings the overlay towards `policy` over `lo`..`hi`, with `clock` in
    /// ms: builds and scans within `budget`. Called once a frame while a
    /// plot shows it.
    pub fn advance(
        &mut self,
        policy: Option<&Policy>,
        lo: [f64; 2],
        hi: [f64; 2],
        clock: fn() -> f64,
        budget: &Budget,
    ) {
        let Some(policy) = policy else {
            *self = Self {
                built: self.built,
                ..Self::default()
            };
            return;
        };
        let now_ms = clock();
        let fresh = self.key.as_ref().is_some_and(|k| k.matches(policy, lo, hi));
        let age = (now_ms - self.built_ms).abs();
        self.frames_since_built = self.frames_since_built.saturating_add(1);
        let due = age >= REBUILD_AT_LEAST_MS
            || (age >= REBUILD_EVERY_MS && self.frames_since_built >= REBUILD_EVERY_FRAMES);
        self.changes.note(policy, now_ms);
        let learning = self.changes.is_learning(now_ms);
        // The same basis with other weights, while learned: a recent overlay stands in for a while.
        let recent = self.key.as_ref().is_some_and(|k| k.same_basis(policy)) && !due && learning;
        let stale_build = self
            .build
            .as_ref()
            .is_some_and(|(b, _)| !same_basis(b.policy(), policy));
        if stale_build {
            self.build = None;
        }
        if !fresh && !recent && self.build.is_none() {
            let changing = learning;
            self.build = Some((OverlayBuild::new(policy, lo, hi), changing));
        }
        // Half the time for a build while a scan runs, so that neither waits on the other.
        let scanning = self.scan.as_ref().is_some_and(|s| !s.done);
        let build_budget = if scanning {
            budget.capped(0.5 * budget.left_ms())
        } else {
            *budget
        };
        self.advance_build(lo, hi, now_ms, &build_budget);
        self.advance_budget(fresh && age >= STILL_MS, budget);
    }

    /// An overlay is being built or its budget scanned: more frames will
    /// change it, even with nothing else running.
    pub fn is_working(&self) -> bool {
        // A quick scan's end waits for the precise one.
        self.build.is_some() || self.scan.as_ref().is_some_and(|s| !s.done || !s.precise)
    }

    /// The overlay to draw for `policy`: the last one built on its basis
    /// (`None` without a policy, and while a new basis' first overlay is built).
    pub fn shown(&self, policy: Option<&Policy>) -> Option<&Overlay> {
        let policy = policy?;
        let shown = self.key.as_ref().is_some_and(|k| k.same_basis(policy));
        self.overlay.as_ref().filter(|_| shown)
    }

    /// Builds within `budget`; a finished overlay replaces the cached one.
    fn advance_build(&mut self, lo: [f64; 2], hi: [f64; 2], now_ms: f64, budget: &Budget) {
        let Some((build, changing)) = &mut self.build else {
            return;
        };
        let Progress::Done(overlay) = build.step((), budget) else {
            return;
        };
        let (policy, changing) = (build.policy().clone(), *changing);
        let other_basis = (self.scan.as_ref()).is_some_and(|s| !same_basis(&s.policy, &policy));
        if other_basis {
            self.scan = None;
        }
        if other_basis || !changing {
            self.budget = None;
        }
        self.key_changing = changing;
        self.built += 1;
        self.overlay = Some(Overlay {
            id: self.built,
            ..overlay
        });
        self.key = Some(Key::of(&policy, lo, hi));
        self.built_ms = now_ms;
        self.frames_since_built = 0;
        self.build = None;
    }

    /// Scans the budget of the cached overlay's policy within `budget`:
    /// precisely for a policy that was still when built or is `still` now
    /// (unchanged for [`STILL_MS`]), else quickly. A running quick scan goes
    /// on to its end while newer overlays are built; a precise scan of a
    /// policy since changed gives way, and a still policy's starts at once.
    fn advance_budget(&mut self, still: bool, budget: &Budget) {
        let Some(key) = &self.key else {
            return;
        };
        let precise = !self.key_changing || still;
        let restart = match &self.scan {
            None => true,
            Some(s) => {
                // A precise scan of a policy since learned gives way too.
                let other = s.policy.weights() != key.policy.weights();
                (other && (s.done || precise || s.precise)) || (s.done && precise && !s.precise)
            }
        };
        if restart {
            let resolution = if precise {
                PRECISE_BUDGET
            } else {
                QUICK_BUDGET
            };
            self.scan = PfBudgetScan::new(&key.policy, resolution).map(|scan| BudgetScan {
                scan,
                policy: key.policy.clone(),
                precise,
                done: false,
            });
        }
        let Some(s) = self.scan.as_mut().filter(|s| !s.done) else {
            return;
        };
        if let Progress::Done(()) = s.scan.step(&s.policy, budget) {
            let q0 = [State::THESIS_X0.theta, State::THESIS_X0.phi];
            self.budget = (s.scan.result(&s.policy, q0)).map(|(b, _)| (b, s.policy.clone()));
            s.done = true;
        }
    }

    /// The cached policy's PF budget.
    pub fn budget(&self, policy: Option<&Policy>) -> PfBudget {
        match (policy, &self.scan, &self.budget) {
            (None, _, _) => PfBudget::None,
            (Some(p), _, _) if p.form() != PolicyForm::Pf => PfBudget::None,
            (Some(p), _, Some((b, of))) if same_policy(p, of) => PfBudget::Done(*b),
            (Some(p), _, Some((b, of))) if same_basis(p, of) => PfBudget::Earlier(*b),
            // Another basis' budget says nothing of this one's.
            (Some(p), Some(s), _) if same_basis(p, &s.policy) => {
                let (done, total) = s.scan.progress(&s.policy);
                PfBudget::Scanning(done as f32 / total.max(1) as f32)
            }
            (Some(_), _, _) => PfBudget::Scanning(0.0),
        }
    }
}
