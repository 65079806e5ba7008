//! The basin of attraction (thesis Section 4.2, Figure 2): the scanned initial
//! conditions (θ, θ̇) with φ = 2θ, φ̇ = 0, coloured by what the reference walker
//! did in 10 steps. Drawn as the scan progresses.

use egui::{Color32, Ui};
use egui_plot::{PlotPoints, Points};

use crate::app::views::plots::{KeyEntry, Mark, key_row_ui, small_plot};
use crate::app::web::status::record_section;
use crate::synthesis::training::{BasinOutcome, BasinPoint};

const CONVERGED: Color32 = Color32::from_rgb(90, 200, 120);
const WALKED: Color32 = Color32::from_rgb(230, 190, 80);
const FELL: Color32 = Color32::from_rgb(200, 80, 70);

/// The "basin of attraction" section; `points` are the scanned conditions so far.
/// Returns the number of points drawn.
pub fn basin_section_ui(ui: &mut Ui, points: &[BasinPoint], scanning: bool) -> usize {
    let mut drawn = 0;
    let shown = egui::CollapsingHeader::new("basin of attraction").show(ui, |ui| {
        if points.is_empty() {
            ui.label("Press Fit to scan the 1281 initial conditions of Section 4.2.");
            return;
        }
        let series = |o: BasinOutcome| -> Vec<[f64; 2]> {
            points
                .iter()
                .filter(|p| p.outcome == o)
                .map(|p| [p.theta, p.theta_dot])
                .collect()
        };
        let (conv, walked, fell) = (
            series(BasinOutcome::Converged),
            series(BasinOutcome::Walked),
            series(BasinOutcome::Fell),
        );
        let scanned = format!(
            "{} scanned{}:",
            points.len(),
            if scanning { " so far" } else { "" }
        );
        // The counts are the key: the plot has no legend over the dots.
        key_row_ui(
            ui,
            |ui| {
                ui.label(scanned);
            },
            &[
                KeyEntry::new(Mark::Dot, CONVERGED, format!("{} converged", conv.len())),
                KeyEntry::new(Mark::Dot, WALKED, format!("{} walked", walked.len())),
                KeyEntry::new(Mark::Dot, FELL, format!("{} fell", fell.len())),
            ],
        );
        drawn = points.len();
        small_plot("basin", 160.0)
            .x_axis_label("θ₀ (rad)")
            .y_axis_label("θ̇₀ (rad/s)")
            .show(ui, move |plot| {
                let dot = |name: &str, pts: Vec<[f64; 2]>, color: Color32| {
                    Points::new(name.to_owned(), PlotPoints::from(pts))
                        .radius(2.0)
                        .color(color)
                };
                plot.points(dot("fell", fell, FELL));
                plot.points(dot("walked", walked, WALKED));
                plot.points(dot("converged", conv, CONVERGED));
            });
    });
    record_section("basin", &shown);
    shown.header_response.on_hover_text(
        "Which start states the passive walker turns into its limit cycle: the converged runs \
             are the training data of the fit (thesis Section 4.2, Figure 2).",
    );
    drawn
}
