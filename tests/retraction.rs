//! Swing-leg retraction at heel strike (`benchmark::Retraction`): its rates
//! against finite differences of the kinematics (B-5), its signs against the
//! walking direction, and the limit cycle's figures against its own heel strike.
#![cfg(not(target_arch = "wasm32"))]

use limit_cycle_lab::benchmark::{Retraction, limit_cycle};
use limit_cycle_lab::integrate::Tolerances;
use limit_cycle_lab::model::kinematics::{HIP, SWING_FOOT, positions, velocities};
use limit_cycle_lab::model::{State, Swm};
use limit_cycle_lab::sim::{Passive, StepOptions, StepOutcome, step};

/// The swing leg's forward angle from the slope normal, from the positions:
/// the angle of (swing foot − hip) from straight down, positive along +x.
fn swing_leg_angle(model: &Swm, theta: f64, phi: f64) -> f64 {
    let p = positions(model.params(), theta, phi);
    let d = p[SWING_FOOT] - p[HIP];
    d.x.atan2(-d.y)
}

/// Central difference of `f` along the state's rates, per s.
fn rate(x: &State, f: impl Fn(f64, f64) -> f64) -> f64 {
    let h = 1e-6;
    let at = |s: f64| f(x.theta + s * h * x.theta_dot, x.phi + s * h * x.phi_dot);
    (at(1.0) - at(-1.0)) / (2.0 * h)
}

fn pre_impact(model: &Swm, start: State) -> State {
    let tight = StepOptions::with_tolerances(Tolerances::TIGHT);
    match step(model, &Passive, start, &tight) {
        Ok(StepOutcome::HeelStrike(hs)) => hs.end,
        other => panic!("no heel strike: {other:?}"),
    }
}

#[test]
fn the_rates_and_signs_match_the_kinematics() {
    let model = Swm::reference();
    let end = pre_impact(&model, State::THESIS_X0);
    // The hip moves forward (+x, downhill) while walking, so "forward" is +x.
    let hip = velocities(
        model.params(),
        end.theta,
        end.phi,
        [0.0, 0.0, end.theta_dot, end.phi_dot],
    )[HIP];
    assert!(hip.x > 0.0, "the hip moves along +x: {hip:?}");
    let mut states = vec![end];
    for (theta_dot, phi_dot) in [(-0.2, 0.3), (-0.2, -0.3), (0.1, 0.05), (-0.15, -0.1)] {
        states.push(State {
            theta_dot,
            phi_dot,
            ..end
        });
        states.push(State {
            theta: -end.theta,
            phi: -end.phi,
            theta_dot,
            phi_dot,
        });
    }
    for x in states {
        let r = Retraction::at_heel_strike(&x);
        let alpha_dot = rate(&x, |t, p| swing_leg_angle(&model, t, p));
        assert!(
            (r.swing_leg_rate - alpha_dot).abs() < 1e-8,
            "{x:?}: {} vs finite difference {alpha_dot}",
            r.swing_leg_rate
        );
        assert_eq!(r.swing_leg_backward, alpha_dot < 0.0, "{x:?}");
        let abs_phi_dot = rate(&x, |_, p| p.abs());
        assert_eq!(r.inter_leg_closing, abs_phi_dot < 0.0, "{x:?}");
        assert_eq!((r.phi, r.phi_dot), (x.phi, x.phi_dot));
    }
}

#[test]
fn the_limit_cycle_reports_its_own_heel_strike() {
    let model = Swm::reference();
    let lc = limit_cycle(&model, &Passive, State::THESIS_X0, &StepOptions::default())
        .expect("simulates")
        .expect("the passive cycle");
    let end = pre_impact(&model, lc.fixed_point);
    assert_eq!(lc.retraction, Retraction::at_heel_strike(&end));
    // Heel strike ends a forward step: the swing foot ahead (φ = 2θ < 0).
    assert!(end.phi < 0.0 && (end.phi - 2.0 * end.theta).abs() < 1e-9);
    assert!(lc.energy_start.is_finite() && lc.energy_start <= lc.energy_bound);
}
