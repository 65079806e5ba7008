//! What `lcl bench` measures: passive and controlled strides, the basin scan
//! and fit, one PoWER iteration, and libm's sin/cos against std's.

#![allow(clippy::disallowed_methods)] // the CLI, unlike the core, may read the clock

use std::time::Instant;

use limit_cycle_lab::control::{Policy, PolicyForm};
use limit_cycle_lab::gait::{find_fixed_point, passive_gait};
use limit_cycle_lab::integrate::Tolerances;
use limit_cycle_lab::learn::{Power, PowerSettings};
use limit_cycle_lab::model::{Case, State, Swm, SwmParams};
use limit_cycle_lab::sim::{Passive, StepOptions};
use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};

use super::timing::{Batches, median, time_sincos, time_strides};

/// Repetitions of the timed basin scan and fit.
pub const FIT_RUNS: usize = 5;
/// Repetitions of the timed PoWER run.
pub const POWER_RUNS: usize = 5;
/// Iterations of each timed PoWER run.
pub const POWER_ITERATIONS: usize = 7;

/// The figures of one `lcl bench` run.
pub struct Figures {
    pub n: Batches,
    pub passive_us: f64,
    pub evals: f64,
    pub tight_us: f64,
    pub tight_evals: f64,
    pub controlled_us: f64,
    pub controlled_evals: f64,
    pub fit_s: f64,
    pub power_iteration_ms: f64,
    pub libm_ns: f64,
    pub std_ns: f64,
    /// Extra µs per thesis stride for libm's sin/cos over std's.
    pub libm_extra_us: f64,
}

/// Measures everything, `batch` strides per timed batch, `batches` batches.
pub fn measure(batch: usize, batches: usize) -> Result<Figures, String> {
    let n = Batches { batch, batches };
    let thesis = StepOptions::with_tolerances(Tolerances::THESIS);
    let tight = StepOptions::with_tolerances(Tolerances::TIGHT);
    let model = Swm::reference();
    let gait = passive_gait(SwmParams::default(), thesis).map_err(|e| e.to_string())?;
    let (passive_us, evals) = time_strides(&model, &Passive, gait.state, &thesis, n)?;
    // Tight strides cost about 20 thesis strides: time fewer of them.
    let tight_n = Batches {
        batch: (batch / 20).max(1),
        batches,
    };
    let (tight_us, tight_evals) = time_strides(&model, &Passive, gait.state, &tight, tight_n)?;
    let (fit_s, policy, target) = time_fit()?;
    let flat = Swm::new(target).map_err(|e| e.to_string())?;
    // The limit cycle is found at tight tolerances: at thesis tolerances the
    // controlled stride map is too rough for Newton's method.
    let cycle =
        find_fixed_point(&flat, &policy, State::THESIS_X0, &tight).map_err(|e| e.to_string())?;
    let (controlled_us, controlled_evals) = time_strides(&flat, &policy, cycle.state, &thesis, n)?;
    let power_iteration_ms = time_power(flat, target)?;
    let libm_ns = time_sincos(libm::sincos);
    let std_ns = time_sincos(f64::sin_cos);
    Ok(Figures {
        n,
        passive_us,
        evals,
        tight_us,
        tight_evals,
        controlled_us,
        controlled_evals,
        fit_s,
        power_iteration_ms,
        libm_ns,
        std_ns,
        // Two sin/cos pairs per RHS evaluation (see model::dynamics).
        libm_extra_us: 2.0 * evals * (libm_ns - std_ns) * 1e-3,
    })
}

/// Median seconds of the basin scan plus the slope-modified PF fit, and that
/// policy with its model.
fn time_fit() -> Result<(f64, Policy, SwmParams), String> {
    let target = Case::SlopeModified.params().ok_or("no case model")?;
    let mut runs = Vec::new();
    let mut last = None;
    for _ in 0..FIT_RUNS {
        let t0 = Instant::now();
        let data = TrainingData::generate().map_err(|e| e.to_string())?;
        let report = fit_policy(&data, &target, PolicyForm::Pf, &FitSettings::default())
            .map_err(|e| e.to_string())?;
        runs.push(t0.elapsed().as_secs_f64());
        last = Some(report.policy);
    }
    Ok((median(runs), last.ok_or("no fit")?, target))
}

/// Median ms of one PoWER iteration (100 episodes × 10 strides and the
/// noise-free one, one thread) from the slope-modified unconstrained fit.
fn time_power(flat: Swm, target: SwmParams) -> Result<f64, String> {
    let data = TrainingData::generate().map_err(|e| e.to_string())?;
    let fit = fit_policy(
        &data,
        &target,
        PolicyForm::Unconstrained,
        &FitSettings::default(),
    )
    .map_err(|e| e.to_string())?;
    let settings = PowerSettings {
        iterations: POWER_ITERATIONS,
        ..PowerSettings::paper()
    };
    // The same seeded run, repeated: the median over all its iterations is
    // steadier than over one run's on a busy machine.
    let mut iteration_ms = Vec::new();
    for _ in 0..POWER_RUNS {
        let mut power =
            Power::new(flat, fit.policy.clone(), settings, 1).map_err(|e| e.to_string())?;
        while !power.is_finished() {
            let t0 = Instant::now();
            power.next_iter();
            iteration_ms.push(t0.elapsed().as_secs_f64() * 1e3);
        }
    }
    Ok(median(iteration_ms))
}
