//! One line of text with figures that change (a clock, an iteration count,
//! returns), drawn so that a change does not make egui shape the line anew:
//! egui caches a laid-out text by its whole string, and shaping (with
//! kerning) a changed line is among the costliest things a frame does. The
//! line is cut into runs of ASCII digits and runs of other characters; the
//! others are laid out whole (cached while they stay the same), the digits
//! one at a time from ten galleys asked for once a frame per font and colour
//! (egui's cache drops what a frame did not use). Runs lose their kerning
//! against each other, which figures do not need; the default font's digits
//! share one width.

use std::cell::RefCell;
use std::sync::Arc;

use egui::{Color32, FontId, Galley, Painter, Pos2, Response, Role, Sense, Ui, Vec2, WidgetInfo};
use egui::{TextStyle, vec2};

/// A line cut into cached galleys, each with its offset from the line's start.
pub struct FigureText {
    parts: Vec<(f32, Arc<Galley>)>,
    color: Color32,
    /// The line's width and height, px.
    pub size: Vec2,
}

impl FigureText {
    /// Lays out `text` in `font` and `color` as runs.
    pub fn new(painter: &Painter, text: &str, font: &FontId, color: Color32) -> Self {
        let galley = |s: String| painter.layout_no_wrap(s, font.clone(), color);
        let digits = digit_galleys(painter, font, color);
        let mut parts = Vec::new();
        let mut x = 0.0;
        let mut height: f32 = 0.0;
        let mut push = |g: Arc<Galley>| {
            let size = g.size();
            parts.push((x, g));
            x += size.x;
            height = height.max(size.y);
        };
        let mut run = String::new();
        for ch in text.chars() {
            match ch.to_digit(10) {
                Some(d) => {
                    if !run.is_empty() {
                        push(galley(std::mem::take(&mut run)));
                    }
                    push(digits[d as usize].clone());
                }
                None => run.push(ch),
            }
        }
        if !run.is_empty() {
            push(galley(run));
        }
        Self {
            parts,
            color,
            size: vec2(x, height),
        }
    }

    /// Paints the line with its top left at `at`.
    pub fn paint(self, painter: &Painter, at: Pos2) {
        for (x, g) in self.parts {
            painter.galley(at + vec2(x, 0.0), g, self.color);
        }
    }
}

/// The ten digits' galleys for this frame (egui pass) in `font` and `color`.
type Digits = (u64, FontId, Color32, Arc<[Arc<Galley>]>);

thread_local! {
    static DIGITS: RefCell<Vec<Digits>> = const { RefCell::new(Vec::new()) };
}

/// The digits in `font` and `color`, laid out once a frame.
fn digit_galleys(painter: &Painter, font: &FontId, color: Color32) -> Arc<[Arc<Galley>]> {
    let pass = painter.ctx().cumulative_pass_nr();
    DIGITS.with_borrow_mut(|cache| {
        cache.retain(|(p, ..)| *p == pass);
        if let Some((.., d)) = cache.iter().find(|(_, f, c, _)| f == font && *c == color) {
            return d.clone();
        }
        let d: Arc<[Arc<Galley>]> = ('0'..='9')
            .map(|d| painter.layout_no_wrap(d.to_string(), font.clone(), color))
            .collect();
        cache.push((pass, font.clone(), color, d.clone()));
        d
    })
}

/// A label of one line in `style`, like `ui.label`; a line wider than the
/// space left is an ordinary label instead, wrapped (and shaped) by egui.
pub fn figure_label_ui(ui: &mut Ui, text: &str, style: TextStyle) -> Response {
    let font = style.resolve(ui.style());
    let color = ui.visuals().text_color();
    let line = FigureText::new(ui.painter(), text, &font, color);
    if line.size.x > ui.available_width() {
        return ui.label(egui::RichText::new(text).text_style(style));
    }
    let (rect, response) = ui.allocate_exact_size(line.size, Sense::hover());
    response.widget_info(|| WidgetInfo::labeled(Role::Label, ui.is_enabled(), text));
    line.paint(ui.painter(), rect.min);
    response
}

/// A progress bar with `text` over it, placed, coloured and clipped as
/// egui's own, but drawn as a [`FigureText`]: a count that changes is not
/// shaped anew.
pub fn figure_progress_ui(ui: &mut Ui, fraction: f32, text: &str) -> Response {
    let bar = ui.add(egui::ProgressBar::new(fraction));
    bar.widget_info(|| {
        let mut info = WidgetInfo::labeled(Role::ProgressIndicator, ui.is_enabled(), text);
        info.value = Some((f64::from(fraction) * 100.0).floor());
        info
    });
    if !ui.is_rect_visible(bar.rect) {
        return bar;
    }
    let font = TextStyle::Button.resolve(ui.style());
    let visuals = ui.visuals();
    let color = visuals
        .override_text_color
        .unwrap_or(visuals.selection.stroke.color);
    let line = FigureText::new(ui.painter(), text, &font, color);
    let at = bar.rect.left_center() + vec2(ui.spacing().item_spacing.x, -0.5 * line.size.y);
    line.paint(&ui.painter().with_clip_rect(bar.rect), at);
    bar
}
