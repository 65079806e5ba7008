//! The work units of `lcl reproduce`, in row order: per case and form the
//! fitted policy's criteria and one unit per learning trial (seed t), then per
//! case the virtual-gravity controller's criteria. Each is measured by the
//! Table 1 criteria at thesis tolerances with the thesis' retry.

use std::collections::BTreeMap;

use indicatif::ProgressBar;
use limit_cycle_lab::benchmark::{Criteria, criteria, criteria_of};
use limit_cycle_lab::control::{Policy, PolicyForm, VirtualGravity};
use limit_cycle_lab::learn::PowerSettings;
use limit_cycle_lab::model::{Case, Swm};
use limit_cycle_lab::sim::StepOptions;
use limit_cycle_lab::synthesis::least_squares::Weighting;
use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};
use rayon::prelude::*;

use super::record::{CriteriaRecord, UnitResult};

use crate::shard::Shard;
use crate::trials::{Select, paper_variances, progress, run_trial};

/// The forms of Table 1, in its order.
pub const FORMS: [PolicyForm; 2] = [PolicyForm::Unconstrained, PolicyForm::Pf];
/// Steps from x0 of the criteria.
const STEPS: usize = 10;

/// One unit of work.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Unit {
    /// The fitted policy of a case and form.
    Initial(Case, PolicyForm),
    /// Learning trial t (seed t) from that policy.
    Trial(Case, PolicyForm, usize),
    /// Virtual gravity on a case's model.
    VirtualGravity(Case),
}

/// What the run depends on.
pub struct Setup {
    pub trials: usize,
    pub iterations: usize,
    pub select: Select,
    /// γ_v of the virtual-gravity rows, rad.
    pub virtual_slope: f64,
    /// λ_p, λ_e of the fit, if weighed.
    pub sample_weights: Option<[f64; 2]>,
}

/// Every unit of a run with `trials` trials per learned row, in row order.
pub fn layout(trials: usize) -> Vec<Unit> {
    let mut v = Vec::new();
    for case in Case::THESIS {
        for param in FORMS {
            v.push(Unit::Initial(case, param));
            v.extend((0..trials).map(|t| Unit::Trial(case, param, t)));
        }
        v.push(Unit::VirtualGravity(case));
    }
    v
}

/// The fitted policies the units of `shard` need, by (case, form).
type Fits = BTreeMap<(&'static str, &'static str), (Swm, Policy)>;

fn fits(setup: &Setup, owned: &[(usize, Unit)]) -> Result<Fits, String> {
    let data = TrainingData::generate().map_err(|e| e.to_string())?;
    let settings = FitSettings {
        weighting: setup.sample_weights.map(|[p, e]| Weighting::samples(p, e)),
        ..FitSettings::default()
    };
    let mut fits = Fits::new();
    for (_, unit) in owned {
        let (Unit::Initial(case, param) | Unit::Trial(case, param, _)) = *unit else {
            continue;
        };
        if let std::collections::btree_map::Entry::Vacant(slot) =
            fits.entry((case.as_str(), param.as_str()))
        {
            let target = case.params().ok_or("case without model")?;
            let model = Swm::new(target).map_err(|e| e.to_string())?;
            let policy = fit_policy(&data, &target, param, &settings)
                .map_err(|e| e.to_string())?
                .policy;
            slot.insert((model, policy));
        }
    }
    Ok(fits)
}

/// The results of the units of `shard`, computed in parallel (each unit's
/// learning batches in parallel too).
pub fn compute(
    setup: &Setup,
    shard: Shard,
    quiet: bool,
) -> Result<BTreeMap<usize, UnitResult>, String> {
    let owned: Vec<(usize, Unit)> = layout(setup.trials)
        .into_iter()
        .enumerate()
        .filter(|(u, _)| shard.owns(*u))
        .collect();
    if owned.is_empty() {
        return Ok(BTreeMap::new());
    }
    let fits = fits(setup, &owned)?;
    let learning = owned.iter().filter(|(_, u)| matches!(u, Unit::Trial(..)));
    let bar = progress(
        (learning.count() * setup.iterations) as u64,
        quiet,
        "Table 1",
    );
    let results = owned
        .par_iter()
        .map(|&(u, unit)| Ok((u, run_unit(setup, &fits, unit, &bar)?)))
        .collect();
    bar.finish_and_clear();
    results
}

/// One unit's result.
fn run_unit(
    setup: &Setup,
    fits: &Fits,
    unit: Unit,
    bar: &ProgressBar,
) -> Result<UnitResult, String> {
    let options = StepOptions::thesis_with_retry();
    let fitted = |case: Case, param: PolicyForm| {
        fits.get(&(case.as_str(), param.as_str()))
            .ok_or_else(|| format!("no fit of {} {}", case.as_str(), param.as_str()))
    };
    Ok(match unit {
        Unit::Initial(case, param) => {
            let (model, policy) = fitted(case, param)?;
            of(&criteria(model, Some(policy), STEPS, &options))
        }
        Unit::Trial(case, param, t) => {
            let (model, initial) = fitted(case, param)?;
            let (vs, ve) = paper_variances(case, param);
            let settings = PowerSettings {
                iterations: setup.iterations,
                variance_start: vs,
                variance_end: ve,
                ..PowerSettings::paper()
            };
            let trial = run_trial(model, initial, &settings, t as u64, bar)?;
            let (policy, ret, iteration) = setup.select.pick(&trial);
            let c = criteria(model, Some(policy), STEPS, &options);
            UnitResult {
                trial: Some(t),
                seed: Some(trial.seed),
                ret: Some(ret),
                iteration: Some(iteration),
                criteria: CriteriaRecord::from(&c),
            }
        }
        Unit::VirtualGravity(case) => {
            let target = case.params().ok_or("case without model")?;
            let model = Swm::new(target).map_err(|e| e.to_string())?;
            let vg = VirtualGravity::new(&model, setup.virtual_slope).map_err(|e| e.to_string())?;
            of(&criteria_of(&model, &vg, None, STEPS, &options))
        }
    })
}

/// The result of a unit that is no learning trial: its criteria.
fn of(c: &Criteria) -> UnitResult {
    UnitResult {
        trial: None,
        seed: None,
        ret: None,
        iteration: None,
        criteria: CriteriaRecord::from(c),
    }
}
