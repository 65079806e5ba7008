//! The initial-policy fit in slices (`PolicyFit`, thesis Section 4.2,
//! Appendix C) against the same fit in one go: any budget gives the same
//! bits, progress only grows and ends at its total, bad input is an error.
#![cfg(not(target_arch = "wasm32"))]

use std::sync::OnceLock;

use limit_cycle_lab::control::{Policy, PolicyForm};
use limit_cycle_lab::model::{Case, Swm, SwmParams};
use limit_cycle_lab::sim::Controller;
use limit_cycle_lab::synthesis::design::{PACKET_ROWS, design_rows};
use limit_cycle_lab::synthesis::fit::basis_for;
use limit_cycle_lab::synthesis::least_squares::{self, Weighting};
use limit_cycle_lab::synthesis::sliced_fit::{COST_RLS_ROW, PolicyFit};
use limit_cycle_lab::synthesis::training::inverse_dynamics_torques;
use limit_cycle_lab::synthesis::{FitReport, FitSettings, TrainingData, fit_policy};

fn data() -> &'static TrainingData {
    static DATA: OnceLock<TrainingData> = OnceLock::new();
    DATA.get_or_init(|| TrainingData::generate().expect("training data"))
}

fn target() -> SwmParams {
    Case::SlopeModified.params().expect("thesis case")
}

/// The fit in one go from its public parts, as `fit_policy` ran before it
/// was sliced: torques, rows, `fit::rls` in packets of `PACKET_ROWS`, RMS.
/// Returns the weights, the RMS errors and the number of design rows.
fn in_one_go(param: PolicyForm, settings: &FitSettings) -> (Vec<f64>, [f64; 2], usize) {
    let d = data();
    let model = Swm::new(target()).expect("model");
    let basis = basis_for(d, &settings.basis).expect("basis");
    let tau = inverse_dynamics_torques(&model, &d.samples);
    let problems = design_rows(param, &basis, &d.samples, &tau, settings.weighting);
    let lambda = problems
        .iter()
        .flatten()
        .map(|r| r.weight)
        .fold(1.0, f64::min)
        * 0.1;
    let mut weights = Vec::new();
    for rows in &problems {
        weights.extend(least_squares::rls(basis.len(), rows, lambda, PACKET_ROWS).expect("rls"));
    }
    let policy = Policy::new(param, basis, weights.clone()).expect("policy");
    let mut sq = [0.0; 2];
    for (s, t) in d.samples.iter().zip(&tau) {
        let fit = policy.torque(s.q);
        for k in 0..2 {
            sq[k] += (fit[k] - t[k]).powi(2);
        }
    }
    let n = d.samples.len() as f64;
    let rows = problems.iter().map(Vec::len).sum();
    (weights, sq.map(|v| (v / n).sqrt()), rows)
}

