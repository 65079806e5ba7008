//! Walks, falls and the limit cycle against the thesis and Garcia et al. (1998).
#![cfg(not(target_arch = "wasm32"))]

use limit_cycle_lab::gait::{GaitTracker, passive_gait, robustness, stride_map};
use limit_cycle_lab::integrate::Tolerances;
use limit_cycle_lab::model::{State, Swm, SwmParams};
use limit_cycle_lab::sim::{
    Controller, FallReason, Passive, SimError, StepOptions, StepOutcome, apply_disturbance, step,
    walk,
};
use limit_cycle_lab::sim::{Push, WalkSpec};

#[test]
fn thesis_x0_converges_to_a_limit_cycle() {
    let w = walk(
        &Swm::reference(),
        &Passive,
        WalkSpec::new(State::THESIS_X0, 40),
        &StepOptions::default(),
    )
    .expect("valid");
    assert!(w.walked());
    let a = w.steps[38].next.to_array();
    let b = w.steps[39].next.to_array();
    let change = a
        .iter()
        .zip(b)
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max);
    assert!(change < 1e-7, "not converged: {change}");
    let first_change = (w.steps[0].next.theta_dot - w.steps[1].next.theta_dot).abs();
    assert!(
        first_change > 1e-4,
        "x0 is not already on the cycle ({first_change})"
    );
}

#[test]
fn thesis_robustness_is_minus_five_percent() {
    let r = robustness(
        &Swm::reference(),
        &Passive,
        State::THESIS_X0,
        10,
        &StepOptions::default(),
    )
    .expect("walks");
    assert_eq!(r.negative, -0.05);
    assert!(r.negative_boundary <= -0.05 && r.negative_boundary > -0.06);
    assert!(r.positive >= 0.0 && r.positive_boundary >= r.positive);
    // Just past the boundary the walker falls.
    let past = walk(
        &Swm::reference(),
        &Passive,
        WalkSpec::new(State::THESIS_X0, 10).pushed(Push::theta_dot(r.negative_boundary - 1e-6)),
        &StepOptions::default(),
    )
    .expect("valid");
    assert!(!past.walked());
}

#[test]
fn fixed_point_is_the_stable_long_period_gait() {
    let options = StepOptions::with_tolerances(Tolerances::TIGHT);
    let fp = passive_gait(SwmParams::default(), options).expect("gait exists");
    let x = [fp.state.theta, fp.state.theta_dot, fp.state.phi_dot];
    let (px, _) = stride_map(&Swm::reference(), &Passive, x, &options).expect("walks");
    for i in 0..3 {
        assert!((px[i] - x[i]).abs() < 1e-11, "P(x*) ≠ x*: {px:?} vs {x:?}");
    }
    assert!(
        fp.stable() && fp.spectral_radius > 0.5 && fp.spectral_radius < 0.7,
        "{fp:?}"
    );
    // Long period: ≈ 3.85 in Garcia's time units √(L/g), i.e. ≈ 1.22 s here.
    assert!((fp.step_time - 1.218).abs() < 2e-3, "{}", fp.step_time);
    assert!((fp.state.theta - 0.1533).abs() < 1e-3);
}

/// Garcia et al. (1998): the period-one gait loses stability by period doubling near γ ≈ 0.015.
#[test]
fn period_doubling_near_garcias_slope() {
    let mut tracker =
        GaitTracker::new(SwmParams::default(), StepOptions::default()).expect("base gait");
    let at = |t: &mut GaitTracker, s: f64| t.solve(s).expect("gait continues");
    let before = at(&mut tracker, 0.014);
    let after = at(&mut tracker, 0.016);
    assert!(
        before.stable() && !after.stable(),
        "{} {}",
        before.spectral_radius,
        after.spectral_radius
    );
    // The critical eigenvalue is real and negative: a flip (period-doubling) bifurcation.
    assert!(after.eigenvalues[0].im == 0.0 && after.eigenvalues[0].re < -1.0);
    // Still the long-period branch: step time varies slowly with slope.
    assert!((after.step_time - before.step_time).abs() < 0.01);
}

