//! Table 1 in the page: the criteria measured so far for the walker's
//! policies, one row per case, form and origin, shown beside the thesis'
//! (Section 6.4).

use std::collections::BTreeMap;

use crate::benchmark::{Criteria, criteria};
use crate::control::{Policy, PolicyForm};
use crate::model::{Case, Swm};
use crate::sim::StepOptions;

/// (case, form, "initial" | "learned"): the key, sorted as Table 1 is.
pub type RowKey = (&'static str, &'static str, &'static str);

/// A measured row: case, form, learned, and our criteria.
pub type Row = (Case, PolicyForm, bool, Criteria);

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
        if case == Case::Custom {
            self.note =
                Some("Table 1 has rows for the three thesis cases only: pick a preset.".into());
            return;
        }
        let c = criteria(model, Some(policy), 10, &StepOptions::default());
        let origin = if learned { "learned" } else { "initial" };
        let key = (case.as_str(), policy.form().as_str(), origin);
        self.rows.insert(key, (case, policy.form(), learned, c));
        self.note = None;
    }
}
