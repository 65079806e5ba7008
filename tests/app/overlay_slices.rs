//! The policy's overlay for the plots (`OverlayBuild`), built one grid node or
//! one contour level per call, against the overlay built in one go and
//! against the contours traced here from its own ψ grid.

use crate::common;

use limit_cycle_lab::app::jobs::{
    ARROW_NODES, Budget, CONTOUR_LEVELS, CONTOUR_NODES, Overlay, OverlayBuild,
};
use limit_cycle_lab::control::{Policy, PolicyForm};
use limit_cycle_lab::job::{Job, Progress};
use limit_cycle_lab::math::contour;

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
