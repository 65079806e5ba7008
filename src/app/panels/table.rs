//! The "Table 1" section: our measurements of the walker's policies beside
//! the thesis' Table 1 (Section 6.4).

use egui::Ui;

use crate::app::state::{Action, TableRows};
use crate::app::web::status::record_section;
use crate::benchmark::thesis_table::{cell, thesis_row};

/// The "Table 1" section; `has_policy` whether the walker has one to measure.
pub fn table_section_ui(
    ui: &mut Ui,
    table: &TableRows,
    has_policy: bool,
    actions: &mut Vec<Action>,
) {
    let shown = egui::CollapsingHeader::new("Table 1")
        .show(ui, |ui| {
            let measure = ui
                .add_enabled(has_policy, egui::Button::new("measure walker's policy"))
                .on_disabled_hover_text("The walker is passive: fit or import a policy first.")
                .on_hover_text(
                    "Energy bound (max E over step 1), PF budget, actuator work and the max velocity \
                     disturbance of the current policy, beside the thesis' Table 1 (Section 6.4).",
                );
            if measure.clicked() {
                actions.push(Action::MeasureTable);
            }
            if let Some(n) = &table.note {
                ui.label(n);
            }
            if table.rows.is_empty() {
                ui.label("Fit (and learn), then measure: each row shows ours (thesis).");
                return;
            }
            // One row per measured policy, ours (thesis), in two short lines to fit the panel.
            for ((case_s, param_s, policy_s), (case, param, learned, c)) in &table.rows {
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
            ui.small("Work is the physical ∫τ·dq/dt dt over step 1; the thesis' column is ≈ 120× larger (see RESULTS.md).");
        });
    record_section("table", &shown);
    shown.header_response.on_hover_text(
        "The thesis' benchmarking criteria for the policies you fit and learn, beside its Table 1.",
    );
}
