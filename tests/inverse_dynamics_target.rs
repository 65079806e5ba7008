//! What the fit's target torques are (eq. 15, τ₀ = M_mod q̈ − h_mod(q, q̇) on
//! the reference walker's training samples, q̈ = M_ref⁻¹ h_ref).
//!
//! Slope-modified (same masses, flat ground): M_mod = M_ref and the velocity
//! terms of h are equal, so τ₀ = h_ref − h_mod = the gravity difference, the
//! virtual-gravity torque of γ_v = 0.004: a function of q alone, conservative.
//! Mass-modified (flat ground too, heavier feet: γ = 0, m_f = 0.01 kg):
//! M_mod ≠ M_ref, and τ₀ depends on q̇ and q̈, so no τ(q) can fit it exactly.
//!
//! Both run on every sample of the thesis' scan (1281 starts, 99 090
//! samples) and print their figures (`--nocapture`).
#![cfg(not(target_arch = "wasm32"))]

use limit_cycle_lab::control::VirtualGravity;
use limit_cycle_lab::model::{Case, Swm, dynamics};
use limit_cycle_lab::sim::Controller;
use limit_cycle_lab::synthesis::training::{Sample, inverse_dynamics_torques};
use limit_cycle_lab::synthesis::{TrainingData, training::ScanGrid};

/// Round-off of τ ≈ 0.04 N·m built from terms of ~10 N·m (an ulp ~2e-15 N·m):
/// a few ulps (measured 7.8e-16 N·m).
const ROUND_OFF: f64 = 1e-14;

fn model(case: Case) -> Swm {
    Swm::new(case.params().expect("a thesis case")).expect("model")
}

/// Every training sample of the thesis' scan (the fit's data).
fn samples() -> Vec<Sample> {
    let data = TrainingData::generate_with(ScanGrid::default()).expect("training data");
    assert_eq!(data.points.len(), 1281, "the thesis' grid");
    assert!(
        data.samples.len() > 90_000,
        "{} samples",
        data.samples.len()
    );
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
    println!(
        "slope-modified: {} samples, max |τ₀ − virtual gravity| = {diff:.2e} N·m",
        samples.len()
    );
    assert!(
        diff < ROUND_OFF,
        "target − virtual gravity up to {diff:e} N·m"
    );
    let biggest = target.iter().map(|t| t[0].abs()).fold(0.0, f64::max);
    println!("slope-modified: max |τ₀ ankle| = {biggest:.3e} N·m");
    assert!(biggest > 1e-3, "a real torque: {biggest:e} N·m");
    // So it does not depend on how fast the reference passes q.
    let at = |k: f64| -> Vec<[f64; 2]> {
        samples
            .iter()
            .map(|s| target_at_speed(&flat, s, k))
            .collect()
    };
    for k in [1.0, 2.0, 0.0] {
        let moved = max_diff(&target, &at(k));
        println!("slope-modified: passing q at {k}× its speed moves τ₀ by {moved:.2e} N·m");
        assert!(moved < ROUND_OFF, "{k}× the speed: {moved:e} N·m");
    }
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
    println!(
        "mass-modified: {} samples, 2q̇ moves τ₀ by up to {moved:.3e} N·m",
        samples.len()
    );
    // RESULTS quotes 5.6e-3 N·m: within 5 %.
    assert!(
        (moved / 5.6e-3 - 1.0).abs() < 0.05,
        "2q̇ moves τ₀ by {moved:e} N·m"
    );
    // h is quadratic in q̇, so τ₀(k q̇) = A(q) + k² B(q, q̇): τ₀(2) − τ₀(1) = 3 (τ₀(1) − τ₀(0)).
    let still: Vec<[f64; 2]> = samples
        .iter()
        .map(|s| target_at_speed(&heavy, s, 0.0))
        .collect();
    let k_squared = (0..samples.len())
        .flat_map(|i| (0..2).map(move |j| (i, j)))
        .map(|(i, j)| (faster[i][j] - target[i][j] - 3.0 * (target[i][j] - still[i][j])).abs())
        .fold(0.0, f64::max);
    println!("mass-modified: |τ₀(2) − τ₀(1) − 3(τ₀(1) − τ₀(0))| ≤ {k_squared:.1e} N·m");
    assert!(
        k_squared < ROUND_OFF,
        "not quadratic in q̇: {k_squared:e} N·m"
    );
    let vg = VirtualGravity::new(&heavy, 0.004).expect("in range");
    let gravity: Vec<[f64; 2]> = samples.iter().map(|s| vg.torque(s.q)).collect();
    let off = max_diff(&target, &gravity);
    println!("mass-modified: max |τ₀ − virtual gravity| = {off:.3e} N·m");
    // RESULTS quotes 0.032 N·m: within 5 %.
    assert!(
        (off / 0.032 - 1.0).abs() < 0.05,
        "τ₀ − gravity difference: {off:e} N·m"
    );
}
