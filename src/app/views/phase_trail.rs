//! The walker's strides in the phase plot: their colours, the box the
//! plot's range includes, and their painting over a cached drawing.

use egui::{Color32, Ui};
use egui_plot::PlotPoint;

/// The walker's strides' line width, px, drawn by egui_plot or by [`paint_trail`].
pub const TRAIL_WIDTH: f32 = 1.5;

/// Where the strides go beyond the plot's own box, the range is widened to
/// whole multiples of this, rad: it (and the cached drawing) then changes
/// when the walker leaves the widened box, not with every stride.
const TRAIL_BOX_CELL_RAD: f64 = 0.05;

/// Stride `i` of `n` in `walker`'s colour, oldest first: the newer, the more opaque.
pub fn stride_color(walker: Color32, i: usize, n: usize) -> Color32 {
    let alpha = 60 + (195 * (i + 1) / n.max(1)) as u8;
    Color32::from_rgba_unmultiplied(walker.r(), walker.g(), walker.b(), alpha)
}

/// The lower-left and upper-right corners the plot includes: `own` (the
/// reference's and field's box), widened where the strides go beyond it to
/// the next whole [`TRAIL_BOX_CELL_RAD`].
pub fn plot_box(own: ([f64; 2], [f64; 2]), strides: &[&[[f64; 2]]]) -> ([f64; 2], [f64; 2]) {
    let cell = TRAIL_BOX_CELL_RAD;
    let (mut lo, mut hi) = own;
    for p in strides.iter().flat_map(|s| s.iter()) {
        for axis in 0..2 {
            if p[axis] < lo[axis] {
                lo[axis] = (p[axis] / cell).floor() * cell;
            }
            if p[axis] > hi[axis] {
                hi[axis] = (p[axis] / cell).ceil() * cell;
            }
        }
    }
    (lo, hi)
}

/// The strides as egui_plot's lines draw them ([`TRAIL_WIDTH`], newest on top).
pub fn paint_trail(
    ui: &Ui,
    t: &egui_plot::PlotTransform,
    strides: &[&[[f64; 2]]],
    walker: Color32,
) {
    let painter = ui.painter().with_clip_rect(*t.frame());
    for (i, s) in strides.iter().enumerate() {
        let points: Vec<egui::Pos2> = (s.iter())
            .map(|p| t.position_from_point(&PlotPoint::new(p[0], p[1])))
            .collect();
        if points.len() > 1 {
            let stroke = egui::Stroke::new(TRAIL_WIDTH, stride_color(walker, i, strides.len()));
            painter.add(egui::Shape::line(points, stroke));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_box_widens_to_whole_cells_only_where_the_strides_leave_it() {
        let own = ([-0.3, -0.6], [0.3, 0.6]);
        let inside: &[[f64; 2]] = &[[-0.29, 0.1], [0.28, -0.55]];
        assert_eq!(plot_box(own, &[inside]), own, "inside: unchanged");
        let out: &[[f64; 2]] = &[[0.31, 0.0], [0.0, -0.62], [0.33, 0.1]];
        let (lo, hi) = plot_box(own, &[inside, out]);
        assert!(
            (hi[0] - 0.35).abs() < 1e-12 && (lo[1] + 0.65).abs() < 1e-12,
            "{lo:?} {hi:?}"
        );
        assert_eq!((lo[0], hi[1]), (-0.3, 0.6), "the other sides stay");
        // Every point is inside, so the range holds the whole trail.
        assert!(
            out.iter()
                .all(|p| (0..2).all(|a| lo[a] <= p[a] && p[a] <= hi[a]))
        );
    }
}
