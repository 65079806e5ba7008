//! The rows of `lcl reproduce`: per case and form, the fitted policy and the
//! learned one, measured by the Table 1 criteria.

use limit_cycle_lab::benchmark::thesis_table::{ThesisRow, thesis_row};
use limit_cycle_lab::benchmark::{Criteria, criteria};
use limit_cycle_lab::control::PolicyForm;
use limit_cycle_lab::learn::PowerSettings;
use limit_cycle_lab::model::{Case, Swm};
use limit_cycle_lab::sim::StepOptions;
use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};

use crate::trials::{paper_variances, progress, run_trials};

/// One row of the table: a policy's criteria beside the thesis' values.
pub struct Row {
    pub case: Case,
    pub param: PolicyForm,
    /// "initial" or "learned".
    pub policy: &'static str,
    pub ours: Criteria,
    pub thesis: Option<ThesisRow>,
}

/// The run's size: trials × iterations per learned row.
pub struct Size {
    pub trials: usize,
    pub iterations: usize,
}

/// The twelve rows: per case and form, the fitted policy and the learned one.
pub fn rows(size: &Size, quiet: bool) -> Result<Vec<Row>, String> {
    let data = TrainingData::generate().map_err(|e| e.to_string())?;
    let options = StepOptions::default();
    let bar = progress(
        (Case::THESIS.len() * 2 * size.trials * size.iterations) as u64,
        quiet,
        "Table 1",
    );
    let mut rows = Vec::new();
    for case in Case::THESIS {
        let target = case.params().ok_or("case without model")?;
        let model = Swm::new(target).map_err(|e| e.to_string())?;
        for param in [PolicyForm::Unconstrained, PolicyForm::Pf] {
            let initial = fit_policy(&data, &target, param, &FitSettings::default())
                .map_err(|e| e.to_string())?
                .policy;
            let (vs, ve) = paper_variances(case, param);
            let settings = PowerSettings {
                iterations: size.iterations,
                variance_start: vs,
                variance_end: ve,
                ..PowerSettings::default()
            };
            let runs = run_trials(&model, &initial, &settings, 0, size.trials, &bar)?;
            let best = runs
                .iter()
                .max_by(|x, y| x.best_return.total_cmp(&y.best_return))
                .ok_or("no trial")?;
            for (policy, p) in [("initial", &initial), ("learned", &best.best_policy)] {
                rows.push(Row {
                    case,
                    param,
                    policy,
                    ours: criteria(&model, Some(p), 10, &options),
                    thesis: thesis_row(case, param, policy == "learned"),
                });
            }
        }
    }
    bar.finish_and_clear();
    Ok(rows)
}
