//! The walker panel: the tilted ground, footprints, legs, point masses, and
//! the time, step and fall overlays, drawn with egui's `Painter`.
//!
//! Coordinates: the core's slope frame (x along the slope, downhill positive;
//! y along the slope normal) is rotated by the slope into the world frame
//! (y up), which [`ScreenFromWorld`] maps to pixels.

use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Stroke, Ui, vec2};

use crate::app::walker::{WalkerSim, fall_words};
use crate::math;
use crate::model::kinematics::{self, HIP, SWING_FOOT};

/// Hip circle radius in leg lengths, for m_h.
const HIP_RADIUS: f64 = 0.06;
/// Smallest drawn foot radius, px.
const MIN_FOOT_PX: f32 = 1.5;
/// Ground drawn this many leg lengths either side of the hip.
const GROUND_HALF_WIDTH: f64 = 6.0;

const GROUND: Color32 = Color32::from_rgb(120, 110, 90);
const STANCE: Color32 = Color32::from_rgb(230, 230, 230);
const SWING: Color32 = Color32::from_rgb(120, 180, 255);
const HIP_FILL: Color32 = Color32::from_rgb(255, 190, 80);
const FOOTPRINT: Color32 = Color32::from_rgb(170, 150, 110);
const FELL: Color32 = Color32::from_rgb(255, 80, 80);

/// World (m, y up) → screen (px, y down), centred on a world point.
#[derive(Clone, Copy, Debug)]
pub struct ScreenFromWorld {
    /// World point drawn at `anchor`.
    pub origin: [f64; 2],
    /// Screen position of `origin`.
    pub anchor: Pos2,
    /// Pixels per metre.
    pub scale: f32,
}

impl ScreenFromWorld {
    /// The screen position of world point `p`.
    pub fn apply(&self, p: [f64; 2]) -> Pos2 {
        Pos2::new(
            self.anchor.x + ((p[0] - self.origin[0]) as f32) * self.scale,
            self.anchor.y - ((p[1] - self.origin[1]) as f32) * self.scale,
        )
    }
}

/// Slope frame → world frame: a rotation by −γ (downhill to the right).
pub fn world_from_slope(slope: f64, p: [f64; 2]) -> [f64; 2] {
    let (s, c) = math::sin_cos(slope);
    [p[0] * c + p[1] * s, -p[0] * s + p[1] * c]
}

/// Draws the walker in the remaining space of `ui`.
pub fn walker_ui(ui: &mut Ui, sim: &WalkerSim, mode: &str) {
    let size = ui.available_size().max(vec2(200.0, 160.0));
    let (rect, _) = ui.allocate_exact_size(size, Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 0.0, Color32::from_rgb(24, 26, 30));

    let p = *sim.params();
    let state = sim.current_state();
    let stance_x = sim.stance_x();
    let rel = kinematics::positions(&p, state.theta, state.phi);
    let slope_pt = |q: [f64; 2]| world_from_slope(p.slope, [q[0] + stance_x, q[1]]);
    let hip_x = stance_x + rel[HIP][0];

    let scale = (rect.height() * 0.45 / p.leg_length as f32).min(rect.width() * 0.3);
    let t = ScreenFromWorld {
        origin: world_from_slope(p.slope, [hip_x, 0.0]),
        anchor: Pos2::new(rect.center().x, rect.top() + rect.height() * 0.78),
        scale,
    };

    // Ground and footprints.
    let half = GROUND_HALF_WIDTH * p.leg_length;
    let ground = [hip_x - half, hip_x + half].map(|x| t.apply(world_from_slope(p.slope, [x, 0.0])));
    painter.line_segment(ground, Stroke::new(2.0, GROUND));
    for fx in sim.footprints() {
        let a = t.apply(world_from_slope(p.slope, [fx - 0.03, 0.0]));
        let b = t.apply(world_from_slope(p.slope, [fx + 0.03, 0.0]));
        painter.line_segment(
            [a + vec2(0.0, 3.0), b + vec2(0.0, 3.0)],
            Stroke::new(3.0, FOOTPRINT),
        );
    }

    // Legs and masses.
    let [foot, hip, swing] = [0, HIP, SWING_FOOT].map(|k| t.apply(slope_pt(rel[k].to_array())));
    let leg_px = (scale * 0.012).clamp(2.0, 5.0);
    painter.line_segment([foot, hip], Stroke::new(leg_px, STANCE));
    painter.line_segment([hip, swing], Stroke::new(leg_px, SWING));
    let hip_r = (HIP_RADIUS * p.leg_length) as f32 * scale;
    let ratio = if p.hip_mass > 0.0 {
        math::powf(p.foot_mass.max(0.0) / p.hip_mass, 1.0 / 3.0)
    } else {
        0.0
    };
    let foot_r = (hip_r * ratio as f32).max(MIN_FOOT_PX);
    painter.circle_filled(hip, hip_r, HIP_FILL);
    painter.circle_filled(foot, foot_r, STANCE);
    painter.circle_filled(swing, foot_r, SWING);

    // The walker, and the ground with its tilt across the panel: the banner avoids both.
    let body = Rect::from_points(&[foot, hip, swing]).expand(hip_r.max(foot_r) + 4.0);
    let ground_y = t.anchor.y + (p.slope.abs() as f32) * 0.5 * rect.width() + 6.0;
    overlay_text(&painter, rect, sim, mode);
    banner(&painter, rect, sim, body, ground_y);
}

