//! Golden determinism test: the same passive walks must give bit-identical
//! results natively and on wasm32 (the core routes sin/cos/pow through `libm`
//! for exactly this reason).
//!
//! Native: `cargo test --no-default-features --test golden`
//! wasm32 (Node, via wasm-bindgen-test-runner):
//!         `cargo test --target wasm32-unknown-unknown --no-default-features --test golden`
//!
//! To regenerate the pinned hashes after an *intended* change of the numerics:
//! run `cargo test --no-default-features --test golden -- --nocapture`, copy
//! the printed `golden_*=0x...` values into the constants below, then run the
//! wasm32 command above: native and wasm32 must agree on the same constants.
//! A hash that changes without an intended change of the numerics, or that
//! differs between the two targets, is a bug.

#[macro_use]
mod common;

use common::{Fnv1a64, walk_hash};
use limit_cycle_lab::integrate::Tolerances;
use limit_cycle_lab::model::{State, Swm};
use limit_cycle_lab::sim::WalkSpec;
use limit_cycle_lab::sim::{Passive, StepOptions, Walk, walk};

/// 20 passive strides from THESIS_X0, thesis tolerances, `sample_dt` = 0.01 s:
/// every sample and every step summary.
const GOLDEN_THESIS_SAMPLED: u64 = 0x4fa0_18fa_f7f1_4127;
/// 20 passive strides from THESIS_X0, TIGHT tolerances, no samples: step summaries.
const GOLDEN_TIGHT_SUMMARY: u64 = 0x6ad9_c57a_5656_db3f;

const STRIDES: usize = 20;
const SAMPLE_DT: f64 = 0.01;

fn thesis_sampled_walk() -> Walk {
    let options = StepOptions {
        sample_dt: Some(SAMPLE_DT),
        ..StepOptions::with_tolerances(Tolerances::THESIS)
    };
    walk(
        &Swm::reference(),
        &Passive,
        WalkSpec::new(State::THESIS_X0, STRIDES),
        &options,
    )
    .expect("valid input")
}

fn tight_walk() -> Walk {
    let options = StepOptions::with_tolerances(Tolerances::TIGHT);
    walk(
        &Swm::reference(),
        &Passive,
        WalkSpec::new(State::THESIS_X0, STRIDES),
        &options,
    )
    .expect("valid input")
}

/// Checks that do not depend on the exact bits: the passive walker from x0
/// walks all strides near the thesis' step time, does no work and loses
/// energy at each impact.
fn sanity(w: &Walk, sampled: bool) {
    assert!(w.walked(), "fell: {:?}", w.fall.as_ref().map(|f| f.reason));
    assert_eq!(w.steps.len(), STRIDES);
    for (i, h) in w.steps.iter().enumerate() {
        assert!(
            (h.step_time - 1.2).abs() <= 0.05,
            "stride {i}: step time {} s outside 1.2 ± 0.05 s",
            h.step_time
        );
        assert_eq!(h.work, 0.0, "stride {i}: a passive walker does no work");
        assert!(
            h.impact_loss > 0.0,
            "stride {i}: impact loss {}",
            h.impact_loss
        );
        assert!(h.energy_min <= h.energy_start && h.energy_start <= h.energy_max);
        assert!(h.start.is_finite() && h.end.is_finite() && h.next.is_finite());
        if i > 0 {
            assert_eq!(h.start, w.steps[i - 1].next, "stride {i} does not chain");
        }
        match (&h.trajectory, sampled) {
            (Some(traj), true) => {
                let expected = (h.step_time / SAMPLE_DT).floor() as usize + 2;
                assert!(
                    traj.len().abs_diff(expected) <= 1,
                    "stride {i}: {} samples, expected about {expected}",
                    traj.len()
                );
                assert_eq!(traj[0].t, 0.0);
                assert_eq!(traj[0].state, h.start);
                let (last, grid) = traj.split_last().expect("samples");
                for (k, s) in grid.iter().enumerate() {
                    assert!(
                        (s.t - k as f64 * SAMPLE_DT).abs() < 1e-12,
                        "stride {i} sample {k} at t = {}",
                        s.t
                    );
                    assert!(s.t < h.step_time);
                    assert_eq!(s.torque, [0.0, 0.0]);
                }
                // The trajectory closes exactly at the heel strike.
                assert_eq!(last.t, h.step_time, "stride {i}: last sample time");
                assert_eq!(last.state, h.end, "stride {i}: last sample state");
            }
            (None, false) => {}
            (t, _) => panic!(
                "stride {i}: trajectory present = {}, expected {sampled}",
                t.is_some()
            ),
        }
    }
}

