//! The passive walker's period-one gait on the reference slope γ = 0.004 rad
//! (Garcia et al. 1998; thesis Section 4.1): the fixed point of the stride
//! map on the section φ = 2θ, and the eigenvalues of its Jacobian.
//!
//! `cargo run --example passive_gait` (under a second)

use limit_cycle_lab::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // Tight tolerances (rtol 1e-10) for analysis (docs/conventions.md).
    let options = StepOptions::with_tolerances(Tolerances::TIGHT);
    let params = SwmParams::default();
    let gait = passive_gait(params, options)?;
    let x = gait.state;
    println!(
        "passive gait at slope {} rad, foot mass {} kg (tight tolerances)",
        params.slope, params.foot_mass
    );
    println!(
        "fixed point x* = (θ, φ, θ̇, φ̇) = ({:.6}, {:.6}, {:.6}, {:.6})",
        x.theta, x.phi, x.theta_dot, x.phi_dot
    );
    println!(
        "step time {:.4} s, energy {:.5} J, impact loss {:.3e} J",
        gait.step_time, gait.energy, gait.impact_loss
    );
    println!(
        "Newton: {} iterations, residual {:.1e}",
        gait.iterations, gait.residual
    );
    for (i, l) in gait.eigenvalues.iter().enumerate() {
        println!(
            "λ{} = {:+.6} {:+.6}i   |λ| = {:.6}",
            i + 1,
            l.re,
            l.im,
            l.abs()
        );
    }
    println!(
        "spectral radius {:.6}: {}",
        gait.spectral_radius,
        if gait.stable() {
            "stable (all |λ| < 1)"
        } else {
            "unstable"
        }
    );
    Ok(())
}
