//! Property tests of the RBF controllers: analytic −∇ψ against finite differences, never NaN.
#![cfg(not(target_arch = "wasm32"))]

use limit_cycle_lab::control::centers::{BasisSettings, select_centers};
use limit_cycle_lab::control::rbf::RbfBasis;
use limit_cycle_lab::control::{Controller, Param, Policy};
use proptest::prelude::*;

fn pf_policy(seed: u64) -> Policy {
    let path: Vec<[f64; 2]> = (0..=30)
        .map(|i| [0.15 - 0.01 * i as f64, 0.3 - 0.03 * i as f64])
        .collect();
    let basis =
        RbfBasis::new(select_centers(&path, 50), BasisSettings::default().scale()).expect("basis");
    let weights = (0..basis.len())
        .map(|i| (((i as u64 + 1) * (seed + 7)) as f64 * 0.731).sin())
        .collect();
    Policy::new(Param::Pf, basis, weights).expect("policy")
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn pf_torque_is_minus_the_gradient_of_psi(theta in -0.3f64..0.35, phi in -0.8f64..0.5, seed in 0u64..20) {
        let p = pf_policy(seed);
        let q = [theta, phi];
        let h = 1e-6;
        let psi = |q: [f64; 2]| p.potential(q);
        if let (Some(xp), Some(xm), Some(yp), Some(ym)) =
            (psi([q[0] + h, q[1]]), psi([q[0] - h, q[1]]), psi([q[0], q[1] + h]), psi([q[0], q[1] - h]))
        {
            let fd = [-(xp - xm) / (2.0 * h), -(yp - ym) / (2.0 * h)];
            let tau = p.torque(q);
            let scale = 1.0 + tau[0].abs().max(tau[1].abs());
            prop_assert!((tau[0] - fd[0]).abs() < 1e-5 * scale && (tau[1] - fd[1]).abs() < 1e-5 * scale,
                "τ = {:?}, −∇ψ by FD = {:?} at {:?}", tau, fd, q);
        }
    }

    #[test]
    fn torques_are_always_finite(theta in -3.0f64..3.0, phi in -3.0f64..3.0, seed in 0u64..20) {
        let p = pf_policy(seed);
        let t = p.torque([theta, phi]);
        prop_assert!(t[0].is_finite() && t[1].is_finite());
        let u = Policy::new(Param::Unconstrained, p.basis().clone(), [p.weights(), p.weights()].concat()).expect("policy");
        let t = u.torque([theta, phi]);
        prop_assert!(t[0].is_finite() && t[1].is_finite());
    }
}
