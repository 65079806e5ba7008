//! The basin of attraction (thesis Section 4.2, Figure 2): the scanned start
//! states (θ₀, θ̇₀) with φ = 2θ₀, φ̇ = 0, coloured by what the reference walker
//! did in 10 steps, drawn as the scan fills in. A click asks to start the
//! walker from the clicked state.

use egui::Ui;
use egui_plot::{PlotPoints, Points};

use super::plots::{KeyEntry, key_row_ui, small_plot};
use super::theme;
use crate::app::palette::{Pattern, Swatch, basin};
use crate::app::record::UiOut;
use crate::model::State;
use crate::synthesis::training::{BasinOutcome, BasinPoint};

/// `s`'s points in `ui`'s theme, with its marker (colour is not the only cue).
fn marked<'a>(ui: &Ui, name: &str, pts: Vec<[f64; 2]>, s: &Swatch, radius: f32) -> Points<'a> {
    let points = Points::new(name.to_owned(), PlotPoints::from(pts))
        .radius(radius)
        .color(theme::color(ui, s));
    match s.pattern {
        Pattern::Marker(m) => {
            let (shape, filled) = theme::marker_shape(m);
            points.shape(shape).filled(filled)
        }
        _ => points,
    }
}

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
                "Start states with φ = 2θ₀, dφ/dt = 0, a 2-D slice of the 4-D state space: blue \
                 dots are within 0.001 rad and 0.01 rad/s of the limit cycle after 10 steps, \
                 yellow squares still walk but have not converged within 10 steps, orange crosses \
                 fall (thesis Section 4.2, Figure 2); the ring is the walker's start. Click a cell \
                 to start the walker from its scanned state.",
            );
        },
        &[
            KeyEntry::of(ui, &basin::CONVERGED, format!("{} converge", conv.len())),
            KeyEntry::of(ui, &basin::WALKED, format!("{} walk", walked.len())),
            KeyEntry::of(ui, &basin::FELL, format!("{} fall", fell.len())),
            KeyEntry::of(ui, &basin::START, "start"),
        ],
    );
    let drawn = points.len() + 1;
    let fell = marked(ui, "fall", fell, &basin::FELL, 2.5);
    let walked = marked(ui, "walk", walked, &basin::WALKED, 2.0);
    let conv = marked(ui, "converge", conv, &basin::CONVERGED, 2.0);
    let start = marked(
        ui,
        "start",
        vec![[start.theta, start.theta_dot]],
        &basin::START,
        6.0,
    );
    let shown = small_plot("basin", height - key)
        .x_axis_label("θ₀ (rad)")
        .y_axis_label("dθ₀/dt (rad/s)")
        .include_x(0.1)
        .include_x(0.2)
        .include_y(-0.68)
        .include_y(-0.38)
        .show(ui, move |plot| {
            plot.points(fell);
            plot.points(walked);
            plot.points(conv);
            plot.points(start);
            plot.pointer_coordinate()
        });
    out.rec.plot("basin_plot", &shown.transform);
    let clicked = shown
        .inner
        .filter(|_| shown.response.clicked())
        .map(|p| State::on_section(p.x, p.y, 0.0));
    (drawn, clicked)
}
