//! RBF controllers against truth: gradients by finite differences, partition of
//! unity, zero work of a potential field around a loop, and the thesis' fits.
#![cfg(not(target_arch = "wasm32"))]

mod common;

use limit_cycle_lab::control::centers::{BasisSettings, select_centers};
use limit_cycle_lab::control::rbf::RbfBasis;
use limit_cycle_lab::control::{Policy, PolicyForm};
use limit_cycle_lab::model::{Case, State, Swm};
use limit_cycle_lab::sim::WalkSpec;
use limit_cycle_lab::sim::{Controller, StepOptions, walk};
use limit_cycle_lab::synthesis::design::design_rows;
use limit_cycle_lab::synthesis::least_squares::{self, Row};
use limit_cycle_lab::synthesis::policy_file::PolicyFile;
use limit_cycle_lab::synthesis::training::inverse_dynamics_torques;
use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};
use std::sync::OnceLock;

use common::sample_policy;

fn data() -> &'static TrainingData {
    static DATA: OnceLock<TrainingData> = OnceLock::new();
    DATA.get_or_init(|| TrainingData::generate().expect("training data"))
}

#[test]
fn partition_of_unity_inside_and_zero_outside() {
    let p = sample_policy(PolicyForm::Unconstrained);
    let mut inside = 0;
    for i in 0..60 {
        for j in 0..60 {
            let q = [-0.5 + i as f64 / 59.0, -1.2 + 2.4 * j as f64 / 59.0];
            let g = p.basis().normalized(q);
            let tau = p.torque(q);
            assert!(tau.iter().all(|v| v.is_finite()), "NaN torque at {q:?}");
            if g.is_empty() {
                assert_eq!(tau, [0.0, 0.0]);
                assert_eq!(sample_policy(PolicyForm::Pf).torque(q), [0.0, 0.0]);
            } else {
                inside += 1;
                let sum: f64 = g.iter().map(|(_, v)| v).sum();
                assert!((sum - 1.0).abs() < 1e-14, "Σg = {sum} at {q:?}");
            }
        }
    }
    assert!(inside > 100 && inside < 3600, "{inside} grid points inside");
    // Far away: nothing, not NaN.
    assert_eq!(
        sample_policy(PolicyForm::Pf).torque([10.0, -10.0]),
        [0.0, 0.0]
    );
    assert_eq!(sample_policy(PolicyForm::Pf).potential([10.0, -10.0]), None);
}

/// Work of τ along a closed polygon by 10-point Gauss–Legendre on fine pieces.
fn loop_work(p: &Policy, centre: [f64; 2], radius: f64) -> f64 {
    const X: [f64; 5] = [
        0.1488743389816312,
        0.4333953941292472,
        0.6794095682990244,
        0.8650633666889845,
        0.9739065285171717,
    ];
    const W: [f64; 5] = [
        0.2955242247147529,
        0.2692667193099963,
        0.219086362515982,
        0.1494513491505806,
        0.0666713443086881,
    ];
    let pieces = 20_000;
    let at = |s: f64| {
        let a = std::f64::consts::TAU * s;
        [
            centre[0] + radius * a.cos(),
            centre[1] + 0.5 * radius * a.sin(),
        ]
    };
    let mut work = 0.0;
    for k in 0..pieces {
        let (a, b) = (
            at(k as f64 / pieces as f64),
            at((k + 1) as f64 / pieces as f64),
        );
        let d = [b[0] - a[0], b[1] - a[1]];
        for (x, w) in X
            .iter()
            .flat_map(|&x| [x, -x])
            .zip(W.iter().flat_map(|&w| [w, w]))
        {
            let t = 0.5 * (1.0 + x);
            let tau = p.torque([a[0] + t * d[0], a[1] + t * d[1]]);
            work += 0.5 * w * (tau[0] * d[0] + tau[1] * d[1]);
        }
    }
    work
}

#[test]
fn potential_field_does_no_work_around_a_loop_unconstrained_does() {
    let pf = sample_policy(PolicyForm::Pf);
    let un = sample_policy(PolicyForm::Unconstrained);
    for (centre, radius) in [([0.0, -0.05], 0.12), ([0.1, 0.1], 0.05)] {
        let w_pf = loop_work(&pf, centre, radius);
        let w_un = loop_work(&un, centre, radius);
        assert!(w_pf.abs() < 1e-12, "PF loop work {w_pf:e}");
        assert!(
            w_un.abs() > 1e-5,
            "unconstrained loop work {w_un:e} should not vanish"
        );
    }
}

