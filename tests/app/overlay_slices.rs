//! The policy's overlay for the plots (`OverlayBuild`), built one grid node or
//! one contour level per call, against the overlay built in one go and
//! against the contours traced here from its own ψ grid; and its cache's PF
//! budget (`OverlayCache`) while a policy is learned and once it is still.

use crate::common;

use limit_cycle_lab::app::jobs::{
    ARROW_NODES, Budget, CONTOUR_LEVELS, CONTOUR_NODES, Overlay, OverlayBuild, OverlayCache,
    PfBudget,
};
use limit_cycle_lab::control::pf_budget::pf_budget;
use limit_cycle_lab::control::{Policy, PolicyForm};
use limit_cycle_lab::job::{Job, Progress};
use limit_cycle_lab::math::contour;
use limit_cycle_lab::model::State;

use common::sample_policy;

const LO: [f64; 2] = [-0.4, -0.6];
const HI: [f64; 2] = [0.4, 0.6];

fn zero_ms() -> f64 {
    0.0
}

/// Builds with no time at all per call (one unit each); the overlay and the calls.
fn one_unit_a_call(policy: &Policy) -> (Overlay, usize) {
    let mut build = OverlayBuild::new(policy, LO, HI);
    let budget = Budget::from_now(zero_ms, 0.0);
    for calls in 1..=100_000 {
        if let Progress::Done(o) = build.step((), &budget) {
            return (o, calls);
        }
    }
    panic!("the build never finished");
}

fn in_one_go(policy: &Policy) -> Overlay {
    OverlayBuild::new(policy, LO, HI).run(())
}

fn assert_same(a: &Overlay, b: &Overlay) {
    assert_eq!(a.origins, b.origins);
    assert_eq!(a.tips, b.tips);
    assert_eq!(a.contours, b.contours);
    assert_eq!(a.centers, b.centers);
    assert_eq!(a.max_torque.to_bits(), b.max_torque.to_bits());
    let bits = |o: &Overlay| {
        o.psi
            .as_ref()
            .map(|g| g.values.iter().map(|v| v.to_bits()).collect::<Vec<_>>())
    };
    assert_eq!(bits(a), bits(b));
}

#[test]
fn pf_overlay_in_single_units_matches_one_go_and_traces_every_level() {
    let policy = sample_policy(PolicyForm::Pf);
    let (sliced, calls) = one_unit_a_call(&policy);
    assert_same(&sliced, &in_one_go(&policy));
    // One call per arrow node, per ψ node and per contour level: no call
    // does more than one unit, and none is skipped.
    let nodes = ARROW_NODES * ARROW_NODES + CONTOUR_NODES * CONTOUR_NODES;
    assert_eq!(calls, nodes + CONTOUR_LEVELS);
    assert_eq!(sliced.origins.len(), ARROW_NODES * ARROW_NODES);
    // The contours are every level of ψ's own grid, lowest first.
    let grid = sliced.psi.as_ref().expect("a PF overlay keeps ψ");
    let (a, b) = grid.range().expect("ψ has a range");
    assert!(b > a);
    let traced: Vec<_> = contour::levels(a, b, CONTOUR_LEVELS)
        .into_iter()
        .flat_map(|level| contour::marching_squares(grid, level))
        .collect();
    assert!(!traced.is_empty());
    assert_eq!(sliced.contours, traced);
}

#[test]
fn unconstrained_overlay_has_arrows_and_no_contours() {
    let policy = sample_policy(PolicyForm::Unconstrained);
    let (sliced, calls) = one_unit_a_call(&policy);
    assert_same(&sliced, &in_one_go(&policy));
    assert_eq!(calls, ARROW_NODES * ARROW_NODES + 1);
    assert!(sliced.contours.is_empty() && sliced.psi.is_none());
    assert!(sliced.max_torque > 0.0);
}

/// The test's clock, ms: moves [`LOOK_MS`] each time it is read, so a
/// frame's 0.1 ms lasts 100 looks (a look is a ψ evaluation or 16 of a
/// budget scan, about a µs each natively).
static NOW_MS_BITS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
const LOOK_MS: f64 = 0.001;

fn ticking_ms() -> f64 {
    use std::sync::atomic::Ordering::Relaxed;
    let t = f64::from_bits(NOW_MS_BITS.load(Relaxed)) + LOOK_MS;
    NOW_MS_BITS.store(t.to_bits(), Relaxed);
    t
}

fn skip_ms(ms: f64) {
    use std::sync::atomic::Ordering::Relaxed;
    let t = f64::from_bits(NOW_MS_BITS.load(Relaxed)) + ms;
    NOW_MS_BITS.store(t.to_bits(), Relaxed);
}

/// One frame of the cache at 8 frames a second with 0.1 ms for the overlay
/// (the scheduler's share); the budget it shows.
fn frame(cache: &mut OverlayCache, policy: &Policy) -> PfBudget {
    skip_ms(125.0);
    let budget = Budget::from_now(ticking_ms, 0.1);
    cache.advance(Some(policy), LO, HI, ticking_ms, &budget);
    cache.budget(Some(policy))
}

#[test]
fn while_the_policy_is_learned_the_pf_budget_is_found_and_once_still_made_precise() {
    let base = sample_policy(PolicyForm::Pf);
    let q0 = [State::THESIS_X0.theta, State::THESIS_X0.phi];
    let mut cache = OverlayCache::default();
    // 30 s of learning on a slow machine: new weights every frame.
    let policies: Vec<Policy> = (0..240)
        .map(|k| {
            let w = base.weights().iter().map(|w| w * (1.0 + 0.002 * k as f64));
            base.with_weights(w.collect()).expect("same length")
        })
        .collect();
    let q0_budget = |p: &Policy, resolution| pf_budget(p, q0, resolution).expect("PF").0;
    let (mut earlier, mut current) = (Vec::new(), 0);
    for p in &policies {
        match frame(&mut cache, p) {
            PfBudget::Earlier(b) => earlier.push(b),
            PfBudget::Done(_) => current += 1,
            _ => {}
        }
    }
    assert!(!earlier.is_empty(), "no budget was shown while learning");
    // Each is an earlier policy's budget.
    let first = q0_budget(&policies[0], 40);
    let quick: Vec<f64> = policies.iter().map(|p| q0_budget(p, 10)).collect();
    assert!(
        earlier.iter().all(|b| *b == first || quick.contains(b)),
        "{earlier:?}"
    );
    let distinct = earlier.windows(2).filter(|w| w[0] != w[1]).count();
    assert!(
        distinct >= 3,
        "the budget follows the learning: {distinct} changes"
    );
    // New weights every frame: never the policy's own budget ("Done").
    assert_eq!(
        current, 0,
        "a budget shown as the current policy's while it changes"
    );
    // Learning stops: within 8 s (a rebuild waits 24 frames, then a quick
    // scan, a second of stillness and the precise scan) the last policy's
    // precise budget (40 nodes a radius).
    let last = policies.last().expect("policies");
    let still: Vec<PfBudget> = (0..64).map(|_| frame(&mut cache, last)).collect();
    let precise = pf_budget(last, q0, 40).expect("PF").0;
    assert_eq!(still.last(), Some(&PfBudget::Done(precise)), "{still:?}");
    assert!(!cache.is_working(), "nothing left to do");
    // Another basis (a fit, a file): the old basis' budget is not shown for it.
    let other = sample_policy(PolicyForm::Pf);
    let shown = frame(&mut cache, &other);
    assert!(matches!(shown, PfBudget::Scanning(_)), "{shown:?}");
}
