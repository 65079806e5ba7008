//! Table 1 in the page: our measurements beside the thesis' (Section 6.4),
//! filled in as the user measures the walker's policy for each case and form.

use std::collections::BTreeMap;

use egui::Ui;

use crate::benchmark::thesis_table::{cell, thesis_row};
use crate::benchmark::{Criteria, criteria};
use crate::control::{Policy, PolicyForm};
use crate::model::{Case, Swm};
use crate::sim::StepOptions;

/// (case, form, "initial" | "learned"): the key, sorted as Table 1 is.
type RowKey = (&'static str, &'static str, &'static str);

/// A measured row: case, form, learned, and our criteria.
type Row = (Case, PolicyForm, bool, Criteria);

/// Measured rows.
#[derive(Default)]
pub struct TablePanel {
    rows: BTreeMap<RowKey, Row>,
    note: Option<String>,
}

/// The "Table 1" section. `policy` is the walker's, `learned` whether it came from learning.
pub fn table_panel_ui(
    ui: &mut Ui,
    panel: &mut TablePanel,
    model: &Swm,
    case: Case,
    policy: Option<&Policy>,
    learned: bool,
) {
    let shown = egui::CollapsingHeader::new("Table 1")
        .show(ui, |ui| {
            let measure = ui
                .add_enabled(policy.is_some(), egui::Button::new("measure walker's policy"))
                .on_disabled_hover_text("The walker is passive: fit or import a policy first.")
                .on_hover_text(
                    "Energy bound (max E over step 1), PF budget, actuator work and the max velocity \
                     disturbance of the current policy, beside the thesis' Table 1 (Section 6.4).",
                );
            if measure.clicked()
                && let Some(p) = policy
            {
                if case == Case::Custom {
                    panel.note = Some("Table 1 has rows for the three thesis cases only: pick a preset.".into());
                } else {
                    let c = criteria(model, Some(p), 10, &StepOptions::default());
                    let key = (case.as_str(), p.form().as_str(), if learned { "learned" } else { "initial" });
                    panel.rows.insert(key, (case, p.form(), learned, c));
                    panel.note = None;
                }
            }
            if let Some(n) = &panel.note {
                ui.label(n);
            }
            if panel.rows.is_empty() {
                ui.label("Fit (and learn), then measure: each row shows ours (thesis).");
                return;
            }
            // One row per measured policy, ours (thesis), in two short lines to fit the panel.
            for ((case_s, param_s, policy_s), (case, param, learned, c)) in &panel.rows {
                let th = thesis_row(*case, *param, *learned);
                let t = |v: Option<Option<f64>>, d| v.map_or("–".to_string(), |x| cell(x, d));
                ui.strong(format!(
                    "{case_s} {param_s} {policy_s}: walks {} ({})",
                    if c.walks { "yes" } else { "no" },
                    th.map_or("–", |r| if r.walks { "yes" } else { "no" })
                ));
                ui.label(format!(
                    "E bound {} ({}) J · work {} ({}) J · max dist. {} ({}) · PF budget {} J",
                    cell(c.energy_bound, 4),
                    t(th.map(|r| r.energy_bound), 4),
                    cell(c.work, 4),
                    t(th.map(|r| r.work), 4),
                    cell(c.max_velocity_disturbance, 2),
                    t(th.map(|r| r.max_velocity_disturbance), 2),
                    cell(c.pf_budget, 4)
                ));
            }
            ui.small("Work is the physical ∫τ·q̇ dt over step 1; the thesis' column is ≈ 120× larger (see RESULTS.md).");
        });
    super::status::record_section("table", &shown);
    shown.header_response.on_hover_text(
        "The thesis' benchmarking criteria for the policies you fit and learn, beside its Table 1.",
    );
}