#[test]
fn rls_equals_batch_and_the_per_sample_recursion() {
    let d = data();
    let basis = RbfBasis::new(
        select_centers(&d.reference_path, 50),
        BasisSettings::default().scale(),
    )
    .expect("basis");
    let model = Swm::new(Case::SlopeModified.params().expect("thesis case")).expect("model");
    let tau = inverse_dynamics_torques(&model, &d.samples);
    for param in [PolicyForm::Pf, PolicyForm::Unconstrained] {
        let rows: Vec<Row> = design_rows(param, &basis, &d.samples, &tau, None).remove(0);
        let n = basis.len();
        let rls = least_squares::rls(n, &rows, 0.1, 1024).expect("rls");
        let batch = least_squares::batch(n, &rows, 0.1).expect("batch");
        let scale = batch.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let worst = rls
            .iter()
            .zip(&batch)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(
            worst < 1e-9 * scale.max(1.0),
            "{param:?}: RLS vs batch {worst:e} (scale {scale})"
        );
        // The literal C-2..C-4 recursion on a subset equals batch on that subset.
        let sub: Vec<Row> = rows.iter().step_by(37).cloned().collect();
        let literal = least_squares::rls_per_sample(n, &sub, 0.1);
        let sub_batch = least_squares::batch(n, &sub, 0.1).expect("batch");
        let worst = literal
            .iter()
            .zip(&sub_batch)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(worst < 1e-7, "{param:?}: per-sample RLS vs batch {worst:e}");
    }
}

#[test]
fn reference_fit_needs_no_torque_and_keeps_the_passive_cycle() {
    let reference = Case::Reference.params().expect("case");
    for param in [PolicyForm::Pf, PolicyForm::Unconstrained] {
        let r = fit_policy(data(), &reference, param, &FitSettings::default()).expect("fit");
        assert!(
            r.rms_error[0] < 1e-10 && r.rms_error[1] < 1e-10,
            "{param:?} {:?}",
            r.rms_error
        );
        let model = Swm::new(reference).expect("model");
        let controlled = walk(
            &model,
            &r.policy,
            WalkSpec::new(State::THESIS_X0, 20),
            &StepOptions::default(),
        )
        .expect("valid");
        let passive = walk(
            &model,
            &limit_cycle_lab::sim::Passive,
            WalkSpec::new(State::THESIS_X0, 20),
            &StepOptions::default(),
        )
        .expect("valid");
        assert!(controlled.walked());
        let (a, b) = (controlled.steps[19].next, passive.steps[19].next);
        assert!(
            (a.theta - b.theta).abs() < 1e-9 && (a.theta_dot - b.theta_dot).abs() < 1e-9,
            "{a:?} vs {b:?}"
        );
        assert!(controlled.steps.iter().all(|s| s.work.abs() < 1e-9));
    }
}

#[test]
fn slope_modified_fits_walk_on_flat_ground() {
    let target = Case::SlopeModified.params().expect("case");
    let model = Swm::new(target).expect("model");
    for param in [PolicyForm::Pf, PolicyForm::Unconstrained] {
        let r = fit_policy(data(), &target, param, &FitSettings::default()).expect("fit");
        let w = walk(
            &model,
            &r.policy,
            WalkSpec::new(State::THESIS_X0, 10),
            &StepOptions::default(),
        )
        .expect("valid");
        assert!(w.walked(), "{param:?} fell: {:?}", w.fall.map(|f| f.reason));
        // On flat ground the actuators must replace the impact loss.
        let s = &w.steps[9];
        assert!(
            s.work > 0.5 * s.impact_loss && s.work < 2.0 * s.impact_loss,
            "work {} vs loss {}",
            s.work,
            s.impact_loss
        );
        // The controlled gait keeps its stride; the passive walker on flat ground runs down.
        let passive = walk(
            &model,
            &limit_cycle_lab::sim::Passive,
            WalkSpec::new(State::THESIS_X0, 10),
            &StepOptions::default(),
        )
        .expect("valid");
        let x0 = State::THESIS_X0.theta;
        assert!(
            (w.steps[9].next.theta - x0).abs() < 0.05 * x0,
            "{:?}",
            w.steps[9].next
        );
        assert!(passive.steps.last().is_none_or(|s| s.next.theta < 0.8 * x0));
    }
}

