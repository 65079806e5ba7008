//! Virtual gravity (Asano & Yamakita 2001; the listing's `controller_vg`): on
//! flat ground with virtual slope γ_v, the gait is the passive gait on γ_v.
#![cfg(not(target_arch = "wasm32"))]

use limit_cycle_lab::control::VirtualGravity;
use limit_cycle_lab::gait::{find_fixed_point, passive_gait};
use limit_cycle_lab::integrate::Tolerances;
use limit_cycle_lab::model::{Swm, SwmParams, dynamics};
use limit_cycle_lab::sim::{Controller, StepOptions, StepOutcome, step};

fn tight() -> StepOptions {
    StepOptions::with_tolerances(Tolerances::TIGHT)
}

/// Newton accepts a residual of 10 × its tolerance (1e-10 in tight mode), so
/// two fixed points of the same map agree to about 2e-9; we allow 1e-8 (rad,
/// rad/s, s). The torques reproduce the tilted gravity to round-off.
const AGREE: f64 = 1e-8;

#[test]
fn on_flat_ground_the_gait_is_the_passive_gait_on_the_virtual_slope() {
    for foot_mass in [0.001, 0.01] {
        let flat = Swm::new(SwmParams::with_slope_and_foot_mass(0.0, foot_mass)).expect("model");
        for gamma in [0.002, 0.004, 0.01] {
            let on_slope = SwmParams::with_slope_and_foot_mass(gamma, foot_mass);
            let passive = passive_gait(on_slope, tight()).expect("a passive gait");
            let vg = VirtualGravity::new(&flat, gamma).expect("in range");
            // Newton starts off the cycle, so it must find it, not keep it.
            let mut guess = passive.state;
            guess.theta_dot *= 1.02;
            let fp = find_fixed_point(&flat, &vg, guess, &tight()).expect("a gait");
            let (a, b) = (fp.state.to_array(), passive.state.to_array());
            for (x, y) in a.iter().zip(b) {
                assert!(
                    (x - y).abs() < AGREE,
                    "m_f {foot_mass}, γ_v {gamma}: {a:?} vs {b:?}"
                );
            }
            assert!((fp.step_time - passive.step_time).abs() < AGREE);
            assert!((fp.spectral_radius - passive.spectral_radius).abs() < 1e-5);
            // One step from the same state: the same heel strike.
            let run = |c: &dyn Controller, m: &Swm| match step(m, c, passive.state, &tight()) {
                Ok(StepOutcome::HeelStrike(h)) => h,
                other => panic!("no heel strike: {other:?}"),
            };
            let on = Swm::new(on_slope).expect("model");
            let (h_vg, h_p) = (run(&vg, &flat), run(&limit_cycle_lab::sim::Passive, &on));
            assert!(
                (h_vg.step_time - h_p.step_time).abs() < 1e-12,
                "γ_v {gamma}"
            );
            for (x, y) in h_vg.next.to_array().iter().zip(h_p.next.to_array()) {
                assert!((x - y).abs() < 1e-12, "γ_v {gamma}: {x} vs {y}");
            }
        }
    }
}

#[test]
fn the_torques_are_the_tilted_gravity_and_zero_on_the_real_slope() {
    let model = Swm::reference();
    let same = VirtualGravity::new(&model, 0.004).expect("in range");
    assert_eq!(same.torque([0.1, 0.3]), [0.0, 0.0]);
    let flat = Swm::new(SwmParams::with_slope_and_foot_mass(0.0, 0.001)).expect("model");
    let vg = VirtualGravity::new(&flat, 0.004).expect("in range");
    for q in [[0.15, 0.3], [-0.1, -0.2], [0.02, 0.5]] {
        let tau = vg.torque(q);
        // h_flat + τ = h_slope: the bias at q̇ = 0 is gravity alone.
        let h = |m: &Swm| dynamics::stance_terms(m, [q[0], q[1], 0.0, 0.0]).bias;
        let (flat_h, slope_h) = (h(&flat), h(&model));
        for k in 0..2 {
            assert!((flat_h[k] + tau[k] - slope_h[k]).abs() < 1e-15, "{q:?}");
        }
        assert!(tau[0].abs() > 1e-3, "a real torque at {q:?}: {tau:?}");
    }
    assert_eq!(vg.virtual_slope(), 0.004);
    assert_eq!(vg.real_slope(), 0.0);
}

#[test]
fn a_virtual_slope_out_of_range_is_an_error_naming_it() {
    for bad in [f64::NAN, 0.6, -1.0, f64::INFINITY] {
        let e = VirtualGravity::new(&Swm::reference(), bad).expect_err("refused");
        assert!(e.to_string().contains("virtual slope"), "{e}");
    }
}
