//! The walker's history, the cached period-one cycle and the attractor,
//! natively: every jump the plots draw is the core's heel strike, the cycle
//! is the core's fixed point, and the attractor shows Garcia's period doubling.

use limit_cycle_lab::sim::WalkSpec;
use std::time::Instant;

use limit_cycle_lab::app::jobs::{
    Attractor, AttractorCache, Cycle, CycleCache, ORBIT_SAMPLE_DT, PERIOD_TOLERANCE, REFRESH_CALLS,
    SETTLE_CALLS, period_of,
};
use limit_cycle_lab::app::walker::{
    HISTORY_STRIDES, MAX_HEEL_STRIKES, PHASE_HISTORY, SAMPLE_DT, WalkerSim,
};
use limit_cycle_lab::control::{Policy, PolicyForm};
use limit_cycle_lab::gait::passive_gait;
use limit_cycle_lab::model::{Case, State, Swm, SwmParams, impact};
use limit_cycle_lab::sim::{Passive, StepOptions, StepOutcome, step, walk};
use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};

#[allow(clippy::disallowed_methods)] // tests may read the clock
fn now() -> Instant {
    Instant::now()
}

fn model(slope: f64) -> Swm {
    Swm::new(SwmParams {
        slope,
        ..SwmParams::default()
    })
    .expect("model")
}

fn walker() -> WalkerSim {
    WalkerSim::new(model(0.004), State::THESIS_X0)
}

fn sampled() -> StepOptions {
    StepOptions {
        sample_dt: Some(SAMPLE_DT),
        ..StepOptions::default()
    }
}

/// Plays the walker at 60 frames/s until `n` strides are done.
fn play_strides(sim: &mut WalkerSim, n: usize) {
    let target = sim.steps() + n;
    for _ in 0..100_000 {
        if sim.steps() >= target || sim.is_fallen() {
            return;
        }
        sim.advance(1.0 / 60.0);
    }
    panic!("{n} strides not done");
}

#[test]
fn history_and_jumps_are_the_cores_heel_strikes() {
    let mut sim = walker();
    play_strides(&mut sim, 12);
    let core = walk(
        &model(0.004),
        &Passive,
        WalkSpec::new(State::THESIS_X0, 13),
        &sampled(),
    )
    .expect("walk");
    let records: Vec<_> = sim.history().collect();
    assert_eq!(records.len(), HISTORY_STRIDES);
    let (current, done) = records.split_last().expect("records");
    assert_eq!(current.index, 12);
    assert_eq!((current.end, current.next), (None, None), "in progress");
    assert_eq!(current.samples, core.steps[12].trajectory.clone().unwrap());
    for (r, k) in done.iter().zip(12 - done.len()..) {
        let hs = &core.steps[k];
        assert_eq!(r.index, k);
        assert_eq!(r.end, Some(hs.end), "pre-impact of stride {k}");
        assert_eq!(r.next, Some(hs.next), "post-impact of stride {k}");
        assert_eq!(r.samples, hs.trajectory.clone().unwrap());
        assert_eq!(r.samples.last().map(|s| s.state), Some(hs.end));
        assert!(!r.pushed);
        // The jump is the core's impact B-18 with the leg swap.
        let again = impact::heel_strike(&model(0.004), hs.end).expect("impact");
        assert_eq!(again.next, hs.next);
    }
    // The stride in progress gets its jump once its heel strike is played.
    play_strides(&mut sim, 1);
    let last = sim.history().nth(HISTORY_STRIDES - 2).expect("record");
    assert_eq!(
        (last.index, last.end, last.next),
        (12, Some(core.steps[12].end), Some(core.steps[12].next))
    );
}

