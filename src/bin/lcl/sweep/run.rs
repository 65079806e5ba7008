//! `lcl sweep` as a sharded command: its settings and unit results in a
//! part file, checked against the sweep's own flag limits.

use limit_cycle_lab::synthesis::file_error::FileError;
use serde::{Deserialize, Serialize};

use super::point::{TrialResult, points};
use crate::limits::{MAX_ITERATIONS, MAX_TRIALS};
use crate::part::{PartError, PartProblem, Sharded};

/// The sweep's settings.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepConfig {
    /// Trials per point (`--trials`).
    pub trials: usize,
    /// Iterations per trial (`--iterations`).
    pub iterations: usize,
}

/// Most work per step a unit may report, J (the walker's energy is ~10 J).
const MAX_WORK: f64 = 1e6;

/// The sharded sweep.
pub struct SweepRun;

/// Units of a sweep: points × trials (unit p·T + t is trial t of point p).
pub fn total(config: &SweepConfig) -> usize {
    points().len() * config.trials
}

impl Sharded for SweepRun {
    const COMMAND: &'static str = "sweep";
    type Config = SweepConfig;
    type Unit = TrialResult;

    fn total_units(c: &SweepConfig) -> Result<usize, PartError> {
        let setting = |why: String| FileError::field("config", PartProblem::Setting(why));
        if !(1..=MAX_TRIALS).contains(&c.trials) {
            return Err(setting(format!(
                "trials is {}, --trials takes 1 to {MAX_TRIALS}",
                c.trials
            )));
        }
        if c.iterations > MAX_ITERATIONS {
            let why = format!(
                "iterations is {}, --iterations takes 0 to {MAX_ITERATIONS}",
                c.iterations
            );
            return Err(setting(why));
        }
        Ok(total(c))
    }

    fn check_unit(
        c: &SweepConfig,
        u: usize,
        r: &TrialResult,
        field: &str,
    ) -> Result<(), PartError> {
        let max_return = points().get(u / c.trials).map_or(0.0, |p| p.max_return());
        for (name, value) in [
            ("initial_return", r.initial_return),
            ("final_return", r.final_return),
            ("best_return", r.best_return),
            ("best_updated_return", r.best_updated_return),
        ] {
            FileError::check_range(|| format!("{field}.{name}"), value, [0.0, max_return], "")?;
        }
        let work = r.work_per_step;
        FileError::check_range(
            || format!("{field}.work_per_step"),
            work,
            [-MAX_WORK, MAX_WORK],
            " J",
        )?;
        if r.best_return
            < r.initial_return
                .max(r.best_updated_return)
                .max(r.final_return)
        {
            let why =
                "best_return is below initial_return or best_updated_return, which it includes";
            return Err(FileError::field(field, PartProblem::Unit(why.into())));
        }
        Ok(())
    }
}