/// Runs a fit in slices of `budget`, checking progress after every call: the
/// total never changes, `done` grows by at least one item and overruns the
/// budget by less than one RLS packet (plus the units of rows that no sample
/// produced, `skipped`). Returns the report and the number of calls.
fn sliced(
    param: PolicyForm,
    settings: &FitSettings,
    budget: usize,
    skipped: usize,
) -> (FitReport, usize) {
    let d = data();
    let mut fit = PolicyFit::new(d, &target(), param, settings).expect("fit starts");
    let (mut done, total) = fit.progress();
    assert_eq!(done, 0);
    let mut calls = 0;
    loop {
        let result = fit.advance(d, budget);
        calls += 1;
        let (now, now_total) = fit.progress();
        assert_eq!(now_total, total, "budget {budget}: the total changed");
        assert!(now <= total, "budget {budget}: {now} > {total}");
        assert!(now > done, "budget {budget}: call {calls} made no progress");
        let most = budget.saturating_add(PACKET_ROWS * COST_RLS_ROW + skipped);
        assert!(now - done < most, "budget {budget}: {} units", now - done);
        done = now;
        if let Some(result) = result {
            assert_eq!(done, total, "budget {budget}: finished short of the total");
            return (result.expect("fit"), calls);
        }
    }
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

fn check_budgets(param: PolicyForm, settings: &FitSettings, budgets: &[usize]) {
    let (weights, rms, rows) = in_one_go(param, settings);
    let n = data().samples.len();
    let bound = match param {
        PolicyForm::Pf => 2 * n + 1,
        PolicyForm::Unconstrained => 2 * n,
    };
    let skipped = (bound - rows) * COST_RLS_ROW;
    let whole = fit_policy(data(), &target(), param, settings).expect("fit");
    assert!(
        whole.policy.weights() == weights.as_slice(),
        "{param:?}: fit_policy"
    );
    assert_eq!(bits(whole.policy.weights()), bits(&weights));
    assert!(whole.rms_error == rms, "{param:?}: fit_policy rms");
    let mut calls = Vec::new();
    for &budget in budgets {
        let (r, c) = sliced(param, settings, budget, skipped);
        assert!(
            r.policy.weights() == weights.as_slice(),
            "{param:?} budget {budget}"
        );
        assert_eq!(
            bits(r.policy.weights()),
            bits(&weights),
            "{param:?} {budget}"
        );
        assert!(r.rms_error == rms, "{param:?} budget {budget}: rms");
        assert_eq!(r.n_samples, n);
        assert_eq!(r.policy, whole.policy, "{param:?} budget {budget}");
        calls.push(c);
    }
    // Smaller budgets take more calls; a huge one takes one.
    assert!(calls.windows(2).all(|w| w[0] >= w[1]), "{calls:?}");
    assert_eq!(calls.last(), Some(&1), "{calls:?}");
}

#[test]
fn pf_fit_is_the_same_in_any_slices() {
    check_budgets(
        PolicyForm::Pf,
        &FitSettings::default(),
        &[1, 1000, 20_481, 40_960, usize::MAX],
    );
}

#[test]
fn unconstrained_fit_is_the_same_in_any_slices() {
    check_budgets(
        PolicyForm::Unconstrained,
        &FitSettings::default(),
        &[1, 1000, 20_481, 40_960, usize::MAX],
    );
}

#[test]
fn weighted_fit_is_the_same_in_slices() {
    // λ = 0.1·min(q) < 0.1 and per-row weights (the listing's `par.weightings = 1`).
    let settings = FitSettings {
        weighting: Some(Weighting::default()),
        ..FitSettings::default()
    };
    check_budgets(PolicyForm::Pf, &settings, &[1000, usize::MAX]);
}

#[test]
fn a_zero_budget_does_nothing_and_a_finished_fit_answers_again() {
    let d = data();
    let mut fit =
        PolicyFit::new(d, &target(), PolicyForm::Pf, &FitSettings::default()).expect("fit starts");
    let start = fit.progress();
    for _ in 0..3 {
        assert!(fit.advance(d, 0).is_none());
        assert_eq!(fit.progress(), start);
    }
    let first = fit.advance(d, 5000);
    assert!(first.is_none());
    let after = fit.progress();
    assert!(after.0 > 0);
    assert!(fit.advance(d, 0).is_none());
    assert_eq!(fit.progress(), after);
    let report = fit.advance(d, usize::MAX).expect("done").expect("fit");
    let again = fit.advance(d, 0).expect("still done").expect("fit");
    assert_eq!(again.policy, report.policy);
    assert_eq!(fit.progress(), (start.1, start.1));
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let d = data();
    let empty = TrainingData {
        points: Vec::new(),
        samples: Vec::new(),
        reference_path: d.reference_path.clone(),
    };
    let err = PolicyFit::new(&empty, &target(), PolicyForm::Pf, &FitSettings::default())
        .expect_err("no samples");
    assert!(err.to_string().contains("no training samples"), "{err}");
    let mut bad_target = target();
    bad_target.foot_mass = -1.0;
    assert!(PolicyFit::new(d, &bad_target, PolicyForm::Pf, &FitSettings::default()).is_err());

    // Other data than the fit started on: an error, and the fit is over.
    let mut fit = PolicyFit::new(
        d,
        &target(),
        PolicyForm::Unconstrained,
        &FitSettings::default(),
    )
    .expect("fit starts");
    assert!(fit.advance(d, 1000).is_none());
    let short = TrainingData {
        samples: d.samples[..100].to_vec(),
        ..empty
    };
    let err = fit
        .advance(&short, 1000)
        .expect("finished")
        .expect_err("mismatch");
    assert!(err.to_string().contains("samples"), "{err}");
    let (done, total) = fit.progress();
    assert_eq!(done, total);
    assert!(fit.advance(d, 1000).expect("finished").is_err());
}
