//! Property tests of the RBF controllers: analytic −∇ψ against finite differences,
//! the fast SIMD sums against the per-centre basis the fits use, never NaN.
#![cfg(not(target_arch = "wasm32"))]

use limit_cycle_lab::control::centers::{BasisSettings, select_centers};
use limit_cycle_lab::control::rbf::RbfBasis;
use limit_cycle_lab::control::{Policy, PolicyForm};
use limit_cycle_lab::sim::Controller;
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
    Policy::new(PolicyForm::Pf, basis, weights).expect("policy")
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn pf_torque_is_minus_the_gradient_of_psi(theta in -0.3f64..0.35, phi in -0.8f64..0.5, seed in 0u64..20) {
        let p = pf_policy(seed);
        let q = [theta, phi];
        // Central differences err by h²/6 · ψ''', and ψ''' reaches 1e8 in the
        // normalized basis' tails (seed 2, θ = 0.32): h = 1e-6 errs by 2e-5
        // there, h = 1e-7 by 2e-7; rounding, ε·|ψ|/h, stays near 1e-9.
        let h = 1e-7;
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
        let u = Policy::new(PolicyForm::Unconstrained, p.basis().clone(), [p.weights(), p.weights()].concat()).expect("policy");
        let t = u.torque([theta, phi]);
        prop_assert!(t[0].is_finite() && t[1].is_finite());
    }

    #[test]
    fn fast_sums_match_the_per_centre_basis(theta in -0.35f64..0.4, phi in -0.9f64..0.6, seed in 0u64..20) {
        // `torque` runs the sorted-run SIMD sums; the fits' design rows use
        // `normalized` and `neg_gradient`, one centre at a time. Both must agree.
        let p = pf_policy(seed);
        let q = [theta, phi];
        // On a support's edge the two roundings of r may disagree on r < 1
        // (a contribution of order 1e-64 either way): not the comparison's point.
        let s = p.basis().scale();
        let edge = p.basis().centers().iter().map(|c| (s * (q[0] - c[0]).hypot(q[1] - c[1]) - 1.0).abs());
        prop_assume!(edge.fold(f64::INFINITY, f64::min) > 1e-9);
        let w = p.weights();
        let (mut slow, mut size) = ([0.0; 2], 0.0);
        for (j, g) in p.basis().neg_gradient(q) {
            for k in 0..2 {
                slow[k] += w[j] * g[k];
                size += (w[j] * g[k]).abs();
            }
        }
        // The fast form 20 s² (D − C ψ)/Σf (eq. C-18, δ unscaled) cancels terms of this size.
        let psi = p.potential(q).unwrap_or(0.0).abs();
        let (mut sum_f, mut terms) = (0.0, 0.0);
        p.basis().for_each_active(q, |a| {
            sum_f += a.f;
            terms += (w[a.index].abs() + psi) * a.grad_part[0].abs().max(a.grad_part[1].abs());
        });
        if sum_f > 0.0 {
            size += 20.0 * s * s * terms / sum_f;
        }
        let fast = p.torque(q);
        prop_assert!((0..2).all(|k| (fast[k] - slow[k]).abs() <= 1e-12 * size),
            "PF: fast {:?}, per centre {:?} at {:?}", fast, slow, q);
        let n = w.len();
        let u_weights: Vec<f64> = w.iter().chain(w.iter().rev()).copied().collect();
        let u = Policy::new(PolicyForm::Unconstrained, p.basis().clone(), u_weights.clone()).expect("policy");
        let (mut slow, mut size) = ([0.0; 2], 0.0);
        for (j, g) in u.basis().normalized(q) {
            for k in 0..2 {
                slow[k] += u_weights[k * n + j] * g;
                size += (u_weights[k * n + j] * g).abs();
            }
        }
        let fast = u.torque(q);
        prop_assert!((0..2).all(|k| (fast[k] - slow[k]).abs() <= 1e-13 * size.max(f64::MIN_POSITIVE)),
            "unconstrained: fast {:?}, per centre {:?} at {:?}", fast, slow, q);
        if size == 0.0 {
            prop_assert_eq!(fast, [0.0, 0.0]);
        }
    }
}

/// Centres drawn over a square of `side` support radii, and a point among them.
fn random_basis() -> impl Strategy<Value = (Vec<[f64; 2]>, f64, [f64; 2])> {
    (1usize..300, 0.5f64..30.0, 0.02f64..0.5).prop_flat_map(|(n, side, radius)| {
        let coordinate = -side * radius..side * radius;
        (
            prop::collection::vec([coordinate.clone(), coordinate.clone()], n),
            Just(1.0 / radius),
            [coordinate.clone(), coordinate],
        )
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn the_index_finds_exactly_the_centres_whose_support_holds_q((centers, scale, q) in random_basis()) {
        let r = |c: &[f64; 2]| scale * (q[0] - c[0]).hypot(q[1] - c[1]);
        // Off the supports' edges, where the two roundings of r may disagree.
        prop_assume!(centers.iter().all(|c| (r(c) - 1.0).abs() > 1e-9));
        let basis = RbfBasis::new(centers.clone(), scale).expect("basis");
        let expected: Vec<usize> = (0..centers.len()).filter(|&j| r(&centers[j]) < 1.0).collect();
        let mut found = Vec::new();
        basis.for_each_active(q, |a| found.push(a.index));
        prop_assert_eq!(&found, &expected);
        // The sorted runs of the fast sums cover the same centres: with weight
        // j on centre j, τ_θ is the f-weighted mean index.
        let n = centers.len();
        let weights: Vec<f64> = (0..2 * n).map(|j| (j % n) as f64).collect();
        let p = Policy::new(PolicyForm::Unconstrained, basis, weights).expect("policy");
        let f: Vec<f64> = expected.iter().map(|&j| limit_cycle_lab::control::rbf::wendland(r(&centers[j]))).collect();
        let total: f64 = f.iter().sum();
        let mean = expected.iter().zip(&f).map(|(&j, f)| j as f64 * f).sum::<f64>() / total;
        let tau = p.torque(q);
        if total > 0.0 {
            prop_assert!((tau[0] - mean).abs() <= 1e-9 * (1.0 + mean), "{} vs {}", tau[0], mean);
        } else {
            prop_assert_eq!(tau, [0.0, 0.0]);
        }
    }
}
