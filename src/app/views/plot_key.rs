//! Plot keys drawn outside the plot (so no legend covers the data), and tick
//! labels that switch to scientific notation.

use std::ops::RangeInclusive;

use egui::{Color32, Rect, Response, Sense, Stroke, TextStyle, Ui, pos2, vec2};
use egui_plot::GridMark;

/// Tick labels: decimals as egui_plot does, scientific notation when the
/// shown range is tiny (< 10⁻³) or huge (≥ 10⁵).
pub fn tick_label(mark: GridMark, range: &RangeInclusive<f64>) -> String {
    let big = range.start().abs().max(range.end().abs());
    let step = mark.step_size.abs();
    let v = mark.value;
    if !(big.is_finite() && step.is_finite() && step > 0.0) || (1e-3..1e5).contains(&big) {
        let decimals = (-step.log10().round()).clamp(0.0, 12.0) as usize;
        return egui::emath::format_with_decimals_in_range(v, decimals..=decimals);
    }
    if v.abs() < 0.5 * step {
        return "0".to_owned();
    }
    let digits = (v.abs().log10().floor() - step.log10().floor()).clamp(0.0, 6.0) as usize;
    format!("{v:.digits$e}")
}

/// How a key entry marks its series.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mark {
    Line,
    Dashed,
    Dot,
    Cross,
    Band,
}

/// One entry of a plot key.
pub struct KeyEntry {
    pub mark: Mark,
    pub color: Color32,
    pub name: String,
}

impl KeyEntry {
    pub fn new(mark: Mark, color: Color32, name: impl Into<String>) -> Self {
        Self {
            mark,
            color,
            name: name.into(),
        }
    }
}

/// A wrapped row: `lead` (e.g. the plot's title), then the key entries in
/// small text, outside the plot. Returns the height beyond one row and the
/// entries' responses.
pub fn key_row_ui(
    ui: &mut Ui,
    lead: impl FnOnce(&mut Ui),
    entries: &[KeyEntry],
) -> (f32, Vec<Response>) {
    let row = ui.horizontal_wrapped(|ui| {
        ui.spacing_mut().item_spacing = vec2(8.0, 1.0);
        lead(ui);
        entries.iter().map(|e| key_entry_ui(ui, e)).collect()
    });
    let extra = row.response.rect.height() - ui.spacing().interact_size.y;
    (extra.max(0.0), row.inner)
}

/// One key entry: its mark and name, wrapped as a unit.
fn key_entry_ui(ui: &mut Ui, e: &KeyEntry) -> egui::Response {
    const MARK_W: f32 = 14.0;
    let font = TextStyle::Small.resolve(ui.style());
    let text = ui.visuals().text_color();
    let galley = ui.painter().layout_no_wrap(e.name.clone(), font, text);
    let size = vec2(MARK_W + 3.0 + galley.size().x, galley.size().y);
    let (rect, response) = ui.allocate_exact_size(size, Sense::hover());
    let c = pos2(rect.left() + 0.5 * MARK_W, rect.center().y);
    let painter = ui.painter();
    let stroke = Stroke::new(2.0, e.color);
    match e.mark {
        Mark::Line => {
            painter.line_segment([c - vec2(6.0, 0.0), c + vec2(6.0, 0.0)], stroke);
        }
        Mark::Dashed => {
            painter.line_segment([c - vec2(6.0, 0.0), c - vec2(2.0, 0.0)], stroke);
            painter.line_segment([c + vec2(2.0, 0.0), c + vec2(6.0, 0.0)], stroke);
        }
        Mark::Dot => {
            painter.circle_filled(c, 3.0, e.color);
        }
        Mark::Cross => {
            let s = Stroke::new(1.5, e.color);
            painter.line_segment([c - vec2(3.5, 3.5), c + vec2(3.5, 3.5)], s);
            painter.line_segment([c + vec2(-3.5, 3.5), c + vec2(3.5, -3.5)], s);
        }
        Mark::Band => {
            painter.rect_filled(Rect::from_center_size(c, vec2(12.0, 7.0)), 1.0, e.color);
        }
    }
    painter.galley(pos2(rect.left() + MARK_W + 3.0, rect.top()), galley, text);
    response
}