#[test]
fn heel_strikes_grow_by_one_per_stride_and_are_the_section_points() {
    let mut sim = walker();
    assert_eq!(sim.heel_strikes(), &[State::THESIS_X0]);
    assert_eq!(
        sim.time_since_heel_strike(),
        None,
        "the start is no heel strike"
    );
    for n in 1..=70 {
        play_strides(&mut sim, 1);
        assert_eq!(sim.steps(), n);
        assert_eq!(sim.heel_strikes().len(), (n + 1).min(MAX_HEEL_STRIKES));
        assert_eq!(sim.first_heel_strike_index(), (n + 1).saturating_sub(64));
        let t = sim.time_since_heel_strike().expect("after a heel strike");
        assert!((0.0..=SAMPLE_DT).contains(&t), "{t}");
    }
    // Each start is the previous stride's post-impact state, on φ = 2θ.
    let records: Vec<_> = sim.history().collect();
    let strikes = sim.heel_strikes();
    for r in records.iter().filter(|r| r.next.is_some()) {
        let k = r.index + 1 - sim.first_heel_strike_index();
        assert_eq!(Some(strikes[k]), r.next);
        assert!((strikes[k].phi - 2.0 * strikes[k].theta).abs() < 1e-12);
    }
    assert!(sim.phase_history().count() <= PHASE_HISTORY);
    let newest = sim.phase_history().last().expect("phase");
    let current = sim.history().last().expect("current");
    assert_eq!(newest.len(), current.samples.len());
    assert_eq!(
        newest[0],
        [current.samples[0].state.theta, current.samples[0].state.phi]
    );
    // A reset forgets them.
    sim.reset();
    assert_eq!(sim.heel_strikes().len(), 1);
    assert_eq!(sim.history().count(), 1);
}

#[test]
fn a_push_is_recorded_with_its_stride() {
    let mut sim = walker();
    play_strides(&mut sim, 3);
    assert_eq!(sim.last_push_stride(), None);
    sim.push(limit_cycle_lab::sim::DisturbanceKind::ThetaDot, -0.05);
    play_strides(&mut sim, 1);
    assert_eq!(sim.last_push_stride(), Some(4));
    let pushed = sim.history().last().expect("record");
    assert!(pushed.pushed && pushed.index == 4);
    let before = sim.history().find(|r| r.index == 3).expect("stride 3");
    let post = before.next.expect("stride 3 ended");
    let start = *sim.heel_strikes().last().expect("start");
    assert_eq!(start.theta, post.theta);
    assert_eq!(start.theta_dot, post.theta_dot * 1.05, "θ̇ ← θ̇(1 − mag)");
    assert_eq!(pushed.samples[0].state, start);
    play_strides(&mut sim, 2);
    assert_eq!(sim.last_push_stride(), Some(4));
    assert_eq!(sim.steps() - 4, 2, "two strides ago");
}

#[test]
fn start_from_refuses_bad_states_and_resets() {
    let mut sim = walker();
    play_strides(&mut sim, 2);
    for bad in [
        State {
            theta: f64::NAN,
            ..State::THESIS_X0
        },
        State {
            phi_dot: f64::INFINITY,
            ..State::THESIS_X0
        },
        State {
            theta: std::f64::consts::FRAC_PI_2,
            ..State::THESIS_X0
        },
        State {
            theta: -2.0,
            ..State::THESIS_X0
        },
    ] {
        let e = sim.start_from(bad).expect_err("refused");
        assert!(e.contains("finite") || e.contains("π/2"), "{e}");
        assert_eq!(sim.steps(), 2, "nothing changed");
        assert_eq!(sim.start(), State::THESIS_X0);
    }
    let fp = passive_gait(*model(0.004).params(), StepOptions::default()).expect("gait");
    sim.start_from(fp.state).expect("accepted");
    assert_eq!((sim.steps(), sim.time()), (0, 0.0));
    assert_eq!(sim.heel_strikes(), &[fp.state]);
    assert_eq!(sim.current_state(), fp.state);
    play_strides(&mut sim, 1);
    let s = sim.heel_strikes()[1];
    assert!((s.theta - fp.state.theta).abs() < 1e-8, "on the cycle");
    sim.reset();
    assert_eq!(
        sim.heel_strikes(),
        &[fp.state],
        "a reset keeps the new start"
    );
}

#[test]
fn a_fall_has_no_jump_and_playback_stays_one_stride_per_call() {
    // Uphill the passive walker falls back in its first stride.
    let mut sim = WalkerSim::new(model(-0.004), State::THESIS_X0);
    let before = sim.steps();
    sim.advance(10.0);
    assert!(sim.steps() <= before + 1);
    for _ in 0..2000 {
        sim.advance(1.0 / 60.0);
    }
    assert!(sim.is_fallen(), "falls uphill");
    let r = sim.history().last().expect("record");
    assert_eq!((r.end, r.next), (None, None));
    let n = sim.heel_strikes().len();
    sim.advance(1.0);
    sim.one_stride();
    assert_eq!(sim.heel_strikes().len(), n);
    // On the reference model a long frame still simulates one stride at most.
    let mut sim = walker();
    sim.advance(5.0);
    assert_eq!(sim.steps(), 1);
    assert!(sim.clock() <= SAMPLE_DT);
}

