//! Benchmark of one passive stride (thesis tolerances, no sampling) on the
//! limit cycle, run in wasm32 (Node, via wasm-bindgen-test-runner) and, for the
//! ratio, natively with the same loop. `#[ignore]`d, so normal test runs skip
//! it; `scripts/bench_wasm.sh` runs both and prints the figures.
//!
//! wasm32: `cargo test --release --target wasm32-unknown-unknown --no-default-features \
//!          --test wasm_bench -- --ignored --nocapture`
//! native: `cargo test --release --no-default-features --test wasm_bench -- --ignored --nocapture`
//!
//! Prints `wasm_passive_stride_us=<median µs>` on wasm32 and
//! `native_passive_stride_us=<median µs>` natively (one line each, machine-readable).

mod common;

use limit_cycle_lab::sim::WalkSpec;
use std::hint::black_box;

use limit_cycle_lab::model::{State, Swm};
use limit_cycle_lab::sim::{Passive, StepOptions, StepOutcome, step, walk};

/// Strides walked from THESIS_X0 before timing, to sit on the limit cycle.
const CONVERGE_STRIDES: usize = 50;
/// Strides per timed repetition.
const STRIDES: usize = 10_000;
/// Timed repetitions (the median is reported), after one untimed warm-up.
const REPETITIONS: usize = 11;

#[cfg(target_arch = "wasm32")]
const TARGET: &str = "wasm";
#[cfg(not(target_arch = "wasm32"))]
const TARGET: &str = "native";

/// A millisecond clock: `performance.now()` in JS (sub-ms resolution in Node),
/// falling back to `Date.now()`; `Instant` natively.
struct Clock {
    #[cfg(target_arch = "wasm32")]
    perf_now: Option<(wasm_bindgen::JsValue, js_sys::Function)>,
    #[cfg(not(target_arch = "wasm32"))]
    origin: std::time::Instant,
}

impl Clock {
    #[cfg(target_arch = "wasm32")]
    fn new() -> Self {
        use wasm_bindgen::{JsCast, JsValue};
        let perf = js_sys::Reflect::get(&js_sys::global(), &JsValue::from_str("performance"))
            .ok()
            .filter(|p| p.is_object());
        let perf_now = perf.and_then(|p| {
            let now = js_sys::Reflect::get(&p, &JsValue::from_str("now")).ok()?;
            Some((p, now.dyn_into::<js_sys::Function>().ok()?))
        });
        Self { perf_now }
    }

    #[cfg(target_arch = "wasm32")]
    fn name(&self) -> &'static str {
        if self.perf_now.is_some() {
            "performance.now()"
        } else {
            "Date.now()"
        }
    }

    #[cfg(target_arch = "wasm32")]
    fn now_ms(&self) -> f64 {
        self.perf_now
            .as_ref()
            .and_then(|(p, now)| now.call0(p).ok()?.as_f64())
            .unwrap_or_else(js_sys::Date::now)
    }

    #[cfg(not(target_arch = "wasm32"))]
    #[allow(clippy::disallowed_methods)] // a benchmark, not the core: it needs a clock
    fn new() -> Self {
        Self {
            origin: std::time::Instant::now(),
        }
    }

    #[cfg(not(target_arch = "wasm32"))]
    fn name(&self) -> &'static str {
        "std::time::Instant"
    }

    #[cfg(not(target_arch = "wasm32"))]
    fn now_ms(&self) -> f64 {
        self.origin.elapsed().as_secs_f64() * 1e3
    }
}

/// `n` chained passive strides from `start`; returns a checksum of the step
/// times (so the work cannot be optimized away) and the RHS evaluations.
fn strides(model: &Swm, start: State, n: usize, options: &StepOptions) -> (f64, usize) {
    let mut state = start;
    let mut sum = 0.0;
    let mut evals = 0;
    for i in 0..n {
        match step(model, &Passive, black_box(state), options).expect("valid input") {
            StepOutcome::HeelStrike(hs) => {
                sum += hs.step_time;
                evals += hs.stats.rhs_evals;
                state = hs.next;
            }
            StepOutcome::Fall(f) => panic!("benchmark walker fell at stride {i}: {:?}", f.reason),
        }
    }
    (black_box(sum), evals)
}

fn median(v: Vec<f64>) -> f64 {
    limit_cycle_lab::math::stats::median(&v).unwrap_or(f64::NAN)
}

