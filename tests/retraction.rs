//! Swing-leg retraction at heel strike (`benchmark::Retraction`): its rates
//! against finite differences of the kinematics (B-5), its signs against the
//! walking direction, and the limit cycle's figures against its own heel strike.
#![cfg(not(target_arch = "wasm32"))]

use limit_cycle_lab::benchmark::{Retraction, limit_cycle};
use limit_cycle_lab::integrate::Tolerances;
use limit_cycle_lab::model::kinematics::{HIP, SWING_FOOT, positions, velocities};
use limit_cycle_lab::model::{State, Swm};
use limit_cycle_lab::sim::{HeelStrike, Passive, Sample, StepOptions, StepOutcome, step};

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

/// One tight step from `start` sampled every `dt` s: its heel strike.
fn heel_strike(model: &Swm, start: State, dt: Option<f64>) -> HeelStrike {
    let options = StepOptions {
        sample_dt: dt,
        ..StepOptions::with_tolerances(Tolerances::TIGHT)
    };
    match step(model, &Passive, start, &options) {
        Ok(StepOutcome::HeelStrike(hs)) => hs,
        other => panic!("no heel strike: {other:?}"),
    }
}

fn pre_impact(model: &Swm, start: State) -> State {
    heel_strike(model, start, None).end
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
        let r = Retraction::at_heel_strike(&x, &[], 1.0);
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
        assert_eq!((r.closing_angle, r.closing_time), (0.0, 0.0), "no samples");
    }
}

#[test]
fn the_limit_cycle_reports_its_own_heel_strike() {
    let model = Swm::reference();
    let lc = limit_cycle(&model, &Passive, State::THESIS_X0, &StepOptions::default())
        .expect("simulates")
        .expect("the passive cycle");
    let end = pre_impact(&model, lc.fixed_point);
    let r = lc.retraction;
    assert_eq!((r.phi, r.phi_dot, r.swing_leg_rate), {
        let bare = Retraction::at_heel_strike(&end, &[], 0.0);
        (bare.phi, bare.phi_dot, bare.swing_leg_rate)
    });
    // Heel strike ends a forward step: the swing foot ahead (φ = 2θ < 0).
    assert!(end.phi < 0.0 && (end.phi - 2.0 * end.theta).abs() < 1e-9);
    assert!(lc.energy_start.is_finite() && lc.energy_start <= lc.energy_bound);
    // The closing angle against a step sampled ten times finer, and its signs.
    let fine = heel_strike(&model, lc.fixed_point, Some(1e-4));
    let samples = fine.trajectory.as_deref().unwrap_or_default();
    let f = Retraction::at_heel_strike(&fine.end, samples, fine.step_time);
    // A peak sampled every dt is missed by at most |φ̈| dt²/8 ≤ 1.3e-6 rad (|φ̈| < 10 rad/s²).
    assert!(
        (f.closing_angle - r.closing_angle).abs() < 1.3e-6,
        "{f:?} vs {r:?}"
    );
    assert!(
        (f.closing_time - r.closing_time).abs() <= 1e-3,
        "{f:?} vs {r:?}"
    );
    assert_eq!(r.inter_leg_closing, r.closing_angle > 0.0, "{r:?}");
    assert_eq!(r.closing_angle > 0.0, r.closing_time > 0.0, "{r:?}");
    assert!(r.closing_angle >= 0.0 && r.closing_time < lc.step_time / 2.0);
}

/// A parabola |φ| = 0.31 − k (t − t_p)² sampled every 0.1 s, with its peak
/// between the last sample and the impact at 1 s: the closing angle and
/// time are k (1 − t_p)² and 1 − t_p (φ̇ is linear, so the refinement is exact).
#[test]
fn the_closing_peak_between_samples_is_found() {
    let (k, t_p) = (2.0, 0.97);
    let at = |t: f64| State {
        theta: 0.0,
        phi: -(0.31 - k * (t - t_p) * (t - t_p)),
        theta_dot: -0.5,
        phi_dot: 2.0 * k * (t - t_p),
    };
    let sample = |t: f64| Sample {
        t,
        state: at(t),
        torque: [0.0, 0.0],
        potential: 0.0,
        kinetic: 0.0,
    };
    let samples: Vec<Sample> = (6..=9).map(|i| sample(0.1 * i as f64)).collect();
    let r = Retraction::at_heel_strike(&at(1.0), &samples, 1.0);
    assert!(r.inter_leg_closing && r.swing_leg_backward, "{r:?}");
    let angle = k * (1.0 - t_p) * (1.0 - t_p);
    assert!((r.closing_angle - angle).abs() < 1e-12, "{r:?} vs {angle}");
    assert!((r.closing_time - (1.0 - t_p)).abs() < 1e-12, "{r:?}");
    // Opening at impact: nothing closes, whatever came before.
    let opening = State {
        phi_dot: -0.1,
        ..at(1.0)
    };
    let r = Retraction::at_heel_strike(&opening, &samples, 1.0);
    assert_eq!(
        (r.inter_leg_closing, r.closing_angle, r.closing_time),
        (false, 0.0, 0.0)
    );
}
