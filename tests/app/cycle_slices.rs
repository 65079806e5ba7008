//! The cycle and the attractor computed a stride per frame, as the page does
//! within its frame budget: the same results as in one go, spread over many
//! frames, and a result for a policy that changed meanwhile is not current.

use limit_cycle_lab::app::jobs::{
    Attractor, AttractorCache, Budget, Cycle, CycleCache, PeriodOneSearch, period_one,
};
use limit_cycle_lab::control::{Policy, PolicyForm};
use limit_cycle_lab::job::{Job, Progress};
use limit_cycle_lab::model::{Case, Swm};
use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};

/// A clock that never moves: every budget ends after its first stride.
fn frozen() -> f64 {
    0.0
}

fn one_stride() -> Budget {
    Budget::from_now(frozen, 0.0)
}

fn fitted() -> (Swm, Policy) {
    let data = TrainingData::generate().expect("data");
    let target = Case::SlopeModified.params().expect("case");
    let fit = fit_policy(&data, &target, PolicyForm::Pf, &FitSettings::default());
    (Swm::new(target).expect("model"), fit.expect("fit").policy)
}

#[test]
fn a_stride_per_frame_gives_the_cycle_and_attractor_of_one_go() {
    let (m, policy) = fitted();
    let whole = Cycle::compute(&m, Some(&policy)).expect("cycle");
    let mut cache = CycleCache::default();
    let mut frames = 1;
    while cache.get_within(&m, Some(&policy), &one_stride()).is_none() {
        assert!(cache.is_working(), "frame {frames}: no result and no work");
        frames += 1;
        assert!(frames < 10_000, "never done");
    }
    assert_eq!(cache.last(), Some(&whole));
    assert!(cache.is_current() && !cache.is_working());
    // 10 settling steps, Newton at the thesis tolerances, its tight retry.
    assert!(frames > 20, "{frames} frames");
    println!("policy cycle, one stride a frame: {frames} frames");

    let whole = Attractor::compute(&m, Some(&policy)).expect("attractor");
    let mut cache = AttractorCache::default();
    let mut frames = 1;
    while cache.get_within(&m, Some(&policy), &one_stride()).is_none() {
        frames += 1;
        assert!(frames < 100_000, "never done");
    }
    assert_eq!(cache.last(), Some(&whole));
    assert!(
        frames > 116,
        "{frames} frames: at least one round of strides"
    );
}

#[test]
fn the_search_resumes_where_the_budget_stopped_it() {
    let (m, policy) = fitted();
    let whole = period_one(&m, Some(&policy), true).expect("fixed point");
    let mut search = PeriodOneSearch::new(&m, Some(&policy), true);
    let mut calls = 0;
    let found = loop {
        calls += 1;
        if let Progress::Done(r) = search.step((), &one_stride()) {
            break r.expect("fixed point");
        }
    };
    assert_eq!(found, whole);
    assert!(calls > 10);
}

#[test]
fn a_result_for_a_policy_that_changed_meanwhile_is_not_current() {
    let (m, policy) = fitted();
    let mut w = policy.weights().to_vec();
    w[0] += 1e-3;
    let changed = policy.with_weights(w).expect("weights");
    let mut cache = CycleCache::default();
    cache.get_within(&m, Some(&policy), &one_stride());
    assert!(cache.is_working());
    let mut frames = 0;
    while cache.is_working() {
        cache.get_within(&m, Some(&changed), &one_stride());
        frames += 1;
        assert!(frames < 10_000);
    }
    let first = cache.last().expect("a cycle").clone();
    assert_eq!(first, Cycle::compute(&m, Some(&policy)).expect("cycle"));
    assert!(
        !cache.is_current(),
        "computed for the policy it started with"
    );
    // Later frames compute the new policy's cycle.
    while !cache.is_current() {
        cache.get_within(&m, Some(&changed), &Budget::UNLIMITED);
        frames += 1;
        assert!(frames < 20_000);
    }
    assert_eq!(
        cache.last(),
        Cycle::compute(&m, Some(&changed)).ok().as_ref()
    );
}
