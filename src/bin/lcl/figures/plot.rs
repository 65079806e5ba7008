//! The SVG charts of `lcl figures`: plotters' SVG backend, which writes text
//! as `<text>` and needs no system fonts.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A polyline through the points.
    Line,
    /// A dot per point.
    Points,
    /// Pairs of points, each pair one segment (a vector field, contour lines).
    Segments,
}

/// One labelled series of a chart.
pub struct Series {
    /// The legend's label.
    pub label: String,
    /// (x, y) in axis units; non-finite points are left out.
    pub points: Vec<(f64, f64)>,
    /// How it is drawn.
    pub kind: Kind,
}

impl Series {
    /// A series of `kind`.
    pub fn new(label: impl Into<String>, kind: Kind, points: Vec<(f64, f64)>) -> Self {
        Self {
            label: label.into(),
            points: points
                .into_iter()
                .filter(|(x, y)| x.is_finite() && y.is_finite())
                .collect(),
            kind,
        }
    }
}

/// A chart: title, axis labels with units, and its series.
pub struct Chart {
    /// The title, naming the thesis figure.
    pub title: String,
    /// The x axis' label with its unit.
    pub x: String,
    /// The y axis' label with its unit.
    pub y: String,
    /// The series, drawn in order.
    pub series: Vec<Series>,
}

/// The data's range on one axis, padded by 5 % (a unit range around a constant).
fn range(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if !(lo.is_finite() && hi.is_finite()) {
        return None;
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.5 * lo.abs().max(1e-9)
    };
    Some((lo - pad, hi + pad))
}

fn err(e: impl std::fmt::Display) -> String {
    format!("drawing an SVG: {e}")
}

/// The chart's size in px; the legend goes below it, one row per series, so
/// it never covers the data.
const CHART_PX: (u32, u32) = (820, 560);
/// Height of one legend row, px.
const LEGEND_ROW_PX: u32 = 20;

/// `chart` as the text of an SVG file.
pub fn draw(chart: &Chart) -> Result<String, String> {
    let mut svg = String::new();
    draw_into(&mut svg, chart)?;
    Ok(svg)
}

fn draw_into(svg: &mut String, chart: &Chart) -> Result<(), String> {
    let all = || chart.series.iter().flat_map(|s| s.points.iter());
    let xr = range(all().map(|p| p.0)).ok_or_else(|| format!("{}: no data", chart.title))?;
    let yr = range(all().map(|p| p.1)).ok_or_else(|| format!("{}: no data", chart.title))?;
    let legend_px = 10 + LEGEND_ROW_PX * chart.series.len() as u32;
    let root =
        SVGBackend::with_string(svg, (CHART_PX.0, CHART_PX.1 + legend_px)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let (plot_area, legend_area) = root.split_vertically(CHART_PX.1);
    let mut c = ChartBuilder::on(&plot_area)
        .caption(&chart.title, ("sans-serif", 17))
        .margin(14)
        .x_label_area_size(46)
        .y_label_area_size(76)
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
        .map_err(err)?;
    c.configure_mesh()
        .x_desc(chart.x.as_str())
        .y_desc(chart.y.as_str())
        .draw()
        .map_err(err)?;
    for (i, s) in chart.series.iter().enumerate() {
        let color = Palette99::pick(i).to_rgba();
        match s.kind {
            Kind::Line => c.draw_series(LineSeries::new(
                s.points.iter().copied(),
                color.stroke_width(2),
            )),
            Kind::Points => {
                c.draw_series(s.points.iter().map(|&p| Circle::new(p, 2, color.filled())))
            }
            Kind::Segments => c.draw_series(
                s.points
                    .chunks_exact(2)
                    .map(|ab| PathElement::new(vec![ab[0], ab[1]], color.stroke_width(1))),
            ),
        }
        .map_err(err)?;
        legend_row(&legend_area, i, s, color).map_err(err)?;
    }
    root.present().map_err(err)
}

/// Row `i` of the legend below the chart: the series' mark and its label.
fn legend_row<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    i: usize,
    s: &Series,
    color: RGBAColor,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let y = 10 + (LEGEND_ROW_PX as i32) * i as i32;
    let x = 90;
    match s.kind {
        Kind::Points => area.draw(&Circle::new((x + 12, y), 3, color.filled()))?,
        Kind::Line | Kind::Segments => area.draw(&PathElement::new(
            vec![(x, y), (x + 24, y)],
            color.stroke_width(2),
        ))?,
    }
    let style = TextStyle::from(("sans-serif", 14)).pos(Pos::new(HPos::Left, VPos::Center));
    area.draw(&Text::new(s.label.clone(), (x + 34, y), style))
}