#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
#[cfg_attr(not(target_arch = "wasm32"), test)]
fn fnv1a64_reference_vectors() {
    let digest = |s: &str| {
        let mut h = Fnv1a64::new();
        h.bytes(s.as_bytes());
        h.finish()
    };
    assert_eq!(digest(""), 0xcbf2_9ce4_8422_2325);
    assert_eq!(digest("a"), 0xaf63_dc4c_8601_ec8c);
    assert_eq!(digest("foobar"), 0x8594_4171_f739_67e8);
}

#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
#[cfg_attr(not(target_arch = "wasm32"), test)]
fn golden_thesis_sampled_walk() {
    let w = thesis_sampled_walk();
    sanity(&w, true);
    let hash = walk_hash(&w, true);
    out!(
        "golden_thesis_sampled=0x{hash:016x} ({})",
        std::env::consts::ARCH
    );
    assert_eq!(
        hash, GOLDEN_THESIS_SAMPLED,
        "thesis/sampled hash 0x{hash:016x} != pinned 0x{GOLDEN_THESIS_SAMPLED:016x}"
    );
}

#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
#[cfg_attr(not(target_arch = "wasm32"), test)]
fn golden_tight_summary_walk() {
    let w = tight_walk();
    sanity(&w, false);
    let hash = walk_hash(&w, false);
    out!(
        "golden_tight_summary=0x{hash:016x} ({})",
        std::env::consts::ARCH
    );
    assert_eq!(
        hash, GOLDEN_TIGHT_SUMMARY,
        "tight/summary hash 0x{hash:016x} != pinned 0x{GOLDEN_TIGHT_SUMMARY:016x}"
    );
}

/// A short learning run on the slope-modified case: the whole curve (J0..J3),
/// the fitted weights and the learned weights. Pins the fit (basin scan, RLS)
/// and PoWER (ChaCha noise, Box–Muller, update) on both targets.
const GOLDEN_LEARNING: u64 = 0x24b4_3a8a_a858_4d59;

#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
#[cfg_attr(not(target_arch = "wasm32"), test)]
fn golden_learning_curve() {
    use limit_cycle_lab::control::PolicyForm;
    use limit_cycle_lab::learn::{EpisodeSettings, Power, PowerSettings};
    use limit_cycle_lab::model::Case;
    use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};

    let data = TrainingData::generate().expect("training data");
    let target = Case::SlopeModified.params().expect("case");
    let initial = fit_policy(&data, &target, PolicyForm::Pf, &FitSettings::default())
        .expect("fit")
        .policy;
    let settings = PowerSettings {
        batch: 12,
        elite: 4,
        iterations: 3,
        variance_start: 1e-8,
        variance_end: 1e-13,
        episode: EpisodeSettings {
            horizon: 4,
            ..EpisodeSettings::default()
        },
    };
    let model = Swm::new(target).expect("model");
    let mut power = Power::new(model, initial.clone(), settings, 42).expect("settings");
    while power.next_iter().is_some() {}
    assert_eq!(power.returns().len(), 4);
    assert!(power.returns().iter().all(|j| j.is_finite() && *j >= 0.0));
    let mut h = Fnv1a64::new();
    for v in initial
        .weights()
        .iter()
        .chain(power.returns())
        .chain(power.policy().weights())
    {
        h.f64(*v);
    }
    let hash = h.finish();
    out!("golden_learning=0x{hash:016x} ({})", std::env::consts::ARCH);
    assert_eq!(
        hash, GOLDEN_LEARNING,
        "learning hash 0x{hash:016x} != pinned 0x{GOLDEN_LEARNING:016x}"
    );
}
