//! The simulations the lesson claims are checked against, each run once:
//! walks of the passive walker, its cycles, the basin scan, the fits and
//! the learning runs. All at the thesis' tolerances unless named.

use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

use limit_cycle_lab::app::state::LearnSettings;
use limit_cycle_lab::integrate::Tolerances;
use limit_cycle_lab::prelude::*;
use limit_cycle_lab::synthesis::training::ScanGrid;

pub type Res<T> = Result<T, String>;

/// The passive walker's model at `slope` (reference foot mass).
pub fn model(slope: f64) -> Swm {
    Swm::new(SwmParams::with_slope_and_foot_mass(slope, 0.001)).expect("a valid slope")
}

/// The model of a thesis case.
pub fn case_model(case: Case) -> Swm {
    Swm::new(case.params().expect("a thesis case")).expect("a valid case")
}

pub fn thesis() -> StepOptions {
    StepOptions::default()
}

pub fn tight() -> StepOptions {
    StepOptions::with_tolerances(Tolerances::TIGHT)
}

/// The passive walker from x0 at `slope`, up to `steps` steps.
pub fn walk_x0(slope: f64, steps: usize) -> Res<Walk> {
    walk(
        &model(slope),
        &Passive,
        WalkSpec::new(State::THESIS_X0, steps),
        &thesis(),
    )
    .map_err(|e| e.to_string())
}

/// `steps` completed steps from x0, or why not.
pub fn walked_x0(slope: f64, steps: usize) -> Res<Walk> {
    let w = walk_x0(slope, steps)?;
    match &w.fall {
        None => Ok(w),
        Some(f) => Err(format!(
            "from x0 at γ = {slope} the walker falls in step {} ({})",
            w.steps.len() + 1,
            f.reason.as_str()
        )),
    }
}

/// The passive cycle at `slope` (tight tolerances if `tight_tol`).
pub fn cycle(slope: f64, tight_tol: bool) -> Res<FixedPoint> {
    let options = if tight_tol { tight() } else { thesis() };
    passive_gait(*model(slope).params(), options).map_err(|e| e.to_string())
}

/// The passive walker from its cycle at `slope` with θ̇ × (1 − 1e-3), `strides` strides.
pub fn walk_near_cycle(slope: f64, strides: usize) -> Res<Walk> {
    let fp = cycle(slope, false)?;
    let start = State {
        theta_dot: fp.state.theta_dot * (1.0 - 1e-3),
        ..fp.state
    };
    walk(
        &model(slope),
        &Passive,
        WalkSpec::new(start, strides),
        &thesis(),
    )
    .map_err(|e| e.to_string())
}

/// The heel strikes from x0 at `slope`: x0, then each step's next start.
pub fn heel_strikes_x0(slope: f64, strides: usize) -> Res<Vec<State>> {
    let w = walked_x0(slope, strides)?;
    Ok(std::iter::once(State::THESIS_X0)
        .chain(w.steps.iter().map(|s| s.next))
        .collect())
}

/// The basin scan of Section 4.2.
pub fn training() -> &'static TrainingData {
    static DATA: OnceLock<TrainingData> = OnceLock::new();
    DATA.get_or_init(|| TrainingData::generate().expect("the basin scan"))
}

/// The scan's convergence tolerance.
pub fn scan_tolerance() -> [f64; 2] {
    ScanGrid::default().tolerance
}

/// The fit of `form` for `case` (the page's and the CLI's settings).
pub fn fit(case: Case, form: PolicyForm) -> FitReport {
    type Fits = Mutex<HashMap<(&'static str, &'static str), FitReport>>;
    static FITS: OnceLock<Fits> = OnceLock::new();
    let fits = FITS.get_or_init(Default::default);
    let key = (case.as_str(), form.as_str());
    if let Some(f) = fits.lock().expect("fits").get(&key) {
        return f.clone();
    }
    let params = case.params().expect("a thesis case");
    let f = fit_policy(training(), &params, form, &FitSettings::default()).expect("the fit");
    fits.lock().expect("fits").insert(key, f.clone());
    f
}

/// The slope-modified PF from x0, `steps` steps on flat ground.
pub fn pf_walk(steps: usize) -> Res<Walk> {
    let policy = fit(Case::SlopeModified, PolicyForm::Pf).policy;
    let w = walk(
        &case_model(Case::SlopeModified),
        &policy,
        WalkSpec::new(State::THESIS_X0, steps),
        &thesis(),
    )
    .map_err(|e| e.to_string())?;
    match w.fall {
        None => Ok(w),
        Some(f) => Err(format!("the PF walker falls ({})", f.reason.as_str())),
    }
}

/// A learning run's noise-free returns and zero-return episodes per iteration.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    pub returns: Vec<f64>,
    pub zeros: Vec<usize>,
}

/// PoWER on the mass-modified case from the fit of `form`, with the page's
/// settings at σ²_start `variance` (σ²_end = σ²_start × 1e-5) and `seed`, 3 iterations.
pub fn learn(form: PolicyForm, variance: f64, seed: u64) -> Run {
    type Runs = Mutex<HashMap<(&'static str, u64, u64), Run>>;
    static RUNS: OnceLock<Runs> = OnceLock::new();
    let runs = RUNS.get_or_init(Default::default);
    let key = (form.as_str(), variance.to_bits(), seed);
    if let Some(r) = runs.lock().expect("runs").get(&key) {
        return r.clone();
    }
    let mut settings = LearnSettings::default();
    settings.set_variance(variance);
    let policy = fit(Case::MassModified, form).policy;
    let mut power = Power::new(case_model(Case::MassModified), policy, settings.power, seed)
        .expect("PoWER settings");
    let mut zeros = vec![0];
    for _ in 0..3 {
        power.next_iter().expect("an iteration");
        zeros.push(power.batch_returns().iter().filter(|r| **r == 0.0).count());
    }
    let run = Run {
        returns: power.returns().to_vec(),
        zeros,
    };
    runs.lock().expect("runs").insert(key, run.clone());
    run
}
