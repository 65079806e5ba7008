//! Lesson 3's eigenvalue plot: the eigenvalues of the stride map's Jacobian
//! at the fixed point x* (from the page's cycle, as `lcl gait` finds them)
//! in the complex plane, each labelled with |λ|, against the unit circle,
//! on equal scales: the gait is stable when every one lies inside
//! (Garcia et al. 1998; thesis Section 5.3).

use egui::{Align2, RichText, TextStyle, Ui};
use egui_plot::{Line, PlotPoint, PlotPoints, Points, Text};

use super::plot_key::KeyEntry;
use super::plots::key_row_ui;
use super::teaching_plot::teaching_plot;
use super::theme;
use crate::app::jobs::Cycle;
use crate::app::palette_lessons::eigenvalues::{EIGENVALUE, UNIT_CIRCLE};
use crate::linalg::Complex;

/// The plot's hover text.
const HELP: &str = "The stride map's eigenvalues λ at the fixed point x*: a small error is \
    multiplied by the map's Jacobian at every heel strike, so it shrinks on average when every \
    |λ| < 1, inside the dashed unit circle. A complex pair turns the error as it shrinks it. \
    Steepen the slope and watch one of them leave the circle through −1: the period doubles \
    (thesis Section 5.3).";

/// Corners of the drawn unit circle.
const CIRCLE_CORNERS: usize = 96;
/// The half-width the plot shows at least, beyond the unit circle.
const MIN_HALF_SPAN: f64 = 1.25;

/// |λ| as a label: two decimals, or scientific notation below 0.01.
fn modulus_label(z: &Complex) -> String {
    let m = z.abs();
    if m < 0.01 {
        format!("|λ| = {m:.0e}")
    } else {
        format!("|λ| = {m:.2}")
    }
}

/// The verdict under the plot.
fn facts(cycle: Option<&Cycle>) -> String {
    match cycle {
        None => "finding the fixed point x*…".to_owned(),
        Some(c) => {
            let rho = c.fixed_point.spectral_radius;
            if c.fixed_point.stable() {
                format!("|λ|max = {rho:.2} < 1: every eigenvalue inside, the cycle is stable")
            } else {
                format!("|λ|max = {rho:.2} > 1: an eigenvalue outside, the cycle is unstable")
            }
        }
    }
}

/// The eigenvalue plot with its key and verdict; returns the eigenvalues drawn.
pub fn eigen_plot_ui(ui: &mut Ui, cycle: Option<&Cycle>, height: f32) -> usize {
    let key = [
        KeyEntry::of(ui, &EIGENVALUE, "eigenvalue λ"),
        KeyEntry::of(ui, &UNIT_CIRCLE, "unit circle |λ| = 1"),
    ];
    let (extra, _) = key_row_ui(
        ui,
        |ui| {
            ui.label("eigenvalues of the stride map")
                .on_hover_text(HELP);
        },
        &key,
    );
    let eigenvalues: Vec<Complex> =
        cycle.map_or_else(Vec::new, |c| c.fixed_point.eigenvalues.to_vec());
    let span = eigenvalues
        .iter()
        .map(|z| 1.15 * z.abs())
        .fold(MIN_HALF_SPAN, f64::max);
    let circle: Vec<[f64; 2]> = (0..=CIRCLE_CORNERS)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / CIRCLE_CORNERS as f64;
            [a.cos(), a.sin()]
        })
        .collect();
    let (dot, ring) = (
        theme::color(ui, &EIGENVALUE),
        theme::color(ui, &UNIT_CIRCLE),
    );
    let (shape, filled) = theme::swatch_marker(&EIGENVALUE);
    let fact = ui.text_style_height(&TextStyle::Small) + ui.spacing().item_spacing.y;
    let drawn = eigenvalues.len();
    let text_color = ui.visuals().text_color();
    teaching_plot("eigenvalues", height - extra - fact, "Re λ", "Im λ")
        .data_aspect(1.0)
        .include_x(-span)
        .include_x(span)
        .include_y(-span)
        .include_y(span)
        .show(ui, move |plot| {
            plot.line(
                Line::new("unit circle", PlotPoints::from(circle))
                    .color(ring)
                    .style(theme::swatch_line_style(&UNIT_CIRCLE))
                    .width(1.5),
            );
            let pts: Vec<[f64; 2]> = eigenvalues.iter().map(|z| [z.re, z.im]).collect();
            plot.points(
                Points::new("eigenvalues", PlotPoints::from(pts))
                    .shape(shape)
                    .filled(filled)
                    .radius(5.0)
                    .color(dot),
            );
            for z in &eigenvalues {
                let (dy, anchor) = if z.im >= 0.0 {
                    (0.06, Align2::LEFT_BOTTOM)
                } else {
                    (-0.06, Align2::LEFT_TOP)
                };
                let at = PlotPoint::new(z.re + 0.06, z.im + dy);
                let label = RichText::new(modulus_label(z)).small().color(text_color);
                plot.text(Text::new("|λ|", at, label).anchor(anchor));
            }
        });
    ui.add(egui::Label::new(RichText::new(facts(cycle)).small()).truncate())
        .on_hover_text(HELP);
    drawn
}
