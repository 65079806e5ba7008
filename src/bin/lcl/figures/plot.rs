//! The SVG charts of `lcl figures`: plotters' SVG backend, which writes text
//! as `<text>` and needs no system fonts. A chart is one or more panels over
//! a shared x axis, with the legend below, one row per series.

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::axes::{equal_scale, range, tick};
use super::marks;
use super::palette;
pub use super::series::{Kind, Series};

/// One panel: its y axis, its series, and a note drawn over its data.
pub struct Panel {
    /// The y axis' label with its unit.
    pub y: String,
    /// The series, drawn in order.
    pub series: Vec<Series>,
    /// A sentence shown in the panel (e.g. that its torques are round-off).
    pub note: Option<String>,
    /// A fixed y range instead of the data's.
    pub y_range: Option<(f64, f64)>,
}

impl Panel {
    /// A panel with the data's range and no note.
    pub fn new(y: impl Into<String>, series: Vec<Series>) -> Self {
        Self {
            y: y.into(),
            series,
            note: None,
            y_range: None,
        }
    }
}

/// A chart: title, x axis label with its unit, and its panels.
pub struct Chart {
    /// The title, naming the thesis figure.
    pub title: String,
    /// The x axis' label with its unit.
    pub x: String,
    /// The panels, top to bottom.
    pub panels: Vec<Panel>,
    /// One unit as long along x as along y (a (θ, φ) plane); one panel only.
    pub equal_scale: bool,
}

fn err(e: impl std::fmt::Display) -> String {
    format!("drawing an SVG: {e}")
}

/// The canvas' width, px.
const WIDTH_PX: u32 = 820;
/// The height of a one-panel chart, and of each further panel, px.
const PANEL_PX: [u32; 2] = [560, 300];
/// The tallest plotting area of an equal-scale chart, px.
const EQUAL_MAX_PX: f64 = 760.0;
/// Height of one legend row, px.
const LEGEND_ROW_PX: u32 = 22;
/// The title's font size, px.
const TITLE_PX: u32 = 18;

type Ranges = ((f64, f64), (f64, f64));

/// The x range and each panel's y range, from the data (and the fixed ranges).
fn ranges(chart: &Chart) -> Result<Vec<Ranges>, String> {
    let no_data = || format!("{}: no data", chart.title);
    let all = chart.panels.iter().flat_map(|p| &p.series);
    let xr = range(all.flat_map(|s| s.points.iter().map(|p| p.0))).ok_or_else(no_data)?;
    chart
        .panels
        .iter()
        .map(|p| {
            let ys = p.series.iter().flat_map(|s| s.points.iter().map(|q| q.1));
            p.y_range.or_else(|| range(ys)).map(|yr| (xr, yr))
        })
        .collect::<Option<_>>()
        .ok_or_else(no_data)
}

/// The panels' drawing areas in `chart_area`, below the title.
fn panel_areas<DB: DrawingBackend>(
    chart_area: &DrawingArea<DB, Shift>,
    chart: &Chart,
) -> Result<Vec<DrawingArea<DB, Shift>>, String> {
    let below = chart_area
        .titled(&chart.title, ("sans-serif", TITLE_PX))
        .map_err(err)?;
    Ok(below.split_evenly((chart.panels.len().max(1), 1)))
}

/// A panel's chart on `area` over `r`.
fn build<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    r: Ranges,
) -> Result<ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>, String> {
    ChartBuilder::on(area)
        .margin(14)
        .x_label_area_size(50)
        .y_label_area_size(84)
        .build_cartesian_2d(r.0.0..r.0.1, r.1.0..r.1.1)
        .map_err(err)
}

/// The plotting area of the first panel, (width, height) px, on a canvas of `height` px.
fn plot_px(chart: &Chart, height: u32, r: Ranges) -> Result<(f64, f64), String> {
    let mut scratch = String::new();
    let root = SVGBackend::with_string(&mut scratch, (WIDTH_PX, height)).into_drawing_area();
    let areas = panel_areas(&root, chart)?;
    let first = areas.first().ok_or("a chart without panels")?;
    let (x, y) = build(first, r)?.plotting_area().get_pixel_range();
    Ok((f64::from(x.end - x.start), f64::from(y.end - y.start)))
}

/// The chart's height and ranges: for equal scales, a plotting area as tall
/// as the data's aspect asks (within bounds), then the ranges widened to fit.
fn layout(chart: &Chart) -> Result<(u32, Vec<Ranges>), String> {
    let mut rs = ranges(chart)?;
    let extra = PANEL_PX[1] * (chart.panels.len().max(1) as u32 - 1);
    let mut height = PANEL_PX[0] + extra;
    if chart.equal_scale && rs.len() == 1 {
        let (xr, yr) = rs[0];
        let (w, h) = plot_px(chart, height, rs[0])?;
        let wanted = (w * (yr.1 - yr.0) / (xr.1 - xr.0)).clamp(300.0, EQUAL_MAX_PX);
        height = (f64::from(height) - h + wanted).round() as u32;
        let px = plot_px(chart, height, rs[0])?;
        rs[0] = equal_scale(xr, yr, px);
    }
    Ok((height, rs))
}

/// Writes `chart` as an SVG file at `path`.
pub fn draw(path: &std::path::Path, chart: &Chart) -> Result<(), String> {
    let (height, rs) = layout(chart)?;
    let rows = chart.panels.iter().map(|p| p.series.len()).sum::<usize>() as u32;
    let legend_px = 12 + LEGEND_ROW_PX * rows;
    let root = SVGBackend::new(path, (WIDTH_PX, height + legend_px)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let (chart_area, legend_area) = root.split_vertically(height);
    let areas = panel_areas(&chart_area, chart)?;
    let mut row = 0;
    for ((panel, area), r) in chart.panels.iter().zip(&areas).zip(rs) {
        let mut c = build(area, r)?;
        let (fx, fy) = (|v: &f64| tick(*v, r.0), |v: &f64| tick(*v, r.1));
        c.configure_mesh()
            .x_desc(chart.x.as_str())
            .y_desc(panel.y.as_str())
            .x_label_formatter(&fx)
            .y_label_formatter(&fy)
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 15))
            .draw()
            .map_err(err)?;
        for s in &panel.series {
            let look = s.look.unwrap_or_else(|| palette::nth(row));
            marks::series(&mut c, s, look).map_err(err)?;
            marks::legend_row(&legend_area, row, s, look).map_err(err)?;
            row += 1;
        }
        if let Some(note) = &panel.note {
            let style =
                TextStyle::from(("sans-serif", 20)).pos(Pos::new(HPos::Center, VPos::Center));
            let at = (
                r.0.0 + 0.3 * (r.0.1 - r.0.0),
                r.1.1 - 0.08 * (r.1.1 - r.1.0),
            );
            c.draw_series(std::iter::once(Text::new(note.clone(), at, style)))
                .map_err(err)?;
        }
    }
    root.present().map_err(err)
}
