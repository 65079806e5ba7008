//! What the thesis' "work" (Table 1: 1.5074 J, 1.4948 J on the slope-modified
//! fits) may have computed, on our fitted slope-modified cycles sampled every
//! 0.01 s (the training data's interval). Eq. 18 reads W = ∫_{q₀}^{q₁} τ dq;
//! the physical work per step is ~0.012 J. Two readings of a sum over the
//! step's samples k:
//! - Σ_k τ(q_k)·q̇_k, the power summed without the time step;
//! - Σ_k τ(q_k)·(q₁ − q₀), each sample's torque times the whole step's Δq
//!   (eq. 18's limits read as one Δq), about N × the physical work.
//!
//! The listing prints no work code, so this tests a hypothesis: the second
//! sum comes within 1 % of the printed values, the first is ~18 % low.
//! Run with `--nocapture` for the figures.
#![cfg(not(target_arch = "wasm32"))]

use limit_cycle_lab::benchmark::limit_cycle_from_x0;
use limit_cycle_lab::benchmark::thesis_table::thesis_row;
use limit_cycle_lab::control::PolicyForm;
use limit_cycle_lab::integrate::Tolerances;
use limit_cycle_lab::model::{Case, Swm};
use limit_cycle_lab::sim::{HeelStrike, StepOptions, StepOutcome, step};
use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};

/// The sample interval, s.
const DT: f64 = 0.01;

/// The fitted slope-modified policy's cycle step, sampled every DT.
fn cycle_step(data: &TrainingData, form: PolicyForm) -> HeelStrike {
    let case = Case::SlopeModified;
    let params = case.params().expect("a thesis case");
    let model = Swm::new(params).expect("model");
    let policy = fit_policy(data, &params, form, &FitSettings::default())
        .expect("fit")
        .policy;
    let lc = limit_cycle_from_x0(&model, &policy, 10, &StepOptions::thesis_with_retry())
        .expect("simulates")
        .expect("a limit cycle");
    let options = StepOptions {
        sample_dt: Some(DT),
        ..StepOptions::with_tolerances(Tolerances::TIGHT)
    };
    match step(&model, &policy, lc.fixed_point, &options) {
        Ok(StepOutcome::HeelStrike(hs)) => hs,
        other => panic!("no heel strike: {other:?}"),
    }
}

#[test]
fn the_thesis_work_is_near_the_sum_of_torques_times_the_step_dq() {
    let data = TrainingData::generate().expect("training data");
    for form in [PolicyForm::Unconstrained, PolicyForm::Pf] {
        let hs = cycle_step(&data, form);
        let samples = hs.trajectory.as_deref().expect("sampled");
        // The grid samples k·DT, then the pre-impact state at the step time.
        let (last, grid) = samples.split_last().expect("samples");
        assert_eq!(last.t, hs.step_time);
        assert!(
            grid.iter()
                .enumerate()
                .all(|(k, s)| (s.t - k as f64 * DT).abs() < 1e-9)
        );
        let dq = [hs.end.theta - hs.start.theta, hs.end.phi - hs.start.phi];
        let times_dq = |n: usize| -> f64 {
            samples[..n]
                .iter()
                .map(|s| s.torque[0] * dq[0] + s.torque[1] * dq[1])
                .sum()
        };
        let power = |n: usize| -> f64 {
            samples[..n]
                .iter()
                .map(|s| s.torque[0] * s.state.theta_dot + s.torque[1] * s.state.phi_dot)
                .sum()
        };
        let thesis = thesis_row(Case::SlopeModified, form, false)
            .and_then(|r| r.work)
            .expect("Table 1 prints it");
        let n = grid.len();
        let hyp = [times_dq(n), times_dq(n + 1)];
        let no_dt = [power(n), power(n + 1)];
        println!(
            "slope-modified {}: step {:.4} s, physical work {:.5} J ({:.5} J × {n} = {:.4} J); \
             Σ τ·(q₁ − q₀) = {:.4} J over {n} samples, {:.4} J over {}; \
             Σ τ·q̇ (no dt) = {:.4} / {:.4} J; thesis {thesis} J",
            form.as_str(),
            hs.step_time,
            hs.work,
            hs.work,
            hs.work * n as f64,
            hyp[0],
            hyp[1],
            n + 1,
            no_dt[0],
            no_dt[1],
        );
        let off = |w: f64| (w / thesis - 1.0).abs();
        let nearest = off(hyp[0]).min(off(hyp[1]));
        assert!(nearest < 0.01, "Σ τ·Δq is {:.1} % off", 100.0 * nearest);
        for w in no_dt {
            assert!(w < 0.85 * thesis, "the power sum {w} J vs {thesis} J");
        }
    }
}
