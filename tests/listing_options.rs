//! The listing's options beyond the paper: the "odezero" retry at atol 1e-8,
//! rtol 1e-5 (Section 5.1), the swing-leg disturbance (`disturbance.which = 4`),
//! the per-sample weights λ_p, λ_e (D-2-2), and the learned policy taken from
//! the updated ones (`RL_log.D`, D-3-1).
#![cfg(not(target_arch = "wasm32"))]

use std::sync::OnceLock;

use limit_cycle_lab::control::PolicyForm;
use limit_cycle_lab::gait::{robustness, robustness_of};
use limit_cycle_lab::integrate::Tolerances;
use limit_cycle_lab::learn::{Power, PowerSettings};
use limit_cycle_lab::model::{Case, State, Swm};
use limit_cycle_lab::sim::{
    DisturbanceKind, FallReason, Passive, Push, StepOptions, StepOutcome, WalkSpec, step, walk,
};
use limit_cycle_lab::synthesis::least_squares::Weighting;
use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};

fn data() -> &'static TrainingData {
    static DATA: OnceLock<TrainingData> = OnceLock::new();
    DATA.get_or_init(|| TrainingData::generate().expect("training data"))
}

#[test]
fn a_broken_down_step_is_retried_at_the_retry_tolerances_when_asked() {
    // An integrator that gives up after 5 attempted steps breaks down in every step.
    let starved = Tolerances {
        max_steps: 5,
        ..Tolerances::THESIS
    };
    let off = StepOptions::with_tolerances(starved);
    let model = Swm::reference();
    let Ok(StepOutcome::Fall(f)) = step(&model, &Passive, State::THESIS_X0, &off) else {
        panic!("the starved integrator should fail");
    };
    assert_eq!(f.reason, FallReason::Integrator);
    assert!(!f.retried);
    let on = StepOptions {
        retry: Some(Tolerances::RETRY),
        ..off
    };
    let Ok(StepOutcome::HeelStrike(h)) = step(&model, &Passive, State::THESIS_X0, &on) else {
        panic!("the retry should reach the heel strike");
    };
    assert!(h.retried);
    // The retry is the step at the retry tolerances, with both attempts' work.
    let Ok(StepOutcome::HeelStrike(r)) = step(
        &model,
        &Passive,
        State::THESIS_X0,
        &StepOptions::with_tolerances(Tolerances::RETRY),
    ) else {
        panic!("heel strike");
    };
    assert_eq!((h.next, h.step_time), (r.next, r.step_time));
    assert_eq!(h.stats.rhs_evals, r.stats.rhs_evals + f.stats.rhs_evals);
    let w = walk(&model, &Passive, WalkSpec::new(State::THESIS_X0, 3), &on).expect("valid");
    assert_eq!(w.retries(), 3);
    // Off by default, and a step that does not break down is not retried.
    assert_eq!(StepOptions::default().retry, None);
    let w = walk(
        &model,
        &Passive,
        WalkSpec::new(State::THESIS_X0, 3),
        &StepOptions::thesis_with_retry(),
    );
    assert_eq!(w.expect("valid").retries(), 0);
}

#[test]
fn the_swing_leg_disturbance_scales_phi_dot() {
    let model = Swm::reference();
    let options = StepOptions::default();
    let theta = walk(
        &model,
        &Passive,
        WalkSpec::new(State::THESIS_X0, 10).pushed(Push {
            kind: DisturbanceKind::ThetaDot,
            fraction: -0.05,
        }),
        &options,
    );
    let plain = walk(
        &model,
        &Passive,
        WalkSpec::new(State::THESIS_X0, 10).pushed(Push::theta_dot(-0.05)),
        &options,
    );
    assert_eq!(theta, plain, "θ̇ is today's disturbance");
    let phi = walk(
        &model,
        &Passive,
        WalkSpec::new(State::THESIS_X0, 1).pushed(Push {
            kind: DisturbanceKind::PhiDot,
            fraction: 2.0,
        }),
        &options,
    )
    .expect("valid");
    let start = phi.steps.first().map(|s| s.start).expect("one step");
    assert_eq!(start.phi_dot, State::THESIS_X0.phi_dot * (1.0 - 2.0));
    assert_eq!(start.theta_dot, State::THESIS_X0.theta_dot);
    let r_theta = robustness(&model, &Passive, State::THESIS_X0, 10, &options).expect("walks");
    let r_same = robustness_of(
        &model,
        &Passive,
        State::THESIS_X0,
        (10, DisturbanceKind::ThetaDot),
        &options,
    );
    assert_eq!(Ok(r_theta), r_same);
    let r_phi = robustness_of(
        &model,
        &Passive,
        State::THESIS_X0,
        (10, DisturbanceKind::PhiDot),
        &options,
    )
    .expect("walks");
    assert_ne!(r_phi, r_theta);
    assert_eq!(
        DisturbanceKind::parse("phi-dot"),
        Ok(DisturbanceKind::PhiDot)
    );
    assert!(DisturbanceKind::parse("psi-dot").is_err());
}

#[test]
fn sample_weights_of_one_change_nothing_and_others_change_the_fit() {
    let d = data();
    let on = d.samples.iter().filter(|s| s.on_cycle()).count();
    assert!(
        on > 0 && on < d.samples.len(),
        "{on} of {} on the cycle",
        d.samples.len()
    );
    let target = Case::SlopeModified.params().expect("case");
    let fit = |param: PolicyForm, w: Option<Weighting>| {
        let settings = FitSettings {
            weighting: w,
            ..FitSettings::default()
        };
        fit_policy(d, &target, param, &settings)
            .expect("fit")
            .policy
    };
    for param in [PolicyForm::Unconstrained, PolicyForm::Pf] {
        let unit = fit(param, None);
        let ones = fit(param, Some(Weighting::samples(1.0, 1.0)));
        assert_eq!(ones.weights(), unit.weights(), "{param:?}");
        let cycle = fit(param, Some(Weighting::samples(1.0, 0.1)));
        assert_ne!(cycle.weights(), unit.weights(), "{param:?}");
    }
}

#[test]
fn the_learned_policy_is_the_best_updated_one_never_the_initial() {
    let target = Case::SlopeModified.params().expect("case");
    let initial = fit_policy(
        data(),
        &target,
        PolicyForm::Unconstrained,
        &FitSettings::default(),
    )
    .expect("fit")
    .policy;
    let settings = PowerSettings {
        batch: 10,
        elite: 3,
        iterations: 4,
        // The paper's σ²: the first updates make the noise-free return worse.
        variance_start: 1e-6,
        variance_end: 1e-11,
        ..PowerSettings::paper()
    };
    let w0 = initial.weights().to_vec();
    let mut power = Power::new(Swm::new(target).expect("model"), initial, settings, 0).expect("ok");
    assert!(power.best_updated().is_none());
    while power.next_iter().is_some() {}
    let returns = power.returns().to_vec();
    let (policy, j, i) = power.best_updated().expect("updated");
    assert!((1..=4).contains(&i));
    assert_eq!(j, returns[i]);
    assert!(returns[1..].iter().all(|&r| r <= j));
    assert!(
        returns[1..i].iter().all(|&r| r < j),
        "the first of equal returns"
    );
    assert_ne!(policy.weights(), w0.as_slice());
    // With these variances the initial policy is the best seen: `best()`
    // (`--select best-seen`) returns it, at iteration 0.
    assert_eq!(power.best().1, returns[0]);
    assert_eq!(power.best_iteration(), 0);
    assert_eq!(power.best().0.weights(), w0.as_slice());
}
