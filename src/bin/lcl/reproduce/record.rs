//! The results of `lcl reproduce`'s units as they travel in a part file:
//! Table 1's criteria of one controller (the core's `Criteria`, field for
//! field) and, for a learning trial, its pick; and the checks a part's
//! values pass (finite, in physical ranges, consistent with their place).

use limit_cycle_lab::benchmark::{Criteria, CycleMethod, LimitCycle, Retraction};
use limit_cycle_lab::synthesis::file_error::FileError;
use serde::{Deserialize, Serialize};

use super::retraction_record::RetractionCheck;
use crate::part::{PartError, PartProblem};

/// One unit's result: the criteria, and for a learning trial its pick.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UnitResult {
    /// The trial t (a learning trial only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trial: Option<usize>,
    /// Its seed, t.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    /// The chosen policy's noise-free return.
    #[serde(rename = "return", default, skip_serializing_if = "Option::is_none")]
    pub ret: Option<f64>,
    /// Its iteration.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub iteration: Option<usize>,
    /// Table 1's criteria of the unit's controller.
    pub criteria: CriteriaRecord,
}

/// The criteria of one controller (see the core's `Criteria`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CriteriaRecord {
    pub walks: bool,
    pub energy_bound: Option<f64>,
    pub pf_budget: Option<f64>,
    pub work: Option<f64>,
    pub max_velocity_disturbance: Option<f64>,
    pub limit_cycle: bool,
    pub lc: Option<CycleRecord>,
    pub retries: usize,
}

/// The limit cycle reached (see the core's `LimitCycle`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CycleRecord {
    /// `[θ, φ, θ̇, φ̇]`, rad and rad/s.
    pub fixed_point: [f64; 4],
    pub step_time: f64,
    pub spectral_radius: Option<f64>,
    pub energy_bound: f64,
    pub work: f64,
    pub impact_loss: f64,
    /// "newton" or "iteration".
    pub method: String,
    /// The swing leg at the cycle's heel strike.
    pub retraction: Retraction,
}

impl From<&Criteria> for CriteriaRecord {
    fn from(c: &Criteria) -> Self {
        let Criteria {
            walks,
            energy_bound,
            pf_budget,
            work,
            max_velocity_disturbance,
            limit_cycle,
            lc,
            retries,
        } = *c;
        Self {
            walks,
            energy_bound,
            pf_budget,
            work,
            max_velocity_disturbance,
            limit_cycle,
            lc: lc.as_ref().map(CycleRecord::from),
            retries,
        }
    }
}

impl From<&LimitCycle> for CycleRecord {
    fn from(c: &LimitCycle) -> Self {
        Self {
            fixed_point: c.fixed_point.to_array(),
            step_time: c.step_time,
            spectral_radius: c.spectral_radius,
            energy_bound: c.energy_bound,
            work: c.work,
            impact_loss: c.impact_loss,
            method: match c.method {
                CycleMethod::Newton => "newton",
                CycleMethod::Iteration => "iteration",
            }
            .into(),
            retraction: c.retraction,
        }
    }
}

/// Most energy or work a record may hold, J (the walker's energy is ~10 J).
const MAX_ENERGY: f64 = 1e6;
/// The step limit of a walk, s (the listing's 1.6 s).
const MAX_STEP_TIME: f64 = 1.6;
/// Most retries a record may count (every step of the walks, retried once).
const MAX_RETRIES: usize = 100_000;

/// `Some(x)` in [min, max] (`None` passes).
fn optional(
    field: &str,
    name: &str,
    x: Option<f64>,
    range: [f64; 2],
    unit: &'static str,
) -> Result<(), PartError> {
    x.map_or(Ok(()), |x| {
        FileError::check_range(|| format!("{field}.{name}"), x, range, unit)
    })
}

fn unit_problem(field: &str, why: &str) -> PartError {
    FileError::field(field, PartProblem::Unit(why.into()))
}

impl CriteriaRecord {
    /// Checks the criteria at `field` (`units[i].criteria`).
    pub fn check(&self, field: &str) -> Result<(), PartError> {
        let energy = [-MAX_ENERGY, MAX_ENERGY];
        optional(field, "energy_bound", self.energy_bound, energy, " J")?;
        optional(field, "pf_budget", self.pf_budget, [0.0, MAX_ENERGY], " J")?;
        optional(field, "work", self.work, energy, " J")?;
        // The most negative disturbance that walks, on the grid to −1 (θ̇ ← 0).
        let disturbance = [-1.0, 0.0];
        optional(
            field,
            "max_velocity_disturbance",
            self.max_velocity_disturbance,
            disturbance,
            "",
        )?;
        if self.retries > MAX_RETRIES {
            return Err(unit_problem(
                field,
                &format!("retries is {}, at most {MAX_RETRIES}", self.retries),
            ));
        }
        if self.limit_cycle != self.lc.is_some() {
            return Err(unit_problem(
                field,
                "limit_cycle must say whether lc holds a cycle",
            ));
        }
        if !self.walks && (self.energy_bound.is_some() || self.work.is_some() || self.lc.is_some())
        {
            return Err(unit_problem(
                field,
                "a walker that does not walk has no energy bound, work or cycle",
            ));
        }
        self.lc
            .as_ref()
            .map_or(Ok(()), |lc| lc.check(&format!("{field}.lc")))
    }
}

impl CycleRecord {
    fn check(&self, field: &str) -> Result<(), PartError> {
        let names = ["θ", "φ", "θ̇", "φ̇"];
        for (i, x) in self.fixed_point.iter().enumerate() {
            // Angles within a turn, rates within 100 rad/s.
            let limit = if i < 2 { std::f64::consts::PI } else { 100.0 };
            let unit = if i < 2 { " rad" } else { " rad/s" };
            FileError::check_range(
                || format!("{field}.fixed_point[{i}] ({})", names[i]),
                *x,
                [-limit, limit],
                unit,
            )?;
        }
        FileError::check_range(
            || format!("{field}.step_time"),
            self.step_time,
            [0.0, MAX_STEP_TIME],
            " s",
        )?;
        // A stable cycle: every |λ| below 1.
        optional(
            field,
            "spectral_radius",
            self.spectral_radius,
            [0.0, 1.0],
            "",
        )?;
        let energy = [-MAX_ENERGY, MAX_ENERGY];
        FileError::check_range(
            || format!("{field}.energy_bound"),
            self.energy_bound,
            energy,
            " J",
        )?;
        FileError::check_range(|| format!("{field}.work"), self.work, energy, " J")?;
        FileError::check_range(
            || format!("{field}.impact_loss"),
            self.impact_loss,
            [0.0, MAX_ENERGY],
            " J",
        )?;
        if self.method != "newton" && self.method != "iteration" {
            return Err(unit_problem(
                &format!("{field}.method"),
                "must be \"newton\" or \"iteration\"",
            ));
        }
        self.retraction
            .check(&format!("{field}.retraction"), MAX_STEP_TIME)
    }
}