#[test]
fn policy_file_round_trip_and_clear_errors() {
    let policy = sample_policy(PolicyForm::Unconstrained);
    let model = Case::MassModified.params().expect("case");
    let file = PolicyFile::new(&policy, model, Default::default());
    let text = file.to_json();
    let back = PolicyFile::from_json(&text).expect("round trip");
    assert_eq!(back, file);
    assert_eq!(back.policy().expect("valid"), policy);
    assert!(text.contains("\"format\": \"limit-cycle-lab/policy\""));

    let err = |t: &str| PolicyFile::from_json(t).expect_err("must fail").to_string();
    assert!(err(&text[..text.len() / 2]).contains("EOF"));
    assert!(err(&text.replace("\"version\": 1", "\"version\": 7")).contains("version"));
    assert!(
        err(&text.replace("\"param\": \"unconstrained\"", "\"param\": \"pf\"")).contains("weights")
    );
    assert!(err(&text.replace("\"foot_mass\": 0.01", "\"foot_mass\": -0.01")).contains("model"));
    assert!(err(&text.replace("\"radius_scale\"", "\"radius\"")).contains("radius"));
    assert!(err("{}").contains("missing field"));
    // An absurd weight (finite, but no policy comes near it) is refused by name.
    let mut huge = file.clone();
    huge.weights[3] = 1e308;
    let e = err(&huge.to_json());
    assert!(e.contains("field \"weights[3]\" is 1e308"), "{e}");
    // A huge radius scale is reported compactly, not as a 300-digit number.
    let mut wide = file.clone();
    wide.radius_scale = 1e300;
    let e = err(&wide.to_json());
    assert!(e.contains("radius_scale") || e.contains("centers"), "{e}");
    assert!(e.len() < 300, "{e}");
}

#[test]
fn fitted_limit_cycles_are_found_at_tight_tolerances() {
    // `lcl bench` and the gait analysis need the controlled cycle's fixed point;
    // the stride map's own round-off floor there is a few 1e-10.
    let target = Case::SlopeModified.params().expect("case");
    let model = Swm::new(target).expect("model");
    let tight = StepOptions::with_tolerances(limit_cycle_lab::integrate::Tolerances::TIGHT);
    for param in [PolicyForm::Pf, PolicyForm::Unconstrained] {
        let policy = fit_policy(data(), &target, param, &FitSettings::default())
            .expect("fit")
            .policy;
        let fp = limit_cycle_lab::gait::find_fixed_point(&model, &policy, State::THESIS_X0, &tight)
            .unwrap_or_else(|e| panic!("{param:?}: {e}"));
        assert!(fp.residual <= 1e-9, "{param:?}: residual {:e}", fp.residual);
        assert!(
            fp.spectral_radius < 1.0,
            "{param:?}: |λ| {}",
            fp.spectral_radius
        );
    }
}

#[test]
fn centres_far_out_for_their_scale_are_an_error() {
    // The fast sums store s·c and pad far beyond it (a tampered policy file).
    let err = RbfBasis::new(vec![[1.0, 1.0]], 1e9).expect_err("too far out");
    assert!(err.to_string().contains("from the origin"), "{err}");
}

#[test]
fn a_basis_too_wide_for_the_fine_index_gets_the_coarse_one() {
    // 152 × 152 support radii: 1824² cells at 12 per radius are too many, 912² at 6 fit.
    let basis = RbfBasis::new(vec![[0.0, 0.0], [150.0, 150.0]], 1.0).expect("coarse index");
    let p =
        Policy::new(PolicyForm::Unconstrained, basis, vec![1.0, 2.0, 3.0, 4.0]).expect("policy");
    assert_eq!(p.torque([150.2, 149.9]), [2.0, 4.0]);
    assert_eq!(p.torque([0.1, 0.0]), [1.0, 3.0]);
}

#[test]
fn a_basis_too_wide_for_its_index_is_an_error_not_an_allocation() {
    // Two centres a million support radii apart (e.g. from a tampered policy file).
    let err = RbfBasis::new(vec![[0.0, 0.0], [1e4, 1e4]], 100.0).expect_err("too wide");
    assert!(err.to_string().contains("too wide"), "{err}");
    // The thesis' basis is far from the limit.
    assert!(RbfBasis::new(vec![[0.0, 0.0], [0.5, 1.0]], 5.73).is_ok());
}
