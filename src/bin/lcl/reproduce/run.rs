//! `lcl reproduce` as a sharded command: its settings and unit results in a
//! part file, checked against reproduce's own flags and its unit layout.

use limit_cycle_lab::control::virtual_gravity::VIRTUAL_SLOPE;
use limit_cycle_lab::synthesis::file_error::FileError;
use serde::{Deserialize, Serialize};

use super::record::UnitResult;
use super::units::{Unit, layout};
use crate::part::{PartError, PartProblem, Sharded};
use crate::trials::Select;

/// Reproduce's settings (`--quick` gives 2 × 5, else 10 × 30).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReproduceConfig {
    pub quick: bool,
    pub trials: usize,
    pub iterations: usize,
    pub select: Select,
    /// γ_v of the virtual-gravity rows, rad.
    pub virtual_gravity: f64,
    /// λ_p, λ_e of the fit, if weighed.
    pub sample_weights: Option<[f64; 2]>,
}

impl ReproduceConfig {
    /// (trials, iterations) of a quick or a full run.
    pub fn size(quick: bool) -> (usize, usize) {
        if quick { (2, 5) } else { (10, 30) }
    }
}

/// The most a return can be: R_step = 1 for each of the 10 steps of an episode.
const MAX_RETURN: f64 = 10.0;

/// The sharded reproduce.
pub struct ReproduceRun;

fn setting(why: String) -> PartError {
    FileError::field("config", PartProblem::Setting(why))
}

impl Sharded for ReproduceRun {
    const COMMAND: &'static str = "reproduce";
    type Config = ReproduceConfig;
    type Unit = UnitResult;

    fn total_units(c: &ReproduceConfig) -> Result<usize, PartError> {
        let (trials, iterations) = ReproduceConfig::size(c.quick);
        if (c.trials, c.iterations) != (trials, iterations) {
            return Err(setting(format!(
                "trials × iterations is {} × {}, but quick = {} runs {trials} × {iterations}",
                c.trials, c.iterations, c.quick
            )));
        }
        VIRTUAL_SLOPE
            .check(c.virtual_gravity)
            .map_err(|e| setting(format!("virtual_gravity: {e}")))?;
        if let Some(w) = c.sample_weights
            && !w.iter().all(|x| x.is_finite() && *x > 0.0)
        {
            return Err(setting(
                "sample_weights must be two finite positive numbers".into(),
            ));
        }
        Ok(layout(trials).len())
    }

    fn check_unit(
        c: &ReproduceConfig,
        u: usize,
        r: &UnitResult,
        field: &str,
    ) -> Result<(), PartError> {
        let problem = |why: String| FileError::field(field, PartProblem::Unit(why));
        let picked = (r.trial, r.seed, r.ret, r.iteration);
        match layout(c.trials).get(u) {
            Some(Unit::Trial(.., t)) => {
                let (Some(trial), Some(seed), Some(ret), Some(iteration)) = picked else {
                    return Err(problem(format!(
                        "unit {u} is a learning trial: trial, seed, return and iteration are needed"
                    )));
                };
                if trial != *t || seed != *t as u64 {
                    return Err(problem(format!(
                        "unit {u} is trial {t} with seed {t}, not trial {trial} with seed {seed}"
                    )));
                }
                FileError::check_range(|| format!("{field}.return"), ret, [0.0, MAX_RETURN], "")?;
                if iteration > c.iterations {
                    return Err(problem(format!(
                        "iteration {iteration} is past the run's {}",
                        c.iterations
                    )));
                }
            }
            _ if picked != (None, None, None, None) => {
                return Err(problem(format!(
                    "unit {u} is not a learning trial: no trial, seed, return or iteration"
                )));
            }
            _ => {}
        }
        r.criteria.check(&format!("{field}.criteria"))
    }
}
