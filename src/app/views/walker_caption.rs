//! The walker view's status lines in its top left (time, steps, controller,
//! slope and foot mass, notes) and the gravity arrow in its top right.
//!
//! The clock changes every frame: it is a [`FigureText`], so neither it nor
//! the rest of its line is laid out anew as it runs.

use egui::{Align2, Color32, FontId, Painter, Rect, Stroke, vec2};

use super::figure_text::FigureText;
use super::theme::srgb;
use crate::app::palette::{Variant, angle_marks, ink, status_text};
use crate::app::walker::WalkerSim;

/// Narrower views get smaller text and no gravity arrow, px.
pub const NARROW_PX: f32 = 600.0;

/// The controller's name in words (the status' short names are jargon).
fn controller_words(name: &str) -> &str {
    match name {
        "pf" => "potential-field controller",
        "unconstrained" => "unconstrained controller",
        "virtual-gravity" => "virtual gravity",
        other => other,
    }
}

/// Draws the lines for `sim` under `controller` in `variant`'s colours,
/// noting how much steeper the slope is drawn when it is exaggerated (in
/// θ's colour, as it is the slope's angle) and a push to come (as a task to
/// do); returns their bottom, px.
pub fn draw_caption(
    painter: &Painter,
    rect: Rect,
    sim: &WalkerSim,
    controller: &str,
    slope_drawn_factor: Option<f64>,
    variant: Variant,
) -> f32 {
    let [caption, weak, slope_note, push_note] = [
        ink::CAPTION,
        ink::CAPTION_WEAK,
        angle_marks::THETA,
        status_text::TO_DO,
    ]
    .map(|s| srgb(s.on(variant)));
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
    let at = egui::pos2(left, y);
    y += draw_clock_line(painter, (at, wrap), &clock, rest, (big, caption)) + 2.0;
    let mut lines = vec![(
        format!(
            "{slope} = {:.4} rad{gap}m_f = {:.4} kg",
            p.slope, p.foot_mass
        ),
        small,
        weak,
    )];
    if let Some(factor) = slope_drawn_factor {
        lines.push((format!("slope drawn ×{factor:.0}"), small, slope_note));
    }
    if sim.push_pending() {
        lines.push(("push on the next stride".to_owned(), small + 1.0, push_note));
    }
    for (text, size, color) in lines {
        let galley = painter.layout(text, FontId::proportional(size), color, wrap);
        let h = galley.size().y;
        painter.galley(egui::pos2(left, y), galley, color);
        y += h + 2.0;
    }
    if !narrow {
        draw_gravity(painter, rect, rect.top() + 4.0, weak);
    }
    y
}

/// The clock (a [`FigureText`]: never shaped anew as it runs), then `rest`
/// after it, at `at` wrapped to `wrap` px, in `size` px and `color`;
/// returns the height, px.
fn draw_clock_line(
    painter: &Painter,
    (at, wrap): (egui::Pos2, f32),
    clock: &str,
    rest: String,
    (size, color): (f32, Color32),
) -> f32 {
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
fn draw_gravity(painter: &Painter, rect: Rect, top: f32, color: Color32) {
    let x = rect.right() - 22.0;
    let (a, b) = (egui::pos2(x, top + 6.0), egui::pos2(x, top + 40.0));
    let stroke = Stroke::new(2.0, color);
    painter.line_segment([a, b], stroke);
    painter.line_segment([b, b + vec2(-5.0, -8.0)], stroke);
    painter.line_segment([b, b + vec2(5.0, -8.0)], stroke);
    painter.text(
        a + vec2(-8.0, 10.0),
        Align2::RIGHT_CENTER,
        "g",
        FontId::proportional(14.0),
        color,
    );
}
