//! `lcl bench`: timings of the core on this machine (single thread). Medians of
//! repeated batches; the figures are measurements, never goals checked in tests.

#![allow(clippy::disallowed_methods)] // the CLI, unlike the core, may read the clock

use std::hint::black_box;
use std::time::Instant;

use clap::Args;
use limit_cycle_lab::control::PolicyForm;
use limit_cycle_lab::gait::{find_fixed_point, passive_gait};
use limit_cycle_lab::integrate::Tolerances;
use limit_cycle_lab::learn::{Power, PowerSettings};
use limit_cycle_lab::model::{Case, State, Swm, SwmParams};
use limit_cycle_lab::sim::{Controller, Passive, StepOptions, StepOutcome, step};
use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};
use serde_json::json;

use crate::args::print_json;

/// Repetitions of the timed PoWER run (7 iterations each).
const POWER_RUNS: usize = 5;

/// Arguments of `lcl bench`.
#[derive(Args, Debug)]
pub struct BenchArgs {
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Strides per timed batch.
    #[arg(long, default_value_t = 1000)]
    pub batch: usize,
    /// Timed batches (the median is reported); keep batch × batches ≥ 10000 strides for stable figures.
    #[arg(long, default_value_t = 15)]
    pub batches: usize,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n == 0 {
        f64::NAN
    } else if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Median µs per stride and RHS evaluations per stride, chaining strides from `start`.
fn time_strides<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    start: State,
    options: &StepOptions,
    batch: usize,
    batches: usize,
) -> Result<(f64, f64), String> {
    let mut per_stride = Vec::with_capacity(batches);
    let mut evals = 0usize;
    let mut strides = 0usize;
    for _ in 0..batches {
        let mut state = start;
        let t0 = Instant::now();
        for _ in 0..batch {
            match step(model, controller, black_box(state), options).map_err(|e| e.to_string())? {
                StepOutcome::HeelStrike(hs) => {
                    evals += hs.stats.rhs_evals;
                    strides += 1;
                    state = hs.next;
                }
                StepOutcome::Fall(f) => {
                    return Err(format!("benchmark walker fell: {}", f.reason.as_str()));
                }
            }
        }
        per_stride.push(t0.elapsed().as_secs_f64() * 1e6 / batch as f64);
    }
    Ok((median(per_stride), evals as f64 / strides.max(1) as f64))
}

/// Median ns per call of a sin+cos pair over a spread of angles.
fn time_sincos(f: impl Fn(f64) -> (f64, f64)) -> f64 {
    let xs: Vec<f64> = (0..1024).map(|i| -0.8 + 1.6 * i as f64 / 1023.0).collect();
    let mut runs = Vec::new();
    for _ in 0..11 {
        let t0 = Instant::now();
        let mut acc = 0.0;
        for _ in 0..200 {
            for &x in &xs {
                let (s, c) = f(black_box(x));
                acc += s + c;
            }
        }
        black_box(acc);
        runs.push(t0.elapsed().as_secs_f64() * 1e9 / (200.0 * xs.len() as f64));
    }
    median(runs)
}

