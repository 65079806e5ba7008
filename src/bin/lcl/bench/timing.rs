//! The timed loops of `lcl bench`: chained strides and sin/cos pairs.

#![allow(clippy::disallowed_methods)] // the CLI, unlike the core, may read the clock

use std::hint::black_box;
use std::time::Instant;

use limit_cycle_lab::model::{State, Swm};
use limit_cycle_lab::sim::{Controller, StepOptions, StepOutcome, step};

/// The median of `v` (NaN if empty).
pub fn median(mut v: Vec<f64>) -> f64 {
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

/// How many strides, in how many batches.
#[derive(Clone, Copy, Debug)]
pub struct Batches {
    pub batch: usize,
    pub batches: usize,
}

/// Median µs per stride and RHS evaluations per stride, chaining strides from `start`.
pub fn time_strides<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    start: State,
    options: &StepOptions,
    n: Batches,
) -> Result<(f64, f64), String> {
    let mut per_stride = Vec::with_capacity(n.batches);
    let mut evals = 0usize;
    let mut strides = 0usize;
    for _ in 0..n.batches {
        let mut state = start;
        let t0 = Instant::now();
        for _ in 0..n.batch {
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
        per_stride.push(t0.elapsed().as_secs_f64() * 1e6 / n.batch as f64);
    }
    Ok((median(per_stride), evals as f64 / strides.max(1) as f64))
}

/// Median ns per call of a sin+cos pair over a spread of angles.
pub fn time_sincos(f: impl Fn(f64) -> (f64, f64)) -> f64 {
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
