//! Property tests over random slopes, foot masses and start states: no panic,
//! no NaN, and every outcome is a heel strike or a named fall.
#![cfg(not(target_arch = "wasm32"))]

use limit_cycle_lab::model::dynamics::stance_terms;
use limit_cycle_lab::model::{State, Swm, SwmParams, impact};
use limit_cycle_lab::sim::{
    FallReason, Passive, Push, StepOptions, StepOutcome, WalkSpec, step, walk,
};
use proptest::prelude::*;

fn params() -> impl Strategy<Value = SwmParams> {
    (-0.05f64..0.1, -5.0f64..-0.3)
        .prop_map(|(slope, log_mf)| SwmParams::with_slope_and_foot_mass(slope, 10f64.powf(log_mf)))
}

fn state() -> impl Strategy<Value = State> {
    (-1.2f64..1.2, -2.0f64..2.0, -5.0f64..5.0, -5.0f64..5.0)
        .prop_map(|(a, b, c, d)| State::from_array([a, b, c, d]))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn every_step_is_a_heel_strike_or_a_named_fall(p in params(), x in state()) {
        let model = Swm::new(p).expect("valid parameters");
        match step(&model, &Passive, x, &StepOptions::default()).expect("finite input") {
            StepOutcome::HeelStrike(hs) => {
                prop_assert!(hs.next.is_finite() && hs.end.is_finite());
                prop_assert!(hs.step_time > 0.0 && hs.step_time <= 1.6);
                prop_assert!(hs.energy_start.is_finite() && hs.energy_max >= hs.energy_min);
                prop_assert!(hs.impact_loss >= -1e-12, "impact gained energy: {}", hs.impact_loss);
                prop_assert!(hs.end.theta < 0.0 && hs.end.theta_dot < 0.0);
                prop_assert!((hs.end.theta - 0.5 * hs.end.phi).abs() < 1e-9);
            }
            StepOutcome::Fall(f) => {
                prop_assert!(f.time >= 0.0 && f.time <= 1.6 + 1e-12);
                // Each reason agrees with the state the fall reports (no
                // catch-all: a new reason must say what it means).
                match f.reason {
                    FallReason::Timeout => prop_assert!(f.time >= 1.6 - 1e-9, "timeout at {} s", f.time),
                    FallReason::Angle => prop_assert!(
                        f.state.theta.abs() >= std::f64::consts::FRAC_PI_2 - 1e-6,
                        "angle fall at θ = {}", f.state.theta
                    ),
                    FallReason::Liftoff => {
                        let y = f.state.to_array();
                        let terms = stance_terms(&model, y);
                        let qdd = terms.accelerations([0.0, 0.0]);
                        let normal = terms.contact_force(&model, y, qdd).y;
                        prop_assert!(normal <= 1e-6, "lift-off with a normal force of {normal} N");
                    }
                    FallReason::Integrator => {}
                }
                if f.reason != FallReason::Integrator {
                    prop_assert!(f.state.is_finite());
                }
            }
        }
    }

    #[test]
    fn walks_never_panic_and_keep_finite_states(p in params(), x in state(), mag in -0.5f64..0.5) {
        let model = Swm::new(p).expect("valid parameters");
        let w = walk(&model, &Passive, WalkSpec::new(x, 5).pushed(Push::theta_dot(mag)), &StepOptions::default()).expect("finite input");
        for s in &w.steps {
            prop_assert!(s.next.is_finite() && s.energy_max.is_finite());
        }
        prop_assert!(w.steps.len() == 5 || w.fall.is_some());
    }

    #[test]
    fn impact_never_gains_energy(p in params(), theta in -0.6f64..-0.01, td in -3.0f64..0.0, pd in -3.0f64..3.0) {
        let model = Swm::new(p).expect("valid parameters");
        let pre = State { theta, phi: 2.0 * theta, theta_dot: td, phi_dot: pd };
        let imp = impact::heel_strike(&model, pre).expect("regular impact system");
        prop_assert!(imp.loss() >= -1e-12 * imp.kinetic_before.max(1.0));
        prop_assert!(imp.next.is_finite());
    }

    #[test]
    fn invalid_parameters_are_errors(mf in -1.0f64..=0.0, slope in prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(1.0)]) {
        let light = SwmParams { foot_mass: mf, ..SwmParams::default() };
        let steep = SwmParams { slope, ..SwmParams::default() };
        prop_assert!(Swm::new(light).is_err());
        prop_assert!(Swm::new(steep).is_err());
    }
}
