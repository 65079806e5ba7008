//! The SVG charts of `lcl figures`: plotters' SVG backend, which writes text
//! as `<text>` and needs no system fonts. A chart is one or more panels over
//! a shared x axis, with the legend below, one row per series; drawn at
//! [`SCALE`]× and shown at 1× (`scale.rs`).

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::axes::{equal_scale, range, tick};
use super::marks;
use super::palette;
use super::scale::{SCALE, px};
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
        .margin(px(6), 0, 0, 0)
        .titled(&chart.title, ("sans-serif", px(TITLE_PX)))
        .map_err(err)?;
    Ok(below.split_evenly((chart.panels.len().max(1), 1)))
}

/// A panel's chart on `area` over `r`.
fn build<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    r: Ranges,
) -> Result<ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>, String> {
    ChartBuilder::on(area)
        .margin(px(14))
        .x_label_area_size(px(50))
        .y_label_area_size(px(84))
        .build_cartesian_2d(r.0.0..r.0.1, r.1.0..r.1.1)
        .map_err(err)
}

/// The plotting area of the first panel, (width, height) px, on a canvas of `height` px.
fn plot_px(chart: &Chart, height: u32, r: Ranges) -> Result<(f64, f64), String> {
    let mut scratch = String::new();
    let root = SVGBackend::with_string(&mut scratch, (px(WIDTH_PX), height)).into_drawing_area();
    let areas = panel_areas(&root, chart)?;
    let first = areas.first().ok_or("a chart without panels")?;
    let (x, y) = build(first, r)?.plotting_area().get_pixel_range();
    Ok((f64::from(x.end - x.start), f64::from(y.end - y.start)))
}

/// The chart's height (backing px) and ranges: for equal scales, a plotting
/// area as tall as the data's aspect asks (within bounds), then the ranges
/// widened to fit.
fn layout(chart: &Chart) -> Result<(u32, Vec<Ranges>), String> {
    let mut rs = ranges(chart)?;
    let extra = PANEL_PX[1] * (chart.panels.len().max(1) as u32 - 1);
    let mut height = px(PANEL_PX[0] + extra);
    if chart.equal_scale && rs.len() == 1 {
        let (xr, yr) = rs[0];
        let (w, h) = plot_px(chart, height, rs[0])?;
        let bounds = (f64::from(px(300)), f64::from(SCALE) * EQUAL_MAX_PX);
        let wanted = (w * (yr.1 - yr.0) / (xr.1 - xr.0)).clamp(bounds.0, bounds.1);
        // A whole number of shown px, so the viewBox keeps the aspect.
        let shown = (f64::from(height) - h + wanted) / f64::from(SCALE);
        height = px(shown.round() as u32);
        let px = plot_px(chart, height, rs[0])?;
        rs[0] = equal_scale(xr, yr, px);
    }
    Ok((height, rs))
}

/// `chart` as the text of an SVG file, drawn at [`SCALE`]× and shown at 1×.
pub fn draw(chart: &Chart) -> Result<String, String> {
    let (height, rs) = layout(chart)?;
    let rows = chart.panels.iter().map(|p| p.series.len()).sum::<usize>() as u32;
    let size = (px(WIDTH_PX), height + px(12 + LEGEND_ROW_PX * rows));
    let mut svg = String::new();
    draw_on(&mut svg, size, height, rs, chart)?;
    let drawn = format!("<svg width=\"{}\" height=\"{}\"", size.0, size.1);
    let shown = format!(
        "<svg width=\"{}\" height=\"{}\"",
        size.0 / SCALE,
        size.1 / SCALE
    );
    if !svg.starts_with(&drawn) {
        return Err(format!(
            "drawing an SVG: an unexpected header {:?}",
            svg.get(..60)
        ));
    }
    Ok(svg.replacen(&drawn, &shown, 1))
}

/// Draws `chart` into `svg` on a canvas of `size` backing px, the panels
/// `height` px tall over `rs`, the legend below.
fn draw_on(
    svg: &mut String,
    size: (u32, u32),
    height: u32,
    rs: Vec<Ranges>,
    chart: &Chart,
) -> Result<(), String> {
    let root = SVGBackend::with_string(svg, size).into_drawing_area();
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
            .label_style(("sans-serif", px(14)))
            .axis_desc_style(("sans-serif", px(15)))
            .axis_style(BLACK.stroke_width(px(1)))
            .bold_line_style(BLACK.mix(0.2).stroke_width(px(1)))
            .light_line_style(BLACK.mix(0.1).stroke_width(px(1)))
            .set_all_tick_mark_size(px(5))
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
                TextStyle::from(("sans-serif", px(20))).pos(Pos::new(HPos::Center, VPos::Center));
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
