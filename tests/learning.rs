//! PoWER: the update on a hand-computed batch, the variance schedule, each reward
//! term, determinism, and that learning improves the slope-modified PF policy.
#![cfg(not(target_arch = "wasm32"))]

use limit_cycle_lab::control::PolicyForm;
use limit_cycle_lab::learn::power::power_update;
use limit_cycle_lab::learn::reward::{RewardWeights, StepFacts, step_reward};
use limit_cycle_lab::learn::{EpisodeSettings, Power, PowerSettings};
use limit_cycle_lab::model::{Case, State, Swm};
use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};

#[test]
fn update_rule_on_a_hand_computed_batch() {
    let eps = vec![
        vec![1.0, 0.0],
        vec![0.0, 1.0],
        vec![2.0, 2.0],
        vec![-1.0, 5.0],
    ];
    let returns = [1.0, 3.0, 0.0, 0.5];
    // Elite 2: episodes 1 (J = 3) and 0 (J = 1): (3·[0, 1] + 1·[1, 0]) / (4 + 1e-10).
    let d = power_update(&eps, &returns, 2);
    let den = 4.0 + 1e-10;
    assert!(
        (d[0] - 1.0 / den).abs() < 1e-15 && (d[1] - 3.0 / den).abs() < 1e-15,
        "{d:?}"
    );
    // All zero returns: no step (the 1e-10 guards the division).
    let z = power_update(&eps, &[0.0; 4], 2);
    assert_eq!(z, vec![0.0, 0.0]);
    // Ties go to the lower index.
    let t = power_update(&eps, &[2.0, 2.0, 2.0, 2.0], 1);
    assert!((t[0] - 1.0).abs() < 1e-9 && t[1].abs() < 1e-9);
}

#[test]
fn variance_schedule_endpoints() {
    let s = PowerSettings {
        iterations: 20,
        variance_start: 1e-6,
        variance_end: 1e-11,
        ..PowerSettings::paper()
    };
    assert_eq!(s.variance(0), 1e-6);
    assert_eq!(s.variance(20), 1e-11);
    assert!((s.variance(10) - 0.5 * (1e-6 + 1e-11)).abs() < 1e-18);
}

fn facts(start: State, next: State, step_time: f64, rms: [f64; 2]) -> StepFacts {
    StepFacts {
        start,
        next,
        step_time,
        rms_torque: rms,
    }
}

#[test]
fn reward_terms_one_by_one() {
    let x0 = State::THESIS_X0;
    let w = RewardWeights::LISTING;
    let t0 = w.t0;
    // Perfect step: R_step.
    assert_eq!(step_reward(&w, x0, &[facts(x0, x0, t0, [0.0; 2])]), 1.0);
    // Δθ = 0.1 against x0: − R_Δ Δθ² = −0.1.
    let off = State {
        theta: x0.theta + 0.1,
        ..x0
    };
    assert!((step_reward(&w, x0, &[facts(x0, off, t0, [0.0; 2])]) - 0.9).abs() < 1e-12);
    // Δθ̇ = 0.1: the same.
    let fast = State {
        theta_dot: x0.theta_dot + 0.1,
        ..x0
    };
    assert!((step_reward(&w, x0, &[facts(x0, fast, t0, [0.0; 2])]) - 0.9).abs() < 1e-12);
    // Step times 0.03 and 0.04 s off: R_t · ‖(0.03, 0.04)‖ = 0.05 on the second step.
    let two = [
        facts(x0, x0, t0 + 0.03, [0.0; 2]),
        facts(x0, x0, t0 - 0.04, [0.0; 2]),
    ];
    assert!((step_reward(&w, x0, &two) - 0.95).abs() < 1e-12);
    // RMS torques: 10·0.01 + 100·0.001 = 0.2.
    assert!((step_reward(&w, x0, &[facts(x0, x0, t0, [0.01, 0.001])]) - 0.8).abs() < 1e-12);
    // Clipped at zero.
    assert_eq!(step_reward(&w, x0, &[facts(x0, x0, t0, [1.0, 1.0])]), 0.0);

    let p = RewardWeights::PAPER;
    // Paper set: Δ against this step's start, absolute values, R_τ‖τ̄‖.
    let start = State {
        theta: x0.theta - 0.01,
        ..x0
    };
    assert!((step_reward(&p, x0, &[facts(start, x0, t0, [0.0; 2])]) - 0.9).abs() < 1e-12);
    assert!((step_reward(&p, x0, &[facts(x0, x0, t0 - 0.1, [0.0; 2])]) - 0.9).abs() < 1e-12);
    assert!((step_reward(&p, x0, &[facts(x0, x0, t0, [0.03, 0.04])]) - 0.75).abs() < 1e-12);
}

fn learner(seed: u64, settings: PowerSettings) -> Power {
    static DATA: std::sync::OnceLock<TrainingData> = std::sync::OnceLock::new();
    let data = DATA.get_or_init(|| TrainingData::generate().expect("data"));
    let target = Case::SlopeModified.params().expect("case");
    let initial = fit_policy(data, &target, PolicyForm::Pf, &FitSettings::default())
        .expect("fit")
        .policy;
    Power::new(Swm::new(target).expect("model"), initial, settings, seed).expect("settings")
}

