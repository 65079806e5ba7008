//! Table 1 in the page: the criteria measured so far for the walker's
//! controllers, one row per case, form and origin (and virtual gravity, the
//! listing's comparison controller), shown beside the thesis' (Section 6.4).

use std::collections::BTreeMap;

use crate::benchmark::{Criteria, criteria, criteria_of};
use crate::control::{Policy, PolicyForm, VirtualGravity};
use crate::model::{Case, Swm};
use crate::sim::StepOptions;

/// (case, form or "virtual-gravity", "initial" | "learned" | "baseline"):
/// the key, sorted as Table 1 is (one virtual-gravity row per case: the
/// last γ_v measured).
pub type RowKey = (&'static str, &'static str, &'static str);

/// The controller a row measured.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Measured {
    /// A policy of `form`: learned, or the initial fit or import.
    Policy {
        /// Its form.
        form: PolicyForm,
        /// It came from learning.
        learned: bool,
    },
    /// Virtual gravity of slope `slope_rad` (rad).
    VirtualGravity {
        /// The virtual slope γ_v, rad.
        slope_rad: f64,
    },
}

/// A measured row: case, controller and our criteria.
pub type Row = (Case, Measured, Criteria);

/// Steps walked from x0 ("walks 10 steps").
const STEPS: usize = 10;

/// The measured rows.
#[derive(Debug, Default)]
pub struct TableRows {
    /// Rows by key.
    pub rows: BTreeMap<RowKey, Row>,
    /// Why the last measurement was not made, if it was not.
    pub note: Option<String>,
}

impl TableRows {
    /// Measures `policy` on `model` (case `case`; `learned` if it came from
    /// learning) and keeps the row.
    pub fn measure(&mut self, model: &Swm, case: Case, policy: &Policy, learned: bool) {
        if !self.thesis_case(case) {
            return;
        }
        let c = criteria(
            model,
            Some(policy),
            STEPS,
            &StepOptions::thesis_with_retry(),
        );
        let origin = if learned { "learned" } else { "initial" };
        let key = (case.as_str(), policy.form().as_str(), origin);
        let form = policy.form();
        self.rows
            .insert(key, (case, Measured::Policy { form, learned }, c));
    }

    /// Measures virtual gravity `vg` on `model` (case `case`) and keeps the row.
    pub fn measure_virtual_gravity(&mut self, model: &Swm, case: Case, vg: &VirtualGravity) {
        if !self.thesis_case(case) {
            return;
        }
        let c = criteria_of(model, vg, None, STEPS, &StepOptions::thesis_with_retry());
        let key = (case.as_str(), "virtual-gravity", "baseline");
        let slope_rad = vg.virtual_slope();
        self.rows
            .insert(key, (case, Measured::VirtualGravity { slope_rad }, c));
    }

    /// True for the thesis' three cases; otherwise a note says why not.
    fn thesis_case(&mut self, case: Case) -> bool {
        self.note = (case == Case::Custom)
            .then(|| "Table 1 has rows for the three thesis cases only: pick a preset.".to_owned());
        self.note.is_none()
    }
}