#[test]
fn no_passive_gait_uphill_is_an_error() {
    let err = passive_gait(
        SwmParams::with_slope_and_foot_mass(-0.002, 0.001),
        StepOptions::default(),
    );
    assert!(err.is_err());
    assert!(err.unwrap_err().to_string().contains("no fixed point"));
}

#[test]
fn each_fall_reason_is_reachable() {
    let m = Swm::reference();
    let o = StepOptions::default();
    let fall_of = |x: State| match step(&m, &Passive, x, &o).expect("valid") {
        StepOutcome::Fall(f) => f.reason,
        StepOutcome::HeelStrike(hs) => panic!("walked: {hs:?}"),
    };
    // Too slow: the hip never gets over the stance foot and falls back.
    let slow = fall_of(State::on_section(0.15, -0.2, 0.0));
    assert!(
        matches!(
            slow,
            FallReason::Timeout | FallReason::Angle | FallReason::Liftoff
        ),
        "{slow:?}"
    );
    // Far too fast: centripetal acceleration exceeds gravity, the foot lifts off.
    assert_eq!(
        fall_of(State::on_section(0.15, -4.0, 0.0)),
        FallReason::Liftoff
    );
    // Already lying down.
    assert_eq!(
        fall_of(State {
            theta: 1.56,
            phi: 0.0,
            theta_dot: 0.5,
            phi_dot: 0.0
        }),
        FallReason::Angle
    );
    // Standing still upright on flat ground: no heel strike within 1.6 s.
    let flat = Swm::new(SwmParams::with_slope_and_foot_mass(0.0, 0.001)).expect("valid");
    let still = step(
        &flat,
        &Passive,
        State {
            theta: 0.0,
            phi: 0.0,
            theta_dot: 0.0,
            phi_dot: 0.0,
        },
        &o,
    )
    .expect("valid");
    assert!(
        matches!(still, StepOutcome::Fall(ref f) if f.reason == FallReason::Timeout),
        "{still:?}"
    );
}

struct NanController;
impl Controller for NanController {
    fn torque(&self, _q: [f64; 2]) -> [f64; 2] {
        [f64::NAN, 0.0]
    }
}

#[test]
fn integrator_breakdown_is_a_fall_and_bad_input_an_error() {
    let m = Swm::reference();
    let o = StepOptions::default();
    match step(&m, &NanController, State::THESIS_X0, &o).expect("valid input") {
        StepOutcome::Fall(f) => assert_eq!(f.reason, FallReason::Integrator),
        other => panic!("{other:?}"),
    }
    let nan_state = State {
        theta: f64::NAN,
        ..State::THESIS_X0
    };
    assert_eq!(
        step(&m, &Passive, nan_state, &o),
        Err(SimError::NonFiniteState)
    );
    let bad_dt = StepOptions {
        sample_dt: Some(0.0),
        ..o
    };
    assert!(step(&m, &Passive, State::THESIS_X0, &bad_dt).is_err());
    assert!(
        Swm::new(SwmParams {
            foot_mass: 0.0,
            ..SwmParams::default()
        })
        .is_err()
    );
    assert!(
        Swm::new(SwmParams {
            hip_mass: -1.0,
            ..SwmParams::default()
        })
        .is_err()
    );
    assert!(
        Swm::new(SwmParams {
            slope: f64::NAN,
            ..SwmParams::default()
        })
        .is_err()
    );
}

#[test]
fn disturbance_scales_the_stance_velocity() {
    let w = walk(
        &Swm::reference(),
        &Passive,
        WalkSpec::new(State::THESIS_X0, 1).pushed(Push::theta_dot(-0.03)),
        &StepOptions::default(),
    )
    .expect("valid");
    assert!((w.steps[0].start.theta_dot - State::THESIS_X0.theta_dot * 1.03).abs() < 1e-15);
}

