//! The "Table 1" section: our measurements of the walker's policies beside
//! the thesis' Table 1 (Section 6.4).

use egui::Ui;

use crate::app::record::UiOut;
use crate::app::state::{Action, Measured, RowKey, TableRows};
use crate::benchmark::Criteria;
use crate::benchmark::thesis_table::{cell, thesis_row};
use crate::model::Case;

/// The "Table 1" section; `has_controller` whether the walker has a
/// controller to measure (a policy or virtual gravity).
pub fn table_section_ui(ui: &mut Ui, table: &TableRows, has_controller: bool, out: &mut UiOut) {
    let shown = egui::CollapsingHeader::new("Table 1").show(ui, |ui| {
        let measure = ui
            .add_enabled(
                has_controller,
                egui::Button::new("measure walker's controller"),
            )
            .on_disabled_hover_text(
                "The walker is passive: fit or import a policy, or use virtual gravity, first.",
            )
            .on_hover_text(
                "Whether it reaches a limit cycle, the energy bound and work of one step on \
                     that cycle, and from x0 the energy bound, work, PF budget and the largest \
                     velocity disturbance it survives, beside the thesis' Table 1 (Section 6.4).",
            );
        if measure.clicked() {
            out.send(Action::MeasureTable);
        }
        if let Some(n) = &table.note {
            ui.label(n);
        }
        if table.rows.is_empty() {
            ui.label(
                "Fit (and learn) a policy, or use virtual gravity, then measure: each row \
                     shows ours (thesis).",
            );
            return;
        }
        // One row per measured controller, ours (thesis), in short lines to fit the panel.
        for ((case_s, form_s, origin_s), (case, measured, c)) in &table.rows {
            row_ui(ui, (case_s, form_s, origin_s), *case, *measured, c);
        }
        ui.small(
            "\"Limit cycle\" is Table 1's \"walks\": a stable period-one gait is reached \
                 (|λ|max, the stride map's largest eigenvalue, below 1). Work is the physical \
                 ∫τ·dq/dt dt over one step; on a flat-ground cycle it equals the heel strike's \
                 loss. The thesis' work column is ≈ 120× larger (see RESULTS.md). Max dist. is \
                 the largest push on dθ/dt it survives.",
        );
    });
    out.rec.section("table", &shown);
    shown.header_response.on_hover_text(
        "The thesis' benchmarking criteria for the policies you fit and learn, and for virtual \
         gravity, beside its Table 1.",
    );
}

/// One measured row: ours, with the thesis' value in brackets.
fn row_ui(
    ui: &mut Ui,
    (case_s, form_s, origin_s): RowKey,
    case: Case,
    measured: Measured,
    c: &Criteria,
) {
    let (th, controller) = match measured {
        Measured::Policy { form, learned } => (
            thesis_row(case, form, learned),
            format!("{form_s} {origin_s}"),
        ),
        Measured::VirtualGravity { slope_rad } => {
            (None, format!("virtual gravity γ_v = {slope_rad} rad"))
        }
    };
    let t = |v: Option<Option<f64>>, d| v.map_or("–".to_string(), |x| cell(x, d));
    let yes = |b: bool| if b { "yes" } else { "no" };
    ui.strong(format!(
        "{case_s} {controller}: limit cycle {} ({}) · walks 10 steps {}",
        yes(c.limit_cycle),
        th.map_or("–", |r| yes(r.walks)),
        yes(c.walks),
    ));
    match &c.lc {
        Some(lc) => ui.label(format!(
            "on the cycle: E bound {} J · work {} J · heel-strike loss {} J · |λ|max {}",
            cell(Some(lc.energy_bound), 4),
            cell(Some(lc.work), 4),
            cell(Some(lc.impact_loss), 4),
            cell(lc.spectral_radius, 3),
        )),
        None => ui.label("on the cycle: no stable period-one cycle reached"),
    };
    ui.label(format!(
        "from x0: E bound {} ({}) J · work {} ({}) J · max dist. {} ({}) · PF budget {} J",
        cell(c.energy_bound, 4),
        t(th.map(|r| r.energy_bound), 4),
        cell(c.work, 4),
        t(th.map(|r| r.work), 4),
        cell(c.max_velocity_disturbance, 2),
        t(th.map(|r| r.max_velocity_disturbance), 2),
        cell(c.pf_budget, 4)
    ));
}
