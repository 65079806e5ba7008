//! What the fit's target torques are (eq. 15, τ₀ = M_mod q̈ − h_mod(q, q̇) on
//! the reference walker's training samples, q̈ = M_ref⁻¹ h_ref).
//!
//! Slope-modified (same masses, flat ground): M_mod = M_ref and the velocity
//! terms of h are equal, so τ₀ = h_ref − h_mod = the gravity difference, the
//! virtual-gravity torque of γ_v = 0.004: a function of q alone, conservative.
//! Mass-modified (heavier feet): M_mod ≠ M_ref, and τ₀ depends on q̇ and q̈,
//! so no τ(q) can fit it exactly.
#![cfg(not(target_arch = "wasm32"))]

use limit_cycle_lab::control::VirtualGravity;
use limit_cycle_lab::model::{Case, Swm, dynamics};
use limit_cycle_lab::sim::Controller;
use limit_cycle_lab::synthesis::training::{Sample, inverse_dynamics_torques};
use limit_cycle_lab::synthesis::{TrainingData, training::ScanGrid};

/// Round-off of τ ≈ 0.01–0.1 N·m built from terms of ~10 N·m: well below 1e-12 N·m.
const ROUND_OFF: f64 = 1e-12;

fn model(case: Case) -> Swm {
    Swm::new(case.params().expect("a thesis case")).expect("model")
}

/// The training samples of a coarse scan (every 4th θ and θ̇ of the thesis grid).
fn samples() -> Vec<Sample> {
    let grid = ScanGrid {
        theta: [0.1, 0.2, 0.02],
        theta_dot: [-0.68, -0.38, 0.02],
        ..ScanGrid::default()
    };
    let data = TrainingData::generate_with(grid).expect("training data");
    assert!(data.samples.len() > 1000, "{} samples", data.samples.len());
    data.samples
}

/// τ₀ on `modified` for the reference walker passing the sample's q at `k`
/// times its velocity (q̈ from the reference EOM at that velocity, eq. 14).
fn target_at_speed(modified: &Swm, s: &Sample, k: f64) -> [f64; 2] {
    let x = [s.q[0], s.q[1], k * s.qd[0], k * s.qd[1]];
    let qdd = dynamics::stance_terms(&Swm::reference(), x).accelerations([0.0, 0.0]);
    dynamics::stance_terms(modified, x).inverse_dynamics(qdd)
}

fn max_diff(a: &[[f64; 2]], b: &[[f64; 2]]) -> f64 {
    a.iter()
        .zip(b)
        .flat_map(|(x, y)| [(x[0] - y[0]).abs(), (x[1] - y[1]).abs()])
        .fold(0.0, f64::max)
}

#[test]
fn the_slope_modified_target_is_virtual_gravity() {
    let samples = samples();
    let flat = model(Case::SlopeModified);
    let target = inverse_dynamics_torques(&flat, &samples);
    let vg = VirtualGravity::new(&flat, 0.004).expect("in range");
    let gravity: Vec<[f64; 2]> = samples.iter().map(|s| vg.torque(s.q)).collect();
    let diff = max_diff(&target, &gravity);
    assert!(
        diff < ROUND_OFF,
        "target − virtual gravity up to {diff:e} N·m"
    );
    let biggest = target.iter().map(|t| t[0].abs()).fold(0.0, f64::max);
    assert!(biggest > 1e-3, "a real torque: {biggest:e} N·m");
    // So it does not depend on how fast the reference passes q.
    let at = |k: f64| -> Vec<[f64; 2]> {
        samples
            .iter()
            .map(|s| target_at_speed(&flat, s, k))
            .collect()
    };
    assert!(
        max_diff(&target, &at(1.0)) < ROUND_OFF,
        "the samples' own q̈"
    );
    assert!(max_diff(&target, &at(2.0)) < ROUND_OFF);
    assert!(max_diff(&target, &at(0.0)) < ROUND_OFF);
}

#[test]
fn the_mass_modified_target_depends_on_the_motion() {
    let samples = samples();
    let heavy = model(Case::MassModified);
    let target = inverse_dynamics_torques(&heavy, &samples);
    let faster: Vec<[f64; 2]> = samples
        .iter()
        .map(|s| target_at_speed(&heavy, s, 2.0))
        .collect();
    let moved = max_diff(&target, &faster);
    assert!(moved > 1e-4, "τ₀ moved by only {moved:e} N·m with 2q̇");
    let vg = VirtualGravity::new(&heavy, 0.004).expect("in range");
    let gravity: Vec<[f64; 2]> = samples.iter().map(|s| vg.torque(s.q)).collect();
    let off = max_diff(&target, &gravity);
    assert!(off > 1e-4, "τ₀ is not the gravity difference: {off:e} N·m");
}
