//! The "basin of attraction" section (thesis Section 4.2, Figure 2): the
//! basin map as the scan fills it in; a click starts the walker there.

use egui::Ui;

use crate::app::record::UiOut;
use crate::app::state::Action;
use crate::app::views::basin_plot_ui;
use crate::model::State;
use crate::synthesis::training::BasinPoint;

/// The section; `points` are the scanned conditions so far, `start` the walker's start.
pub fn basin_section_ui(ui: &mut Ui, points: &[BasinPoint], start: State, out: &mut UiOut) {
    let shown = egui::CollapsingHeader::new("basin of attraction").show(ui, |ui| {
        if points.is_empty() {
            if ui.button("scan the basin").on_hover_text("Walks 1281 start states of Section 4.2 for 10 steps each (also done by the first fit).").clicked() {
                out.send(Action::ScanBasin);
            }
            return;
        }
        let (_, clicked) = basin_plot_ui(ui, points, start, 190.0, out);
        if let Some(x) = clicked {
            out.send(Action::StartFromBasin(x));
        }
    });
    out.rec.section("basin", &shown);
    shown.header_response.on_hover_text(
        "Which start states the passive walker turns into its limit cycle: the converged runs \
         are the training data of the fit (thesis Section 4.2, Figure 2).",
    );
}
