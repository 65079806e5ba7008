//! How `lcl figures` draws a series (lines with breaks, markers, segments,
//! arrows with heads) and its row of the legend.

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::palette::{Look, Marker};
use super::scale::px;
use super::series::{Kind, Series};

type Chart2d<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;
type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// The head of an arrow from `a` to `b`: its length as a fraction of the arrow's.
const HEAD_FRACTION: f64 = 0.35;

/// Draws `s` on `c` in `look`.
pub fn series<DB: DrawingBackend>(
    c: &mut Chart2d<'_, DB>,
    s: &Series,
    look: Look,
) -> DrawResult<DB> {
    let color = look.color.to_rgba();
    match s.kind {
        Kind::Line => {
            for run in s.points.split(|p| !(p.0.is_finite() && p.1.is_finite())) {
                if run.len() > 1 {
                    c.draw_series(LineSeries::new(
                        run.iter().copied(),
                        color.stroke_width(px(look.size)),
                    ))?;
                }
            }
        }
        Kind::Points => points(c, &s.points, look)?,
        Kind::Segments => {
            c.draw_series(
                s.points
                    .chunks_exact(2)
                    .map(|ab| PathElement::new(vec![ab[0], ab[1]], color.stroke_width(px(1)))),
            )?;
        }
        Kind::Arrows => {
            for ab in s.points.chunks_exact(2) {
                if let Some(head) = arrow_head(ab[0], ab[1]) {
                    c.draw_series([PathElement::new(
                        vec![ab[0], ab[1]],
                        color.stroke_width(px(1)),
                    )])?;
                    c.draw_series([Polygon::new(head.to_vec(), color.filled())])?;
                }
            }
        }
    }
    Ok(())
}

/// The markers of `pts`.
fn points<DB: DrawingBackend>(
    c: &mut Chart2d<'_, DB>,
    pts: &[(f64, f64)],
    look: Look,
) -> DrawResult<DB> {
    let (color, r) = (look.color.to_rgba(), px(look.size));
    match look.marker {
        Marker::Circle => {
            c.draw_series(pts.iter().map(|&p| Circle::new(p, r, color.filled())))?;
        }
        Marker::Triangle => {
            c.draw_series(
                pts.iter()
                    .map(|&p| TriangleMarker::new(p, r, color.filled())),
            )?;
        }
        Marker::Cross => {
            c.draw_series(
                pts.iter()
                    .map(|&p| Cross::new(p, r, color.stroke_width(px(1)))),
            )?;
        }
    }
    Ok(())
}

/// The head of the arrow from `a` to `b` (tip first), in data units: a
/// triangle [`HEAD_FRACTION`] of its length long and half as wide; `None`
/// for an arrow of zero length.
pub fn arrow_head(a: (f64, f64), b: (f64, f64)) -> Option<[(f64, f64); 3]> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len = dx.hypot(dy);
    if !(len > 0.0 && len.is_finite()) {
        return None;
    }
    let (ux, uy) = (dx / len, dy / len);
    let (back, half) = (HEAD_FRACTION * len, 0.25 * HEAD_FRACTION * len);
    let base = (b.0 - back * ux, b.1 - back * uy);
    Some([
        b,
        (base.0 - half * uy, base.1 + half * ux),
        (base.0 + half * uy, base.1 - half * ux),
    ])
}

/// Row `i` of the legend below the chart: the series' mark and its label
/// (a bar for lines, segments and arrows, so the legend adds no data marks).
pub fn legend_row<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    i: usize,
    s: &Series,
    look: Look,
) -> DrawResult<DB> {
    let at = |n: u32| px(n) as i32;
    let y = at(12 + 22 * i as u32);
    let x = at(90);
    let color = look.color.to_rgba();
    let r = px(look.size + 1);
    match (s.kind, look.marker) {
        (Kind::Points, Marker::Circle) => {
            area.draw(&Circle::new((x + at(12), y), r, color.filled()))?
        }
        (Kind::Points, Marker::Triangle) => {
            area.draw(&TriangleMarker::new((x + at(12), y), r, color.filled()))?
        }
        (Kind::Points, Marker::Cross) => {
            area.draw(&Cross::new((x + at(12), y), r, color.stroke_width(px(2))))?
        }
        _ => area.draw(&Rectangle::new(
            [(x, y - at(1)), (x + at(24), y + at(2))],
            color.filled(),
        ))?,
    }
    let style = TextStyle::from(("sans-serif", px(15))).pos(Pos::new(HPos::Left, VPos::Center));
    area.draw(&Text::new(s.label.clone(), (x + at(34), y), style))
}