fn overlay_text(painter: &egui::Painter, rect: Rect, sim: &WalkerSim, mode: &str) {
    let text = format!(
        "t = {:.2} s    steps: {}    {}",
        sim.time(),
        sim.steps(),
        mode
    );
    painter.text(
        rect.left_top() + vec2(10.0, 8.0),
        Align2::LEFT_TOP,
        text,
        FontId::proportional(16.0),
        Color32::LIGHT_GRAY,
    );
    let p = sim.params();
    painter.text(
        rect.left_top() + vec2(10.0, 30.0),
        Align2::LEFT_TOP,
        format!(
            "slope γ = {:.4} rad    m_f = {:.4} kg",
            p.slope, p.foot_mass
        ),
        FontId::proportional(13.0),
        Color32::GRAY,
    );
    if sim.push_pending() {
        painter.text(
            rect.right_top() + vec2(-10.0, 8.0),
            Align2::RIGHT_TOP,
            "push on the next stride",
            FontId::proportional(14.0),
            HIP_FILL,
        );
    }
}

/// The fall or error banner: under the ground and the walker's `body` if
/// there is room, else above the walker, else in the top right corner.
fn banner(painter: &egui::Painter, rect: Rect, sim: &WalkerSim, body: Rect, ground_y: f32) {
    let text = match (sim.error(), sim.fallen()) {
        (Some(e), _) => format!("error: {e}"),
        (None, Some(reason)) => fall_words(reason),
        (None, None) => return,
    };
    // Banner box and hint line, px; the top lines of text end above `text_bottom`.
    const HEIGHT: f32 = 80.0;
    let text_bottom = rect.top() + 56.0;
    let below = body.bottom().max(ground_y) + 14.0;
    let (pos, align) = if below + HEIGHT <= rect.bottom() {
        (egui::pos2(rect.center().x, below), Align2::CENTER_TOP)
    } else if body.top() - 10.0 - HEIGHT >= text_bottom {
        let top = body.top() - 10.0 - HEIGHT;
        (egui::pos2(rect.center().x, top + 8.0), Align2::CENTER_TOP)
    } else {
        (
            egui::pos2(rect.right() - 20.0, text_bottom),
            Align2::RIGHT_TOP,
        )
    };
    let r = painter.text(pos, align, &text, FontId::proportional(26.0), FELL);
    painter.rect_stroke(
        r.expand(8.0),
        4.0,
        Stroke::new(2.0, FELL),
        egui::StrokeKind::Outside,
    );
    painter.text(
        r.center_bottom() + vec2(0.0, 16.0),
        Align2::CENTER_TOP,
        "press “reset walker” to start again",
        FontId::proportional(14.0),
        Color32::LIGHT_GRAY,
    );
}
