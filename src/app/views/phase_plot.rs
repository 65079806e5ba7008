//! The phase portrait (θ, φ): the passive reference cycle, the walker's last
//! strides and, with a policy, its vector field τ(q), ψ contours (PF form)
//! and optionally the RBF centres with their supports.

use std::hash::Hash as _;

use egui::{Color32, Ui};
use egui_plot::{Line, MarkerShape, PlotImage, PlotPoint, PlotPoints, Points};

use super::heat_image::{HEAT, HeatImage};
use super::help;
use super::phase_trail::{TRAIL_WIDTH, paint_trail, plot_box, stride_color};
use super::plot_cache::{Drawn, PlotCache, PlotKey, hash_f64s, key_of};
use super::plot_segments::Segments;
use super::plots::{KeyEntry, Mark, key_row_ui};
use super::still;
use super::teaching_plot::teaching_plot;
use super::theme::color;
use crate::app::jobs::Overlay;
use crate::app::palette::phase;
use crate::app::record::UiOut;
use crate::app::state::PhaseLayers;
use crate::app::walker::WalkerSim;

/// The RBF supports' opacity: the centres' colour, faint.
const SUPPORT_OPACITY: f32 = 0.35;

/// The plane's colours in one theme.
#[derive(Clone, Copy)]
struct Inks {
    reference: Color32,
    walker: Color32,
    field: Color32,
    contour: Color32,
    centre: Color32,
}

impl Inks {
    fn of(ui: &Ui) -> Self {
        Self {
            reference: color(ui, &phase::REFERENCE),
            walker: color(ui, &phase::WALKER),
            field: color(ui, &phase::FIELD),
            contour: color(ui, &phase::CONTOUR),
            centre: color(ui, &phase::CENTRE),
        }
    }
}
/// Polygon corners per support circle.
const CIRCLE_CORNERS: usize = 32;

/// What the phase plot drew this frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PhaseDrawn {
    /// τ(q) arrows.
    pub arrows: usize,
    /// ψ contour line segments.
    pub contour_segments: usize,
    /// Points of the walker's trail.
    pub trail_points: usize,
    /// Points of the reference cycle.
    pub reference_points: usize,
    /// ψ heatmap tiles.
    pub heatmap_tiles: usize,
}

/// What the phase plot shows.
#[derive(Clone, Copy, Debug)]
pub struct PhaseInputs<'a> {
    /// The walker.
    pub sim: &'a WalkerSim,
    /// The passive reference step.
    pub reference: &'a [[f64; 2]],
    /// The policy's cached overlay, if there is a policy.
    pub overlay: Option<&'a Overlay>,
    /// The box the overlay covers: lower-left and upper-right (θ, φ).
    pub range: ([f64; 2], [f64; 2]),
    /// Plot height, px.
    pub height: f32,
    /// The ψ heatmap's texture, when the layer is on.
    pub heat: Option<HeatImage>,
}

fn circle(c: [f64; 2], r: f64) -> Vec<[f64; 2]> {
    (0..=CIRCLE_CORNERS)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / CIRCLE_CORNERS as f64;
            [c[0] + r * a.cos(), c[1] + r * a.sin()]
        })
        .collect()
}

/// Draws the phase portrait; `layers` may be changed by its checkboxes.
/// Returns what it drew.
pub fn phase_plot_ui(
    ui: &mut Ui,
    cache: &mut PlotCache,
    input: PhaseInputs<'_>,
    layers: &mut PhaseLayers,
    out: &mut UiOut,
) -> PhaseDrawn {
    let key_height = phase_header_ui(ui, &input, layers, out);
    phase_body_ui(ui, cache, &input, *layers, key_height)
}

/// The title, the layer checkboxes and the key; returns the key's extra height.
fn phase_header_ui(
    ui: &mut Ui,
    input: &PhaseInputs<'_>,
    layers: &mut PhaseLayers,
    out: &mut UiOut,
) -> f32 {
    let has_psi = input.overlay.is_some_and(|o| o.psi.is_some());
    let shows = key_of(|h| {
        (input.overlay.map(|o| o.id), has_psi).hash(h);
        (layers.basis, layers.heatmap).hash(h);
    });
    let (extra, heat_rect) = still::part_ui(ui, "phase_header", shows, |ui| {
        let key = phase_key(
            Inks::of(ui),
            input.overlay,
            layers.basis,
            layers.heatmap && has_psi,
        );
        let mut heat_rect = egui::Rect::NOTHING;
        let header = |ui: &mut Ui| {
            ui.label("phase (θ, φ)").on_hover_text(help::PHASE);
            ui.add_enabled(
                input.overlay.is_some(),
                egui::Checkbox::new(&mut layers.basis, "RBF"),
            )
            .on_hover_text(
                "Show the RBF centres (crosses) and their circular supports (thesis Section 2, \
                     Fig. 3); the arrows are τ(q), and the ψ contours are level lines of ψ for the PF form.",
            )
            .on_disabled_hover_text("The walker is passive: fit or import a policy to see its RBFs.");
            let heat = ui.add_enabled(has_psi, egui::Checkbox::new(&mut layers.heatmap, "ψ"));
            heat_rect = heat.rect;
            heat.on_hover_text(
                "Show the potential ψ(q) as a heatmap (PF form): the walker's torque −∇ψ pushes \
                     it downhill, from light to dark (thesis Section 2.2).",
            )
            .on_disabled_hover_text(
                "Only a potential-field (PF) policy has a potential ψ: fit one to see it.",
            );
        };
        // The key follows the checkboxes, outside the plot.
        let extra = key_row_ui(ui, header, &key).0;
        (extra, heat_rect)
    });
    out.rec.rect("heatmap_checkbox", heat_rect);
    extra
}

