//! The passive long-period gait at every decade of the foot-mass range
//! [1e-9, 1] kg, with the thesis' and the tight tolerances. Below about 1e-7 kg
//! the stride map's φ̇ carries rounding noise that grows as m_h/m_f (the
//! impact system's hip-mass part is rank one), so the search measures that
//! noise and stops at it; above 0.15 kg the continuation in foot mass needs
//! shorter steps and a guard against jumping to the short-period gait.
#![cfg(not(target_arch = "wasm32"))]

use limit_cycle_lab::gait::{FixedPoint, passive_gait, stride_map};
use limit_cycle_lab::integrate::Tolerances;
use limit_cycle_lab::model::{Swm, SwmParams};
use limit_cycle_lab::sim::{Passive, StepOptions};

/// Every decade of the range, heaviest first.
const DECADES: [f64; 10] = [1.0, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9];

fn gait(foot_mass: f64, tight: bool) -> (Swm, StepOptions, FixedPoint) {
    let params = SwmParams {
        foot_mass,
        ..SwmParams::default()
    };
    let options = StepOptions::with_tolerances(Tolerances::select(tight));
    let fp = passive_gait(params, options)
        .unwrap_or_else(|e| panic!("m_f = {foot_mass:e} kg, tight = {tight}: {e}"));
    (Swm::new(params).expect("model"), options, fp)
}

fn max_abs(v: [f64; 3]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

#[test]
fn every_decade_of_foot_mass_has_the_long_period_gait_with_both_tolerances() {
    for tight in [false, true] {
        let mut previous: Option<FixedPoint> = None;
        for m in DECADES {
            let (model, options, fp) = gait(m, tight);
            let x = [fp.state.theta, fp.state.theta_dot, fp.state.phi_dot];
            // A fixed point of the map: to the map's noise, which the
            // impact's rounding makes ~1e-7 in φ̇ at 1e-9 kg (measured).
            let (px, _) = stride_map(&model, &Passive, x, &options).expect("a stride");
            let residual = max_abs([px[0] - x[0], px[1] - x[1], px[2] - x[2]]);
            let allowed = if m >= 1e-6 { 1e-8 } else { 1e-6 };
            assert!(
                residual < allowed,
                "m_f = {m:e}, tight = {tight}: |P(x) − x| = {residual:e}"
            );
            // The long-period branch (step ≈ 1.1–1.22 s, θ* ≈ 0.09–0.16 rad),
            // not the short-period one (θ* ≈ 0.01 rad, step ≈ 0.75 s).
            assert!(
                fp.step_time > 1.05 && fp.step_time < 1.25,
                "m_f = {m:e}: step {} s",
                fp.step_time
            );
            assert!(
                fp.state.theta > 0.09 && fp.state.theta < 0.16,
                "m_f = {m:e}: θ* = {}",
                fp.state.theta
            );
            if let Some(p) = previous {
                // One decade lighter moves the gait smoothly (0.12 at most, from 1 to 0.1 kg).
                let jump = max_abs([
                    p.state.theta - fp.state.theta,
                    p.state.theta_dot - fp.state.theta_dot,
                    p.state.phi_dot - fp.state.phi_dot,
                ]);
                assert!(
                    jump < 0.15,
                    "m_f = {m:e}: the gait moved by {jump} from the decade above"
                );
            }
            previous = Some(fp);
        }
    }
}

#[test]
fn tiny_feet_approach_the_massless_limit() {
    // Garcia et al. (1998): as m_f/m_h → 0 the gait and its eigenvalues
    // converge; 1e-6 kg is already at that limit to 1e-4.
    for tight in [false, true] {
        let (_, _, limit) = gait(1e-6, tight);
        for m in [1e-7, 1e-8, 1e-9] {
            let (_, _, fp) = gait(m, tight);
            assert!(fp.stable(), "m_f = {m:e}: |λ| = {}", fp.spectral_radius);
            let dx = max_abs([
                limit.state.theta - fp.state.theta,
                limit.state.theta_dot - fp.state.theta_dot,
                limit.state.phi_dot - fp.state.phi_dot,
            ]);
            assert!(
                dx < 1e-6,
                "m_f = {m:e}, tight = {tight}: x* moved by {dx:e}"
            );
            // The eigenvalues come from a Jacobian whose steps grew over the
            // noise: within 1e-2 of the limit's (measured: 2e-3 at 1e-9 kg).
            for (a, b) in limit.eigenvalues.iter().zip(&fp.eigenvalues) {
                let d = (a.re - b.re).abs().max((a.im - b.im).abs());
                assert!(d < 1e-2, "m_f = {m:e}, tight = {tight}: λ {a:?} vs {b:?}");
            }
        }
    }
}