#[test]
fn the_passive_cycle_is_passive_gaits_fixed_point_closed_by_its_impact() {
    let m = model(0.004);
    let t = now();
    let mut cache = CycleCache::default();
    let cycle = cache.get(&m, None).expect("a cycle").clone();
    let ms = t.elapsed().as_secs_f64() * 1e3;
    println!("passive cycle at 0.004: {ms:.2} ms");
    let fp = passive_gait(*m.params(), StepOptions::default()).expect("gait");
    assert_eq!(cycle.fixed_point, fp);
    assert!(cycle.fixed_point.stable());
    let first = cycle.orbit.first().expect("orbit");
    let last = cycle.orbit.last().expect("orbit");
    assert_eq!((first.t, first.state), (0.0, fp.state));
    assert_eq!(last.state, cycle.pre_impact);
    assert!((last.t - fp.step_time).abs() < 1e-12);
    assert!(cycle.orbit.len() as f64 >= fp.step_time / ORBIT_SAMPLE_DT);
    let gaps = cycle.orbit.windows(2).map(|w| w[1].t - w[0].t);
    assert!(
        gaps.clone()
            .all(|g| g > 0.0 && g <= ORBIT_SAMPLE_DT + 1e-12)
    );
    let back = impact::heel_strike(&m, cycle.pre_impact)
        .expect("impact")
        .next;
    for (a, b) in back.to_array().iter().zip(fp.state.to_array()) {
        assert!(
            (a - b).abs() < 1e-8,
            "impact gives {back:?}, x* {:?}",
            fp.state
        );
    }
    assert_eq!(cycle.stance.len(), cycle.orbit.len());
    assert_eq!(cycle.stance[0], [fp.state.theta, fp.state.theta_dot]);
    assert_eq!(cycle.swing[0], [fp.state.phi, fp.state.phi_dot]);
}

/// Asks `cache` as a page would, once a frame, for `n` frames.
fn frames(cache: &mut CycleCache, m: &Swm, policy: Option<&Policy>, n: usize) {
    for _ in 0..n {
        cache.get(m, policy);
    }
}

#[test]
fn the_cycle_is_recomputed_only_on_a_change_and_unstable_ones_are_kept() {
    let mut cache = CycleCache::default();
    frames(&mut cache, &model(0.004), None, 3 * REFRESH_CALLS);
    assert_eq!(cache.computations(), 1);
    assert!(cache.is_current());
    for slope in [0.016, 0.0195] {
        let t = now();
        frames(&mut cache, &model(slope), None, REFRESH_CALLS);
        let ms = t.elapsed().as_secs_f64() * 1e3;
        println!("passive cycle at {slope}: {ms:.2} ms");
        let c = cache.get(&model(slope), None).expect("period-one exists");
        assert!(!c.fixed_point.stable(), "beyond the first period doubling");
        assert!(cache.is_current());
    }
    assert_eq!(cache.computations(), 3);
    // A change right after a computation waits: the last cycle meanwhile.
    frames(&mut cache, &model(0.01), None, 1);
    assert!(cache.is_current() && cache.computations() == 4);
    let at = |c: Option<&Cycle>| c.map(|c| c.fixed_point.state.theta);
    let before = at(cache.get(&model(0.01), None));
    assert_eq!(at(cache.get(&model(0.012), None)), before);
    assert!(!cache.is_current());
    frames(&mut cache, &model(0.012), None, REFRESH_CALLS - 3);
    assert!(!cache.is_current() && cache.computations() == 4);
    frames(&mut cache, &model(0.012), None, 1);
    assert!(cache.is_current() && cache.computations() == 5);
    assert_ne!(at(cache.get(&model(0.012), None)), before);
    // A slider drag, a new slope every frame: one computation per REFRESH_CALLS.
    for k in 0..4 * REFRESH_CALLS {
        cache.get(&model(0.005 + 1e-5 * k as f64), None);
    }
    assert_eq!(cache.computations(), 5 + 4);
    frames(&mut cache, &model(-0.004), None, REFRESH_CALLS);
    assert!(cache.get(&model(-0.004), None).is_none(), "uphill: none");
    let e = cache.error().expect("why");
    assert!(e.contains("no fixed point") || e.contains("fall"), "{e}");
}

