//! Lesson 3's convergence plot: log₁₀ |x_k − x*| against the stride k for
//! the walker's heel strikes since its last reset or push (the data of
//! [`crate::app::lessons::convergence`]), with a reference line of slope
//! log₁₀ |λ|max through the points' mean: near a stable fixed point the
//! distance falls on average by |λ|max per stride, with a wobble where the
//! eigenvalues are complex (Garcia et al. 1998; thesis Section 5.3).

use egui::{RichText, TextStyle, Ui};
use egui_plot::{Line, PlotPoints, Points};

use super::plot_key::KeyEntry;
use super::plots::key_row_ui;
use super::teaching_plot::teaching_plot;
use super::theme;
use crate::app::jobs::Cycle;
use crate::app::lessons::convergence::{convergence_points, mean_factor};
use crate::app::palette_lessons::convergence::{DISTANCE, SLOPE};
use crate::app::walker::WalkerSim;
use crate::model::State;

/// The plot's hover text.
const HELP: &str = "Each point is one heel strike since the walker's last reset or push: the \
    base-10 logarithm of its distance |x_k − x*| from the fixed point, in rad, on the three numbers \
    the stride map acts on: θ, and dθ/dt and dφ/dt each times √(L/g) = 0.316 s. Near a stable fixed point the distance falls on average by |λ|max per stride, so \
    the points follow the dashed line of slope log₁₀ |λ|max; with complex eigenvalues they wobble \
    about it, and a single stride can move away (thesis Section 5.3).";

/// What the convergence plot shows.
#[derive(Clone, Copy, Debug)]
pub struct ConvergenceInputs<'a> {
    /// The walker, with its heel strikes since the last reset.
    pub sim: &'a WalkerSim,
    /// The period-one cycle of its model, if known.
    pub cycle: Option<&'a Cycle>,
    /// Height of the plot with its key and fact line, px.
    pub height: f32,
}

/// The heel strikes since the last reset or push and the stride index of the first.
fn since_push(sim: &WalkerSim) -> (&[State], usize) {
    let (xs, first) = (sim.heel_strikes(), sim.first_heel_strike_index());
    match sim.last_push_stride() {
        Some(k) if k >= first && k - first < xs.len() => (&xs[k - first..], k),
        _ => (xs, first),
    }
}

/// The line of slope log₁₀ ρ through the mean of `points`, over their strides.
fn reference_line(points: &[[f64; 2]], rho: f64) -> Option<Vec<[f64; 2]>> {
    let (first, last) = (points.first()?, points.last()?);
    if points.len() < 2 || !(rho.is_finite() && rho > 0.0) {
        return None;
    }
    let n = points.len() as f64;
    let (mk, my) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), p| (a + p[0] / n, b + p[1] / n));
    let slope = rho.log10();
    let at = |k: f64| [k, my + slope * (k - mk)];
    Some(vec![at(first[0]), at(last[0])])
}

/// One line under the plot: the measured factor per stride against |λ|max.
fn facts(points: &[[f64; 2]], cycle: Option<&Cycle>) -> String {
    let Some(c) = cycle else {
        return "finding the fixed point x*…".to_owned();
    };
    let rho = c.fixed_point.spectral_radius;
    match mean_factor(points) {
        Some(f) => format!(
            "mean factor per stride {f:.2} over {} strides · |λ|max = {rho:.2}",
            points.len()
        ),
        None => format!("|λ|max = {rho:.2} · take a few strides (step) to see the points"),
    }
}

/// The convergence plot with its key and fact line; returns the points drawn.
pub fn convergence_plot_ui(ui: &mut Ui, input: ConvergenceInputs<'_>) -> usize {
    let (xs, first) = since_push(input.sim);
    let points = input.cycle.map_or_else(Vec::new, |c| {
        convergence_points(xs, first, c.fixed_point.state)
    });
    let rho = input.cycle.map(|c| c.fixed_point.spectral_radius);
    let line = rho.and_then(|r| reference_line(&points, r));
    let slope_name = rho.map_or("slope log₁₀ |λ|max".to_owned(), |r| {
        format!("slope log₁₀ {r:.2}")
    });
    let key = [
        KeyEntry::of(ui, &DISTANCE, "one heel strike"),
        KeyEntry::of(ui, &SLOPE, slope_name),
    ];
    let (extra, _) = key_row_ui(
        ui,
        |ui| {
            ui.label("convergence log₁₀ |x_k − x*|").on_hover_text(HELP);
        },
        &key,
    );
    let fact = ui.text_style_height(&TextStyle::Small) + ui.spacing().item_spacing.y;
    let drawn = points.len();
    let text = facts(&points, input.cycle);
    let (dot, dash) = (theme::color(ui, &DISTANCE), theme::color(ui, &SLOPE));
    let (shape, filled) = theme::swatch_marker(&DISTANCE);
    teaching_plot(
        "convergence",
        input.height - extra - fact,
        "stride k",
        "log₁₀ |x_k − x*|",
    )
    .include_x(first as f64)
    .include_x(first as f64 + 5.0)
    .show(ui, move |plot| {
        if let Some(l) = line {
            plot.line(
                Line::new("slope log₁₀ |λ|max", PlotPoints::from(l))
                    .color(dash)
                    .style(theme::swatch_line_style(&SLOPE))
                    .width(1.5),
            );
        }
        plot.points(
            Points::new("heel strikes", PlotPoints::from(points))
                .shape(shape)
                .filled(filled)
                .radius(3.0)
                .color(dot),
        );
    });
    ui.add(egui::Label::new(RichText::new(text).small()).truncate())
        .on_hover_text(HELP);
    drawn
}
