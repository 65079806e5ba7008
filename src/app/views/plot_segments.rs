//! Many straight segments as one plot item, borrowed from the overlay, with
//! optional arrow tips. Written here because egui_plot has no such item:
//! `Line` joins its points, and `Arrows` adds a tip polyline (a new `Vec`)
//! to every segment, a zero-length one when the tip length is 0.

use egui::emath::Rot2;
use egui::{Color32, Shape, Stroke, Ui};
use egui_plot::{PlotBounds, PlotGeometry, PlotItem, PlotItemBase, PlotPoint, PlotTransform};

use crate::math::contour::Segment;

/// Where the segments are: pairs, or starts and ends apart.
#[derive(Clone, Copy, Debug)]
enum Ends<'a> {
    Pairs(&'a [Segment]),
    Apart(&'a [[f64; 2]], &'a [[f64; 2]]),
}

/// Stroke width, points: at most 0.9 of a pixel, egui paints a stroke as a
/// ridge of 4 triangles a segment, without end caps (epaint's `stroke_path`,
/// `thin_line`); a 1 px stroke takes 10. It looks the same.
const WIDTH: f32 = 0.9;

/// Segments in plot coordinates, drawn [`WIDTH`] wide (2 highlighted).
#[derive(Debug)]
pub struct Segments<'a> {
    base: PlotItemBase,
    ends: Ends<'a>,
    color: Color32,
    /// Arrow tip length, px; 0 draws none.
    tip_px: f32,
}

impl<'a> Segments<'a> {
    /// The segments `pairs`, without tips.
    pub fn pairs(name: &str, pairs: &'a [Segment], color: Color32) -> Self {
        Self::of(name, Ends::Pairs(pairs), color)
    }

    /// Arrows from `origins[i]` to `tips[i]`, with tips `tip_px` long.
    pub fn arrows(
        name: &str,
        origins: &'a [[f64; 2]],
        tips: &'a [[f64; 2]],
        color: Color32,
        tip_px: f32,
    ) -> Self {
        Self {
            tip_px,
            ..Self::of(name, Ends::Apart(origins, tips), color)
        }
    }

    fn of(name: &str, ends: Ends<'a>, color: Color32) -> Self {
        Self {
            base: PlotItemBase::new(name.to_owned()),
            ends,
            color,
            tip_px: 0.0,
        }
    }

    fn len(&self) -> usize {
        match self.ends {
            Ends::Pairs(pairs) => pairs.len(),
            Ends::Apart(a, b) => a.len().min(b.len()),
        }
    }

    fn for_each(&self, mut f: impl FnMut([f64; 2], [f64; 2])) {
        match self.ends {
            Ends::Pairs(pairs) => pairs.iter().for_each(|[a, b]| f(*a, *b)),
            Ends::Apart(a, b) => a.iter().zip(b).for_each(|(a, b)| f(*a, *b)),
        }
    }
}

fn point(p: [f64; 2]) -> PlotPoint {
    PlotPoint::new(p[0], p[1])
}

impl PlotItem for Segments<'_> {
    fn shapes(&self, _ui: &Ui, transform: &PlotTransform, shapes: &mut Vec<Shape>) {
        let width = if self.highlighted() { 2.0 } else { WIDTH };
        let stroke = Stroke::new(width, self.color);
        // The tip's two strokes lean 36° off the shaft, as egui_plot's arrows.
        let lean = Rot2::from_angle(std::f32::consts::TAU / 10.0);
        let per_segment = if self.tip_px > 0.0 { 3 } else { 1 };
        shapes.reserve(per_segment * self.len());
        self.for_each(|a, b| {
            let from = transform.position_from_point(&point(a));
            let to = transform.position_from_point(&point(b));
            shapes.push(Shape::line_segment([from, to], stroke));
            let along = to - from;
            if self.tip_px > 0.0 && along.length_sq() > 0.0 {
                let back = self.tip_px * along.normalized();
                shapes.push(Shape::line_segment([to - lean * back, to], stroke));
                shapes.push(Shape::line_segment(
                    [to - lean.inverse() * back, to],
                    stroke,
                ));
            }
        });
    }

    fn initialize(&mut self, _x_range: std::ops::RangeInclusive<f64>) {}

    fn color(&self) -> Color32 {
        self.color
    }

    fn geometry(&self) -> PlotGeometry<'_> {
        PlotGeometry::None
    }

    fn bounds(&self) -> PlotBounds {
        let mut bounds = PlotBounds::NOTHING;
        self.for_each(|a, b| {
            bounds.extend_with(&point(a));
            bounds.extend_with(&point(b));
        });
        bounds
    }

    fn base(&self) -> &PlotItemBase {
        &self.base
    }

    fn base_mut(&mut self) -> &mut PlotItemBase {
        &mut self.base
    }
}
