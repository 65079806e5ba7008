//! A series of `lcl figures`: its points, how it is drawn and its look.

use super::palette::Look;

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A polyline through the points; a non-finite point breaks it.
    Line,
    /// A marker per point.
    Points,
    /// Pairs of points, each pair one segment (contour lines, circles).
    Segments,
    /// Pairs of points (base, tip), each an arrow with a head at the tip.
    Arrows,
}

/// One labelled series of a chart.
pub struct Series {
    /// The legend's label.
    pub label: String,
    /// (x, y) in axis units; non-finite points are left out (breaks of a line).
    pub points: Vec<(f64, f64)>,
    /// How it is drawn.
    pub kind: Kind,
    /// Its colour and marker; `None` for the next of [`palette::LINES`].
    pub look: Option<Look>,
}

impl Series {
    /// A series of `kind`.
    pub fn new(label: impl Into<String>, kind: Kind, points: Vec<(f64, f64)>) -> Self {
        let finite = |p: &(f64, f64)| p.0.is_finite() && p.1.is_finite();
        let points = match kind {
            Kind::Line => points,
            _ => points.into_iter().filter(finite).collect(),
        };
        Self {
            label: label.into(),
            points,
            kind,
            look: None,
        }
    }

    /// The series drawn with `look`.
    pub fn with_look(self, look: Look) -> Self {
        Self {
            look: Some(look),
            ..self
        }
    }
}