/// Runs `lcl bench`.
pub fn run(a: &BenchArgs) -> Result<(), String> {
    if a.batch == 0 || a.batches == 0 {
        return Err("--batch and --batches must be positive".into());
    }
    let thesis = StepOptions::with_tolerances(Tolerances::THESIS);
    let tight = StepOptions::with_tolerances(Tolerances::TIGHT);
    let model = Swm::reference();
    let gait = passive_gait(SwmParams::default(), thesis).map_err(|e| e.to_string())?;
    let (passive_us, evals) =
        time_strides(&model, &Passive, gait.state, &thesis, a.batch, a.batches)?;
    let (tight_us, tight_evals) = time_strides(
        &model,
        &Passive,
        gait.state,
        &tight,
        (a.batch / 20).max(1),
        a.batches,
    )?;
    // Basin scan plus fit, and the slope-modified PF policy on its own limit cycle.
    let mut fit_runs = Vec::new();
    let mut last = None;
    for _ in 0..5 {
        let t0 = Instant::now();
        let data = TrainingData::generate().map_err(|e| e.to_string())?;
        let target = Case::SlopeModified.params().ok_or("no case model")?;
        let report = fit_policy(&data, &target, PolicyForm::Pf, &FitSettings::default())
            .map_err(|e| e.to_string())?;
        fit_runs.push(t0.elapsed().as_secs_f64());
        last = Some((report.policy, target));
    }
    let (policy, target) = last.ok_or("no fit")?;
    let flat = Swm::new(target).map_err(|e| e.to_string())?;
    // The limit cycle is found at tight tolerances (at thesis tolerances the
    // controlled stride map jitters by ~1e-3 rad, too rough for Newton).
    let cycle =
        find_fixed_point(&flat, &policy, State::THESIS_X0, &tight).map_err(|e| e.to_string())?;
    let (controlled_us, controlled_evals) =
        time_strides(&flat, &policy, cycle.state, &thesis, a.batch, a.batches)?;
    // One PoWER iteration: 100 episodes × 10 strides + the noise-free one, single-threaded.
    let data = TrainingData::generate().map_err(|e| e.to_string())?;
    let unconstrained = fit_policy(
        &data,
        &target,
        PolicyForm::Unconstrained,
        &FitSettings::default(),
    )
    .map_err(|e| e.to_string())?
    .policy;
    let settings = PowerSettings {
        iterations: 7,
        ..PowerSettings::default()
    };
    // The same seeded 7-iteration run, repeated: the median over all its
    // iterations is steadier than over one run's seven on a busy machine.
    let mut iteration_ms = Vec::new();
    for _ in 0..POWER_RUNS {
        let mut power =
            Power::new(flat, unconstrained.clone(), settings, 1).map_err(|e| e.to_string())?;
        while !power.is_finished() {
            let t0 = Instant::now();
            power.next_iter();
            iteration_ms.push(t0.elapsed().as_secs_f64() * 1e3);
        }
    }
    let power_iteration_ms = median(iteration_ms);
    let libm_ns = time_sincos(libm::sincos);
    let std_ns = time_sincos(f64::sin_cos);
    // Two sin/cos pairs per RHS evaluation (see model::dynamics).
    let libm_extra_us = 2.0 * evals * (libm_ns - std_ns) * 1e-3;
    if a.json {
        return print_json(&json!({
            "passive_stride_us": passive_us,
            "rhs_evals_per_stride": evals,
            "strides_timed": a.batch * a.batches,
            "tight_stride_us": tight_us,
            "controlled_stride_us": controlled_us,
            "controlled_rhs_evals_per_stride": controlled_evals,
            "basin_scan_and_fit_s": median(fit_runs.clone()),
            "power_iteration_ms": power_iteration_ms,
            "tight_rhs_evals_per_stride": tight_evals,
            "libm_sincos_ns": libm_ns,
            "std_sincos_ns": std_ns,
            "libm_cost_per_stride_us": libm_extra_us,
        }));
    }
    println!(
        "passive stride, thesis tolerances: {passive_us:.3} µs ({evals:.0} RHS evaluations), median of {} batches × {}",
        a.batches, a.batch
    );
    println!(
        "passive stride, tight tolerances:  {tight_us:.3} µs ({tight_evals:.0} RHS evaluations)"
    );
    println!(
        "controlled stride (slope-modified PF, own limit cycle): {controlled_us:.3} µs ({controlled_evals:.0} RHS evaluations)"
    );
    println!(
        "basin scan + PF fit: {:.3} s (median of 5)",
        median(fit_runs)
    );
    println!(
        "one PoWER iteration (100 episodes × 10 strides, slope-modified unconstrained, one thread): {power_iteration_ms:.3} ms (median of {} iterations)",
        POWER_RUNS * settings.iterations
    );
    println!(
        "sin+cos pair: libm {libm_ns:.2} ns, std {std_ns:.2} ns → libm costs {libm_extra_us:+.3} µs per thesis stride"
    );
    Ok(())
}
