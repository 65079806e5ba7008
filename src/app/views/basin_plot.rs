//! The basin of attraction (thesis Section 4.2, Figure 2): the scanned start
//! states (θ₀, θ̇₀) with φ = 2θ₀, φ̇ = 0, coloured by what the reference walker
//! did in 10 steps, drawn as the scan fills in. A click asks to start the
//! walker from the clicked state.

use egui::{Color32, Ui};
use egui_plot::{MarkerShape, PlotPoints, Points};

use super::plots::{KeyEntry, Mark, key_row_ui, small_plot};
use crate::app::record::UiOut;
use crate::model::State;
use crate::synthesis::training::{BasinOutcome, BasinPoint};

const CONVERGED: Color32 = Color32::from_rgb(90, 200, 120);
const WALKED: Color32 = Color32::from_rgb(230, 190, 80);
const FELL: Color32 = Color32::from_rgb(200, 80, 70);
const START: Color32 = Color32::from_rgb(120, 180, 255);

/// The basin map of `points` in `height` px, with the walker's start marked;
/// returns the points drawn and the start the user clicked, if any.
pub fn basin_plot_ui(
    ui: &mut Ui,
    points: &[BasinPoint],
    start: State,
    height: f32,
    out: &mut UiOut,
) -> (usize, Option<State>) {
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
    // The counts are the key: the plot has no legend over the dots.
    let (key, _) = key_row_ui(
        ui,
        |ui| {
            ui.label("basin (θ₀, dθ₀/dt)").on_hover_text(
                "Start states with φ = 2θ₀, dφ/dt = 0, a 2-D slice of the 4-D state space: green \
                 are within 0.001 rad and 0.01 rad/s of the limit cycle after 10 steps, yellow \
                 still walk but have not converged within 10 steps, red fall (thesis Section 4.2, \
                 Figure 2). Click a cell to start the walker from its scanned state.",
            );
        },
        &[
            KeyEntry::new(Mark::Dot, CONVERGED, format!("{} converge", conv.len())),
            KeyEntry::new(Mark::Dot, WALKED, format!("{} walk", walked.len())),
            KeyEntry::new(Mark::Dot, FELL, format!("{} fall", fell.len())),
        ],
    );
    let drawn = points.len() + 1;
    let shown = small_plot("basin", height - key)
        .x_axis_label("θ₀ (rad)")
        .y_axis_label("dθ₀/dt (rad/s)")
        .include_x(0.1)
        .include_x(0.2)
        .include_y(-0.68)
        .include_y(-0.38)
        .show(ui, move |plot| {
            let dot = |name: &str, pts: Vec<[f64; 2]>, color: Color32| {
                Points::new(name.to_owned(), PlotPoints::from(pts))
                    .radius(2.0)
                    .color(color)
            };
            plot.points(dot("fall", fell, FELL));
            plot.points(dot("walk", walked, WALKED));
            plot.points(dot("converge", conv, CONVERGED));
            plot.points(
                Points::new(
                    "start",
                    PlotPoints::from(vec![[start.theta, start.theta_dot]]),
                )
                .shape(MarkerShape::Circle)
                .filled(false)
                .radius(6.0)
                .color(START),
            );
            plot.pointer_coordinate()
        });
    out.rec.plot("basin_plot", &shown.transform);
    let clicked = shown
        .inner
        .filter(|_| shown.response.clicked())
        .map(|p| State::on_section(p.x, p.y, 0.0));
    (drawn, clicked)
}