fn fitted(case: Case) -> (Swm, Policy) {
    static DATA: std::sync::OnceLock<TrainingData> = std::sync::OnceLock::new();
    let data = DATA.get_or_init(|| TrainingData::generate().expect("data"));
    let target = case.params().expect("case");
    let fit = fit_policy(data, &target, PolicyForm::Pf, &FitSettings::default());
    (Swm::new(target).expect("model"), fit.expect("fit").policy)
}

#[test]
fn a_fitted_policy_has_its_cycle_and_a_new_weight_recomputes_it() {
    let (m, policy) = fitted(Case::SlopeModified);
    // At the thesis tolerances Newton fails for this PF (its stride map jitters).
    assert!(Cycle::compute_with(&m, Some(&policy), false).is_err());
    let mut cache = CycleCache::default();
    let t = now();
    let c = cache.get(&m, Some(&policy)).expect("the fit walks").clone();
    let ms = t.elapsed().as_secs_f64() * 1e3;
    println!("policy cycle (tight retry): {ms:.2} ms");
    let tight = StepOptions::with_tolerances(limit_cycle_lab::integrate::Tolerances::TIGHT);
    let StepOutcome::HeelStrike(hs) = step(&m, &policy, c.fixed_point.state, &tight).expect("step")
    else {
        panic!("falls from x*");
    };
    assert!((hs.next.theta - c.fixed_point.state.theta).abs() < 1e-8);
    assert_eq!(c.orbit.last().map(|s| s.state), Some(hs.end));
    frames(&mut cache, &m, Some(&policy), REFRESH_CALLS);
    assert_eq!(cache.computations(), 1);
    // Learning: a new weight every frame. The quick attempts fail and keep
    // the last cycle; the tight retry waits until the policy rests.
    let policies: Vec<Policy> = (0..3 * REFRESH_CALLS)
        .map(|k| {
            let mut w = policy.weights().to_vec();
            w[0] += 1e-6 * (k + 1) as f64;
            policy.with_weights(w).expect("weights")
        })
        .collect();
    let t = now();
    for p in &policies {
        let shown = cache.get(&m, Some(p)).expect("the last cycle meanwhile");
        let d = (shown.fixed_point.state.theta - c.fixed_point.state.theta).abs();
        assert!(d < 1e-3, "{d}");
    }
    let ms = t.elapsed().as_secs_f64() * 1e3 / policies.len() as f64;
    println!("policy cycle while learning: {ms:.3} ms per frame on average");
    assert_eq!(cache.computations(), 1 + 3);
    assert!(!cache.is_current());
    let last = policies.last().expect("policy");
    frames(&mut cache, &m, Some(last), SETTLE_CALLS - 1);
    let before = cache.computations();
    assert!(
        before <= 1 + 3 + SETTLE_CALLS / REFRESH_CALLS,
        "quick attempts only"
    );
    let retried = !cache.is_current();
    frames(&mut cache, &m, Some(last), REFRESH_CALLS + 1);
    assert!(cache.is_current(), "once the policy rests");
    let n = cache.computations();
    if retried {
        assert_eq!(n, before + 1, "the tight retry, once");
    }
    let shown = cache.get(&m, Some(last)).expect("the new policy's cycle");
    let fresh = Cycle::compute(&m, Some(last)).expect("cycle");
    assert!(*shown == fresh && shown.fixed_point != c.fixed_point);
    frames(&mut cache, &m, None, REFRESH_CALLS);
    assert_eq!(cache.computations(), n + 1, "passive is another key");
    // At the thesis tolerances this PF's heel strikes jitter by ~1e-3 rad
    // (settling to a period 4 of the integrator's): the tight walk decides.
    assert!(Attractor::compute_with(&m, Some(&policy), false).is_err());
    let t = now();
    let a = Attractor::compute(&m, Some(&policy)).expect("walks");
    let ms = t.elapsed().as_secs_f64() * 1e3;
    println!("policy attractor (tight): {ms:.2} ms");
    assert_eq!((a.period, a.fall, a.tight), (Some(1), None, true), "{a:?}");
    assert!((a.thetas[0] - c.fixed_point.state.theta).abs() < 1e-6);
}