#[test]
fn same_seed_same_curve_different_seed_different_curve() {
    let s = PowerSettings {
        batch: 10,
        elite: 3,
        iterations: 3,
        variance_start: 1e-8,
        variance_end: 1e-13,
        ..PowerSettings::paper()
    };
    let run = |seed| {
        let mut p = learner(seed, s);
        while p.next_iter().is_some() {}
        p.returns().to_vec()
    };
    let (a, b, c) = (run(5), run(5), run(6));
    assert_eq!(
        a.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
        b.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    );
    assert_ne!(a, c);
    assert_eq!(a[0], c[0], "the initial return does not depend on the seed");
}

#[test]
fn a_runs_returns_are_reserved_when_it_starts() {
    let s = PowerSettings {
        batch: 2,
        elite: 1,
        iterations: 40,
        ..PowerSettings::paper()
    };
    let mut p = learner(3, s);
    let first = p.returns().as_ptr();
    while p.next_iter().is_some() {
        let now = p.returns().as_ptr();
        assert_eq!(now, first, "the returns were reallocated while learning");
    }
    assert_eq!(p.returns().len(), 41);
}

#[test]
fn advancing_in_slices_equals_whole_iterations() {
    let s = PowerSettings {
        batch: 9,
        elite: 3,
        iterations: 2,
        variance_start: 1e-8,
        variance_end: 1e-13,
        ..PowerSettings::paper()
    };
    let mut whole = learner(3, s);
    while whole.next_iter().is_some() {}
    let mut sliced = learner(3, s);
    while !sliced.is_finished() {
        sliced.advance(4);
    }
    assert_eq!(whole.returns(), sliced.returns());
    assert_eq!(whole.policy().weights(), sliced.policy().weights());
}

thread_local! {
    static TICKS: std::cell::Cell<f64> = const { std::cell::Cell::new(0.0) };
}

/// A clock that reads 1 ms later at every look: a step's slicing is then exact.
fn ticking_ms() -> f64 {
    TICKS.with(|t| {
        t.set(t.get() + 1.0);
        t.get()
    })
}

/// `Job::step` runs episodes until the caller's deadline (one look at the
/// clock after each, at least one), and the sliced run equals the whole one.
#[test]
fn job_steps_stop_at_the_budget_and_equal_whole_iterations() {
    use limit_cycle_lab::job::{Budget, Job, Progress};
    let s = PowerSettings {
        batch: 9,
        elite: 3,
        iterations: 2,
        variance_start: 1e-8,
        variance_end: 1e-13,
        ..PowerSettings::paper()
    };
    let mut whole = learner(3, s);
    while whole.next_iter().is_some() {}
    let mut sliced = learner(3, s);
    let mut reports = Vec::new();
    let mut steps = 0;
    loop {
        let before = sliced.episodes_left_in_iteration();
        // From now, 3 ms: looks after episodes 1 and 2 find time left, after 3 none.
        match sliced.step((), &Budget::from_now(ticking_ms, 3.0)) {
            Progress::Done(Some(r)) => reports.push(r),
            Progress::Done(None) => break,
            Progress::Working => {
                assert_eq!(before - sliced.episodes_left_in_iteration(), 3);
            }
        }
        steps += 1;
        assert!(steps < 100, "the run never finished");
    }
    assert_eq!(reports.len(), 2);
    // 9 perturbed episodes an iteration (the noise-free one ends the ninth's
    // step): 3 + 3 + 3, twice.
    assert_eq!(steps, 6);
    assert_eq!(whole.returns(), sliced.returns());
    assert_eq!(whole.policy().weights(), sliced.policy().weights());
}

/// The sweep (`lcl sweep`, assets/sweep.json) found σ²_start = 1e-9 among the
/// best for the slope-modified PF policy; the paper's 1e-6 makes it worse.
#[test]
fn learning_improves_the_slope_modified_pf_policy() {
    let s = PowerSettings {
        iterations: 20,
        variance_start: 1e-9,
        variance_end: 1e-14,
        episode: EpisodeSettings::default(),
        ..PowerSettings::paper()
    };
    let seeds = 0..5u64;
    let finals: Vec<(f64, f64)> = seeds
        .map(|seed| {
            let mut p = learner(seed, s);
            while p.next_iter().is_some() {}
            (p.returns()[0], *p.returns().last().expect("curve"))
        })
        .collect();
    let j0 = finals[0].0;
    let mean = finals.iter().map(|f| f.1).sum::<f64>() / finals.len() as f64;
    // Margin 0.05 (about 1 % of J0 ≈ 5.68; the sweep measured +0.18 after 30 iterations).
    assert!(
        mean > j0 + 0.05,
        "mean return after 20 iterations {mean:.4} vs J0 {j0:.4}"
    );
}

#[test]
fn an_episode_that_falls_at_once_returns_plus_zero() {
    // Lying down already: the first step falls, no step earns a reward, and the
    // return is +0 (printed "0.0000", not "-0.0000").
    let settings = EpisodeSettings {
        start: State {
            theta: 1.56,
            phi: 0.3,
            theta_dot: -0.5,
            phi_dot: 0.0,
        },
        ..EpisodeSettings::default()
    };
    let e = limit_cycle_lab::learn::rollout(
        &Swm::reference(),
        &limit_cycle_lab::sim::Passive,
        &settings,
    );
    assert!(e.fell && e.rewards.is_empty());
    assert_eq!(e.ret.to_bits(), 0.0f64.to_bits(), "return {:?}", e.ret);
}