#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[ignore = "benchmark: run with --ignored --nocapture (scripts/bench_wasm.sh)"]
fn bench_passive_stride() {
    let model = Swm::reference();
    let options = StepOptions::default(); // thesis tolerances, no sampling
    let settle = walk(
        &model,
        &Passive,
        WalkSpec::new(State::THESIS_X0, CONVERGE_STRIDES),
        &options,
    )
    .expect("valid input");
    assert!(settle.walked(), "the passive walker fell while converging");
    let start = settle.final_state().expect("walked at least one stride");

    let clock = Clock::new();
    let (checksum, evals) = strides(&model, start, STRIDES, &options); // warm-up
    let mut per_stride_us = Vec::with_capacity(REPETITIONS);
    for _ in 0..REPETITIONS {
        let t0 = clock.now_ms();
        let (sum, _) = strides(&model, start, STRIDES, &options);
        let t1 = clock.now_ms();
        assert_eq!(
            sum.to_bits(),
            checksum.to_bits(),
            "repetitions must be identical"
        );
        per_stride_us.push((t1 - t0) * 1e3 / STRIDES as f64);
    }
    let reps: Vec<String> = per_stride_us.iter().map(|v| format!("{v:.3}")).collect();
    let min = per_stride_us.iter().copied().fold(f64::INFINITY, f64::min);
    let us = median(per_stride_us);
    out!(
        "{TARGET}: {REPETITIONS} repetitions x {STRIDES} strides ({}), {:.1} RHS evaluations/stride, \
         mean step time {:.6} s; µs/stride per repetition: [{}], min {min:.3}",
        clock.name(),
        evals as f64 / STRIDES as f64,
        checksum / STRIDES as f64,
        reps.join(", ")
    );
    out!("{TARGET}_passive_stride_us={us:.3}");
}

/// One PoWER iteration (100 episodes × 10 strides + the noise-free one) of the
/// slope-modified unconstrained policy at thesis tolerances, single-threaded;
/// and the same with the PF policy (the page's default form). Each is the
/// median over five runs of the same seeded 7 iterations, as `lcl bench`.
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[ignore = "benchmark: run with --ignored --nocapture (scripts/bench_wasm.sh)"]
fn bench_power_iteration() {
    use limit_cycle_lab::control::PolicyForm;
    use limit_cycle_lab::learn::{Power, PowerSettings};
    use limit_cycle_lab::model::Case;
    use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};

    let data = TrainingData::generate().expect("training data");
    let target = Case::SlopeModified.params().expect("case");
    let model = Swm::new(target).expect("model");
    let clock = Clock::new();
    for (param, key) in [
        (PolicyForm::Unconstrained, "power_iteration_ms"),
        (PolicyForm::Pf, "pf_power_iteration_ms"),
    ] {
        let initial = fit_policy(&data, &target, param, &FitSettings::default())
            .expect("fit")
            .policy;
        let settings = PowerSettings {
            iterations: 7,
            ..PowerSettings::paper()
        };
        let mut ms = Vec::new();
        for _ in 0..5 {
            let mut power = Power::new(model, initial.clone(), settings, 1).expect("settings");
            while !power.is_finished() {
                let t0 = clock.now_ms();
                power.next_iter();
                ms.push(clock.now_ms() - t0);
            }
        }
        out!("{TARGET}_{key}={:.3}", median(ms));
    }
}

/// Loading a policy file of `MAX_CENTERS` random centres, as the CLI and the
/// page do (`PolicyFile::from_json`, then `policy()`): spread over 83 and
/// over 166 support radii (the widest index a basis may have: nearly
/// `MAX_CELLS` cells of a sixth of a radius), and packed inside one support.
/// Prints the median of 11 loads of each and `{target}_max_policy_load_ms=`
/// for the slowest.
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[ignore = "benchmark: run with --ignored --nocapture (scripts/bench_wasm.sh)"]
fn bench_max_policy_load() {
    use limit_cycle_lab::control::rbf::{MAX_CELLS, MAX_CENTERS};
    use limit_cycle_lab::synthesis::policy_file::PolicyFile;

    let clock = Clock::new();
    let widest =
        |per_radius: f64| ((MAX_CELLS as f64).sqrt() / per_radius - 3.0) * 10f64.to_radians();
    let mut slowest = 0.0_f64;
    for (name, side) in [
        ("spread over 83 radii", widest(12.0)),
        ("spread over 166 radii", widest(6.0)),
        ("packed in one support", 0.1),
    ] {
        let text = common::random_policy_json(MAX_CENTERS, side, 1);
        let mut ms = Vec::new();
        for _ in 0..11 {
            let t0 = clock.now_ms();
            let file = PolicyFile::from_json(black_box(&text)).expect("loads");
            let policy = file.policy().expect("valid");
            ms.push(clock.now_ms() - t0);
            black_box(policy);
        }
        let m = median(ms);
        out!(
            "{TARGET}: {MAX_CENTERS} centres {name} ({side:.2} rad), {} bytes: {m:.2} ms",
            text.len()
        );
        slowest = slowest.max(m);
    }
    out!("{TARGET}_max_policy_load_ms={slowest:.2}");
}
