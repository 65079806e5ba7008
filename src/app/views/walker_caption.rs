//! The walker view's status lines in its top left (time, steps, controller,
//! slope and foot mass, notes) and the gravity arrow in its top right.
//!
//! The clock changes every frame: it is a [`FigureText`], so neither it nor
//! the rest of its line is laid out anew as it runs.

use egui::{Align2, Color32, FontId, Painter, Rect, Stroke, vec2};

use super::figure_text::FigureText;
use crate::app::walker::WalkerSim;

/// Narrower views get smaller text and no gravity arrow, px.
pub const NARROW_PX: f32 = 600.0;

/// Colour of the "slope drawn ×n" note (θ's, as it is the slope's angle).
const SLOPE_NOTE: Color32 = super::angle_marks::THETA;
/// Colour of the push note (the hip's).
const PUSH_NOTE: Color32 = super::angle_marks::HIP_FILL;

/// The controller's name in words (the status' short names are jargon).
fn controller_words(name: &str) -> &str {
    match name {
        "pf" => "potential-field controller",
        "unconstrained" => "unconstrained controller",
        "virtual-gravity" => "virtual gravity",
        other => other,
    }
}

/// Draws the lines for `sim` under `controller`, noting how much steeper the
/// slope is drawn when it is exaggerated; returns their bottom, px.
pub fn draw_caption(
    painter: &Painter,
    rect: Rect,
    sim: &WalkerSim,
    controller: &str,
    slope_drawn_factor: Option<f64>,
) -> f32 {
    let p = sim.params();
    let narrow = rect.width() < NARROW_PX;
    let (big, small) = if narrow { (13.0, 11.0) } else { (16.0, 13.0) };
    let (gap, slope) = if narrow {
        (" · ", "γ")
    } else {
        ("    ", "slope γ")
    };
    let wrap = (rect.width() - 20.0).max(40.0);
    let left = rect.left() + 10.0;
    let mut y = rect.top() + 8.0;
    let clock = format!("t = {:.2} s", sim.time());
    let rest = format!(
        "{gap}steps: {}{gap}{}",
        sim.steps(),
        controller_words(controller)
    );
    y += draw_clock_line(painter, egui::pos2(left, y), wrap, &clock, rest, big) + 2.0;
    let mut lines = vec![(
        format!(
            "{slope} = {:.4} rad{gap}m_f = {:.4} kg",
            p.slope, p.foot_mass
        ),
        small,
        Color32::GRAY,
    )];
    if let Some(factor) = slope_drawn_factor {
        lines.push((format!("slope drawn ×{factor:.0}"), small, SLOPE_NOTE));
    }
    if sim.push_pending() {
        lines.push(("push on the next stride".to_owned(), small + 1.0, PUSH_NOTE));
    }
    for (text, size, color) in lines {
        let galley = painter.layout(text, FontId::proportional(size), color, wrap);
        let h = galley.size().y;
        painter.galley(egui::pos2(left, y), galley, color);
        y += h + 2.0;
    }
    if !narrow {
        draw_gravity(painter, rect, rect.top() + 4.0);
    }
    y
}

/// The clock (a [`FigureText`]: never shaped anew as it runs), then `rest`
/// after it; returns the height, px.
fn draw_clock_line(
    painter: &Painter,
    at: egui::Pos2,
    wrap: f32,
    clock: &str,
    rest: String,
    size: f32,
) -> f32 {
    let color = Color32::LIGHT_GRAY;
    let font = FontId::proportional(size);
    let clock = FigureText::new(painter, clock, &font, color);
    let clock_w = clock.size.x;
    let rest = painter.layout(rest, font, color, (wrap - clock_w).max(20.0));
    let h = clock.size.y.max(rest.size().y);
    clock.paint(painter, at);
    painter.galley(at + vec2(clock_w, 0.0), rest, color);
    h
}

/// A small "g" arrow straight down in the top right: the slope is tilted against it.
fn draw_gravity(painter: &Painter, rect: Rect, top: f32) {
    let x = rect.right() - 22.0;
    let (a, b) = (egui::pos2(x, top + 6.0), egui::pos2(x, top + 40.0));
    let stroke = Stroke::new(2.0, Color32::GRAY);
    painter.line_segment([a, b], stroke);
    painter.line_segment([b, b + vec2(-5.0, -8.0)], stroke);
    painter.line_segment([b, b + vec2(5.0, -8.0)], stroke);
    painter.text(
        a + vec2(-8.0, 10.0),
        Align2::RIGHT_CENTER,
        "g",
        FontId::proportional(14.0),
        Color32::GRAY,
    );
}