#[test]
fn a_policy_that_settles_has_period_one() {
    let (m, policy) = fitted(Case::MassModified);
    let t = now();
    let a = Attractor::compute(&m, Some(&policy)).expect("walks");
    println!(
        "policy attractor: {:.2} ms",
        t.elapsed().as_secs_f64() * 1e3
    );
    assert_eq!((a.period, a.fall, a.tight), (Some(1), None, false), "{a:?}");
    let c = Cycle::compute(&m, Some(&policy)).expect("cycle");
    assert!(c.fixed_point.stable());
    // The attractor is walked at the thesis' tolerances (rtol 1e-3), as the
    // walker on screen; the cycle under a policy is found at tight ones, as
    // `lcl reproduce` finds it. They agree to the thesis' integration error
    // (4.8e-5 rad here).
    let d = (a.thetas[0] - c.fixed_point.state.theta).abs();
    assert!(
        d < 1e-4,
        "θ of the attractor and the cycle differ by {d:e} rad"
    );
}

fn attractor(slope: f64) -> Attractor {
    let t = now();
    let a = Attractor::compute(&model(slope), None).expect("attractor");
    let ms = t.elapsed().as_secs_f64() * 1e3;
    println!(
        "attractor at {slope}: {ms:.2} ms, {:?} after {}",
        a.period, a.transient
    );
    a
}

#[test]
fn the_attractor_shows_the_first_period_doubling() {
    for slope in [0.004, 0.0145] {
        let a = attractor(slope);
        assert_eq!((a.period, a.fall), (Some(1), None), "γ = {slope}: {a:?}");
        assert_eq!(a.thetas.len(), 16);
    }
    let a = attractor(0.016);
    assert_eq!(a.period, Some(2), "{a:?}");
    let split = (a.thetas[0] - a.thetas[1]).abs();
    assert!(
        split > 1e3 * PERIOD_TOLERANCE,
        "two distinct strides: {split}"
    );
    let cycle = Cycle::compute(&model(0.016), None).expect("unstable cycle");
    let x = cycle.fixed_point.state.theta;
    let (lo, hi) = (a.thetas[0].min(a.thetas[1]), a.thetas[0].max(a.thetas[1]));
    assert!(lo < x && x < hi, "the period-two pair straddles θ* = {x}");
    // Next to the doubling the walk goes on until it settles.
    let a = attractor(0.015);
    assert_eq!(a.period, Some(2), "{a:?}");
    assert!(a.transient > 100);
    // The cache: once per model.
    let mut cache = AttractorCache::default();
    for _ in 0..2 * REFRESH_CALLS {
        cache.get(&model(0.016), None);
    }
    assert_eq!(cache.computations(), 1);
    // Uphill the walk from x0 falls: no period.
    for _ in 0..REFRESH_CALLS {
        cache.get(&model(-0.004), None);
    }
    assert!(cache.is_current());
    let a = cache
        .get(&model(-0.004), None)
        .expect("a fall is an answer");
    assert_eq!(a.period, None);
    assert!(a.fall.is_some());
}

#[test]
fn periods_are_found_only_where_the_thetas_repeat() {
    let seq = |f: &dyn Fn(usize) -> f64| (0..16).map(f).collect::<Vec<f64>>();
    let tol = PERIOD_TOLERANCE;
    assert_eq!(period_of(&seq(&|_| 0.2), tol), Some(1));
    assert_eq!(
        period_of(&seq(&|k| 0.2 + 0.01 * (k % 2) as f64), tol),
        Some(2)
    );
    assert_eq!(
        period_of(&seq(&|k| [0.2, 0.21, 0.19, 0.22][k % 4]), tol),
        Some(4)
    );
    assert_eq!(
        period_of(&seq(&|k| 0.2 + 1e-3 * ((k % 8) as f64)), tol),
        Some(8)
    );
    assert_eq!(
        period_of(&seq(&|k| (k as f64 * 1.3).sin()), tol),
        None,
        "chaos"
    );
    assert_eq!(
        period_of(&seq(&|k| 0.2 + 2e-6 * k as f64), tol),
        None,
        "drifting"
    );
    assert_eq!(
        period_of(&seq(&|k| 0.2 + 0.5e-6 * (k % 2) as f64), tol),
        Some(1)
    );
    assert_eq!(period_of(&[0.2], tol), None, "too short");
    assert_eq!(
        period_of(&[0.2, 0.21, 0.2], tol),
        None,
        "two full periods needed"
    );
    assert_eq!(period_of(&[], tol), None);
    assert_eq!(period_of(&[f64::NAN; 16], tol), None);
}
