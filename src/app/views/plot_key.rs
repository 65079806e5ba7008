//! Plot keys drawn outside the plot (so no legend covers the data), each
//! entry with its colour and its dash or marker (colour is never the only
//! cue), and tick labels that switch to scientific notation.

use std::ops::RangeInclusive;

use egui::{Color32, Pos2, Rect, Response, Sense, Stroke, TextStyle, Ui, pos2, vec2};
use egui_plot::GridMark;

use super::theme;
use crate::app::palette::{Dash, Marker, Pattern, Swatch};

/// The right end of a key's rows left free for the plot's own controls
/// (its "data (CSV)" button), px.
pub const KEY_ROW_RESERVE: f32 = 44.0;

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

/// How a key entry marks its series: as the plot draws it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mark {
    Line,
    /// Long dashes (`LineStyle::dashed_loose`).
    Dashed,
    /// Short dashes (`LineStyle::dashed_dense`).
    DashedDense,
    /// Spaced dots (`LineStyle::dotted_loose`).
    Dotted,
    /// Close dots (`LineStyle::dotted_dense`).
    DottedDense,
    Dot,
    Square,
    Diamond,
    Cross,
    Plus,
    Ring,
    Band,
    Thick,
    Arrow,
}

impl Mark {
    /// The mark of a palette pattern (a plain line for a named shape).
    pub fn of(pattern: Pattern) -> Self {
        match pattern {
            Pattern::Line(Dash::Solid) | Pattern::Shape(_) | Pattern::Glyph(_) => Mark::Line,
            Pattern::Line(Dash::DashedLoose) => Mark::Dashed,
            Pattern::Line(Dash::DashedDense) => Mark::DashedDense,
            Pattern::Line(Dash::DottedLoose) => Mark::Dotted,
            Pattern::Line(Dash::DottedDense) => Mark::DottedDense,
            Pattern::Marker(Marker::FilledCircle) => Mark::Dot,
            Pattern::Marker(Marker::FilledSquare) => Mark::Square,
            Pattern::Marker(Marker::FilledDiamond) => Mark::Diamond,
            Pattern::Marker(Marker::Cross) => Mark::Cross,
            Pattern::Marker(Marker::Plus) => Mark::Plus,
            Pattern::Marker(Marker::Ring) => Mark::Ring,
        }
    }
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

    /// The entry of palette swatch `s` in `ui`'s theme, named `name`.
    pub fn of(ui: &Ui, s: &Swatch, name: impl Into<String>) -> Self {
        Self::new(Mark::of(s.pattern), theme::color(ui, s), name)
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
    let width = (ui.available_width() - KEY_ROW_RESERVE).max(0.0);
    let row = ui.horizontal_wrapped(|ui| {
        ui.set_max_width(width);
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
    paint_mark(ui.painter(), c, e.mark, e.color);
    ui.painter()
        .galley(pos2(rect.left() + MARK_W + 3.0, rect.top()), galley, text);
    response
}

/// `mark` in `color`, 14 px wide, centred on `c`.
fn paint_mark(painter: &egui::Painter, c: Pos2, mark: Mark, color: Color32) {
    let stroke = Stroke::new(2.0, color);
    let thin = Stroke::new(1.5, color);
    let h = |x: f32| c + vec2(x, 0.0);
    let segments = |painter: &egui::Painter, ends: &[(f32, f32)]| {
        for (a, b) in ends {
            painter.line_segment([h(*a), h(*b)], stroke);
        }
    };
    let dots = |painter: &egui::Painter, xs: &[f32]| {
        for x in xs {
            painter.circle_filled(h(*x), 1.2, color);
        }
    };
    match mark {
        Mark::Line => segments(painter, &[(-6.0, 6.0)]),
        Mark::Thick => {
            painter.line_segment([h(-6.0), h(6.0)], Stroke::new(4.0, color));
        }
        Mark::Dashed => segments(painter, &[(-6.0, -1.5), (1.5, 6.0)]),
        Mark::DashedDense => segments(painter, &[(-6.0, -3.5), (-1.2, 1.2), (3.5, 6.0)]),
        Mark::Dotted => dots(painter, &[-5.0, 0.0, 5.0]),
        Mark::DottedDense => dots(painter, &[-6.0, -3.0, 0.0, 3.0, 6.0]),
        Mark::Dot => {
            painter.circle_filled(c, 3.0, color);
        }
        Mark::Square => {
            painter.rect_filled(Rect::from_center_size(c, vec2(6.0, 6.0)), 0.0, color);
        }
        Mark::Diamond => {
            let p = vec![h(-4.0), c - vec2(0.0, 4.0), h(4.0), c + vec2(0.0, 4.0)];
            painter.add(egui::Shape::convex_polygon(p, color, Stroke::NONE));
        }
        Mark::Cross => {
            painter.line_segment([c - vec2(3.5, 3.5), c + vec2(3.5, 3.5)], thin);
            painter.line_segment([c + vec2(-3.5, 3.5), c + vec2(3.5, -3.5)], thin);
        }
        Mark::Plus => {
            painter.line_segment([h(-4.0), h(4.0)], thin);
            painter.line_segment([c - vec2(0.0, 4.0), c + vec2(0.0, 4.0)], thin);
        }
        Mark::Ring => {
            painter.circle_stroke(c, 4.0, thin);
        }
        Mark::Band => {
            painter.rect_filled(Rect::from_center_size(c, vec2(12.0, 7.0)), 1.0, color);
        }
        Mark::Arrow => {
            painter.arrow(h(-6.0), vec2(12.0, 0.0), thin);
        }
    }
}