/// A smooth hand-made actuator, for steps that do work.
struct Spring;
impl Controller for Spring {
    fn torque(&self, q: [f64; 2]) -> [f64; 2] {
        [-0.01 * q[0], 0.02 * (0.1 - q[1]).sin()]
    }
}

#[test]
fn untracked_energy_changes_nothing_else() {
    // PoWER's episodes skip the energy range; the step itself must not change.
    let m = Swm::reference();
    let tracked = StepOptions::default();
    let untracked = StepOptions {
        track_energy: false,
        ..tracked
    };
    let key = |o: &StepOutcome| match o {
        StepOutcome::HeelStrike(h) => (
            h.next.to_array().map(f64::to_bits),
            h.step_time.to_bits(),
            h.work.to_bits(),
            h.torque_sq_integral.map(f64::to_bits),
            h.stats,
        ),
        StepOutcome::Fall(f) => panic!("fell: {f:?}"),
    };
    let a = step(&m, &Spring, State::THESIS_X0, &tracked).expect("valid");
    let b = step(&m, &Spring, State::THESIS_X0, &untracked).expect("valid");
    assert_eq!(key(&a), key(&b));
    match (a, b) {
        (StepOutcome::HeelStrike(a), StepOutcome::HeelStrike(b)) => {
            assert!(
                a.work.abs() > 1e-6 && a.energy_max.is_finite() && a.energy_max >= a.energy_start
            );
            assert!(b.energy_start.is_nan() && b.energy_max.is_nan() && b.energy_min.is_nan());
        }
        _ => unreachable!(),
    }
}

#[test]
fn an_integrator_fall_reports_the_last_state_reached() {
    // θ̇ ← θ̇(1 − 1e308): the first right-hand side already overflows, so no
    // integrator step is accepted and the fall is at the (disturbed) start.
    let m = Swm::reference();
    let w = walk(
        &m,
        &Passive,
        WalkSpec::new(State::THESIS_X0, 3).pushed(Push::theta_dot(1e308)),
        &StepOptions::default(),
    )
    .expect("finite input");
    let f = w.fall.expect("the walker falls");
    assert_eq!(f.reason, FallReason::Integrator);
    assert_eq!(f.state, apply_disturbance(State::THESIS_X0, 1e308));
    assert_eq!(f.time, 0.0);
    assert!(f.state.is_finite() && f.state != State::from_array([0.0; 4]));
}

#[test]
fn the_search_computes_one_stride_per_call_and_can_be_resumed_from_a_copy() {
    use limit_cycle_lab::gait::{FixedPointSearch, find_fixed_point, stride_map_jacobian};
    let model = Swm::reference();
    let options = StepOptions::default();
    let whole = find_fixed_point(&model, &Passive, State::THESIS_X0, &options).expect("gait");
    let mut search = FixedPointSearch::new(&model, State::THESIS_X0, &options);
    let mut copy = None;
    let mut calls = 0;
    let result = loop {
        calls += 1;
        if calls == 5 {
            copy = Some(search.clone());
        }
        if let Some(r) = search.next_stride(&model, &Passive, &options) {
            break r.expect("gait");
        }
    };
    assert_eq!(result, whole);
    assert_eq!(
        search.strides(),
        calls,
        "one stride map evaluation per call"
    );
    // P(x0), 6 for each Newton Jacobian and at least one damped step, 6 for
    // the Jacobian at x*, and the step from x*.
    assert!(calls >= 1 + 7 * whole.iterations + 7, "{calls} calls");
    let mut copy = copy.expect("more than five strides");
    let resumed = loop {
        if let Some(r) = copy.next_stride(&model, &Passive, &options) {
            break r.expect("gait");
        }
    };
    assert_eq!(resumed, whole);
    // The eigenvalues come from the Jacobian at x*.
    let x = [
        whole.state.theta,
        whole.state.theta_dot,
        whole.state.phi_dot,
    ];
    let jac = stride_map_jacobian(&model, &Passive, x, &options).expect("jacobian");
    let lambda = limit_cycle_lab::linalg::eigenvalues_3x3(&jac);
    assert_eq!(lambda, whole.eigenvalues);
}
