//! The thesis' Table 1 as printed (Feirstein 2016, Section 6.4), for showing
//! beside our measurements. "×" cells (no limit cycle) have `walks = false`.

use crate::control::PolicyForm;

use crate::model::Case;

/// One Table 1 entry as printed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThesisRow {
    /// Whether the thesis reports a limit cycle.
    pub walks: bool,
    /// Energy bound, J.
    pub energy_bound: Option<f64>,
    /// Work, J (not the physical work per step; see RESULTS.md).
    pub work: Option<f64>,
    /// Max velocity disturbance (a fraction of θ̇, labelled m/s in the thesis).
    pub max_velocity_disturbance: Option<f64>,
}

/// Table 1's entry for a case, form and policy; `None` where the thesis has no row.
pub fn thesis_row(case: Case, param: PolicyForm, learned: bool) -> Option<ThesisRow> {
    use Case::*;
    use PolicyForm::*;
    let row = |e, w, d| {
        Some(ThesisRow {
            walks: true,
            energy_bound: Some(e),
            work: Some(w),
            max_velocity_disturbance: Some(d),
        })
    };
    match (case, param, learned) {
        (Reference, _, true) => None,
        (Reference, Unconstrained, false) => row(10.0107, 0.0, -0.05),
        (Reference, Pf, false) => row(10.0107, 5e-14, -0.05),
        (SlopeModified, Unconstrained, false) => row(10.0169, 1.5074, -0.05),
        (SlopeModified, Unconstrained, true) => row(10.0258, 1.4877, -0.03),
        // The extracted table prints 10.0169 and 10.0108 for this cell; we use the first.
        (SlopeModified, Pf, false) => row(10.0169, 1.4948, -0.06),
        (SlopeModified, Pf, true) => row(10.0185, 1.3321, 0.0),
        (MassModified, _, false) => Some(ThesisRow {
            walks: false,
            energy_bound: None,
            work: None,
            max_velocity_disturbance: None,
        }),
        (MassModified, Unconstrained, true) => row(10.2146, 1.3110, -0.05),
        (MassModified, Pf, true) => row(10.0618, 1.4811, -0.02),
        (Custom, _, _) => None,
    }
}

/// A table cell: "–" for none, tiny non-zero values in scientific notation.
pub fn cell(v: Option<f64>, digits: usize) -> String {
    v.map_or("–".into(), |x| {
        if x != 0.0 && x.abs() < 1e-3 {
            format!("{x:.1e}")
        } else {
            format!("{x:.digits$}")
        }
    })
}