impl PhaseDrawn {
    /// What the plane draws of `input`, with its `strides` and `heat`.
    fn of(input: &PhaseInputs<'_>, strides: &[&[[f64; 2]]], heat: Option<HeatImage>) -> Self {
        Self {
            trail_points: strides.iter().map(|s| s.len()).sum(),
            reference_points: input.reference.len(),
            arrows: input.overlay.map_or(0, |o| o.origins.len()),
            contour_segments: input.overlay.map_or(0, |o| o.contours.len()),
            heatmap_tiles: heat.map_or(0, |h| h.tiles),
        }
    }
}

/// The plot itself: the field, contours and reference from `cache` while
/// they stay the same, the walker's strides painted over them each frame.
fn phase_body_ui(
    ui: &mut Ui,
    cache: &mut PlotCache,
    input: &PhaseInputs<'_>,
    layers: PhaseLayers,
    key_height: f32,
) -> PhaseDrawn {
    let strides: Vec<&[[f64; 2]]> = input.sim.phase_history().collect();
    let overlay = input.overlay;
    let heat = input.heat.filter(|_| layers.heatmap);
    let drawn = PhaseDrawn::of(input, &strides, heat);
    // The strides' box is included in both ways of drawing, so the ranges agree.
    let (lo, hi) = plot_box(input.range, &strides);
    let height = input.height - key_height;
    let data = key_of(|h| {
        (overlay.map(|o| o.id), layers.basis).hash(h);
        hash_f64s(h, [f64::from(height)]);
        hash_f64s(h, input.reference.iter().flatten().copied());
    });
    let urgent = key_of(|h| {
        heat.map(|h| h.texture).hash(h);
        hash_f64s(h, [lo, hi].into_iter().flatten());
    });
    let inks = Inks::of(ui);
    let plot = |ui: &mut Ui, whole: bool| {
        let reference = input.reference.to_vec();
        let trail: Vec<Vec<[f64; 2]>> = if whole {
            strides.iter().map(|s| s.to_vec()).collect()
        } else {
            Vec::new()
        };
        let n = strides.len();
        teaching_plot("phase", height, "θ (rad)", "φ (rad)")
            // Equal scales: −∇ψ looks perpendicular to the contours of ψ.
            .data_aspect(1.0)
            .include_x(lo[0])
            .include_x(hi[0])
            .include_y(lo[1])
            .include_y(hi[1])
            .show(ui, move |plot| {
                if let Some(h) = heat {
                    let size = egui::vec2(h.size[0] as f32, h.size[1] as f32);
                    let center = PlotPoint::new(h.center[0], h.center[1]);
                    plot.image(
                        PlotImage::new("ψ heatmap (dark low, light high)", h.texture, center, size)
                            .allow_hover(false),
                    );
                }
                if let Some(o) = overlay {
                    overlay_items(plot, o, layers.basis, inks);
                }
                if !reference.is_empty() {
                    plot.line(
                        Line::new("passive reference", PlotPoints::from(reference))
                            .color(inks.reference)
                            .width(3.0),
                    );
                }
                for (i, s) in trail.into_iter().enumerate() {
                    plot.line(
                        Line::new("walker", PlotPoints::from(s))
                            .color(stride_color(inks.walker, i, n))
                            .width(TRAIL_WIDTH),
                    );
                }
            })
    };
    if let Drawn::Still(t) = cache.show_ui(ui, PlotKey { data, urgent }, plot) {
        paint_trail(ui, &t, &strides, inks.walker);
    }
    drawn
}

/// The policy's layers: RBF supports and centres, ψ contours, τ(q) arrows.
fn overlay_items<'a>(
    plot: &mut egui_plot::PlotUi<'a>,
    o: &'a Overlay,
    show_basis: bool,
    inks: Inks,
) {
    if show_basis {
        let support = inks.centre.gamma_multiply(SUPPORT_OPACITY);
        for c in &o.centers {
            plot.line(
                Line::new("RBF supports", PlotPoints::from(circle(*c, o.radius)))
                    .color(support)
                    .width(1.0),
            );
        }
        plot.points(
            Points::new("RBF centres", PlotPoints::from(o.centers.clone()))
                .shape(MarkerShape::Cross)
                .radius(2.5)
                .color(inks.centre),
        );
    }
    if !o.contours.is_empty() {
        plot.add(Segments::pairs("ψ contours", &o.contours, inks.contour));
    }
    plot.add(Segments::arrows(
        "τ(q)", &o.origins, &o.tips, inks.field, 4.0,
    ));
}

/// The phase plot's key: the layers drawn.
fn phase_key(inks: Inks, overlay: Option<&Overlay>, basis: bool, heat: bool) -> Vec<KeyEntry> {
    let mut key = vec![
        KeyEntry::new(Mark::Thick, inks.reference, "reference"),
        KeyEntry::new(Mark::Line, inks.walker, "walker"),
    ];
    if let Some(o) = overlay {
        let tau = format!("τ(q) arrows ≤ {:.1e} N·m", o.max_torque);
        key.push(KeyEntry::new(Mark::Arrow, inks.field, tau));
        if !o.contours.is_empty() {
            key.push(KeyEntry::new(Mark::Line, inks.contour, "ψ contours"));
        }
        if basis {
            key.push(KeyEntry::new(
                Mark::Cross,
                inks.centre,
                "RBF centres, supports",
            ));
        }
    }
    if heat {
        key.push(KeyEntry::new(
            Mark::Band,
            HEAT[1],
            "ψ: dark low, light high",
        ));
    }
    key
}
