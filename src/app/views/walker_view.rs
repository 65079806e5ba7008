//! The walker panel, drawn for teaching: the slope at its angle (optionally
//! exaggerated), footprints, legs and point masses to scale, the angles θ and
//! φ, a flash at each heel strike, and a fall in words.
//!
//! Frames: the core's slope frame (x along the slope, downhill positive, y
//! along its normal) is rotated by the drawn slope into the world frame (y
//! up), `world_from_slope`; the world is mapped to pixels following the hip,
//! `screen_from_world`. Positions come from the core's kinematics (B-5). The
//! slope drawn is the one the shown stride ran on (a change applies from the
//! next stride, so a fallen walker stays on the slope it fell on), and the
//! legs are drawn only down to the ground: a falling walker's leg, or the
//! swing foot passing the ground at mid-stance, stops where it meets it.

use egui::{Color32, FontId, Galley, Painter, Pos2, Rect, Sense, Shape, Stroke, Ui, vec2};
use glam::{DAffine2, DVec2};
use std::sync::Arc;

use super::angle_marks::draw_angle_marks;
use super::theme::{srgb, variant};
use super::walker_caption::draw_caption;
use crate::app::palette::{Variant, ink, status_text, walker as figure};
use crate::app::walker::{WalkerSim, fall_words};
use crate::math;
use crate::model::kinematics::{self, HIP, STANCE_FOOT, SWING_FOOT};

/// How the walker is drawn (kept by the lead in the app state).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WalkerViewOptions {
    /// Mark θ (slope normal to stance leg) and φ (between the legs).
    pub mark_angles: bool,
    /// Draw the slope [`SLOPE_FACTOR`] times steeper (0.004 rad is invisible).
    pub exaggerate_slope: bool,
}

/// Drawn tilt per real slope angle with `exaggerate_slope`.
pub const SLOPE_FACTOR: f64 = 10.0;
/// Steepest drawn tilt, rad.
const MAX_DRAWN_SLOPE: f64 = 0.35;
/// The legs span this share of the view's height.
const LEG_SHARE: f64 = 0.5;
/// The ground under the hip, as a share of the height from the top.
const GROUND_SHARE: f32 = 0.8;
/// Playback seconds the heel-strike ring shows.
const FLASH_S: f64 = 0.2;
/// Hip circle radius in leg lengths, for m_h.
const HIP_RADIUS: f64 = 0.06;
/// Smallest drawn foot radius, px.
const MIN_FOOT_PX: f32 = 3.0;
/// Ground drawn this many leg lengths either side of the hip.
const GROUND_HALF_WIDTH: f64 = 8.0;

/// The view's colours in one theme (palettes [`figure`] and [`ink`]).
#[derive(Clone, Copy)]
struct Inks {
    background: Color32,
    earth: Color32,
    ground: Color32,
    stance: Color32,
    swing: Color32,
    hip: Color32,
    footprint: Color32,
    fell: Color32,
    flash: Color32,
    /// The hint under a fall.
    caption: Color32,
}

impl Inks {
    fn of(v: Variant) -> Self {
        let c = |s: crate::app::palette::Swatch| srgb(s.on(v));
        Self {
            background: c(ink::WALKER_BACKGROUND),
            earth: c(ink::EARTH),
            ground: c(ink::GROUND),
            stance: c(figure::STANCE),
            swing: c(figure::SWING),
            hip: c(figure::HIP),
            footprint: c(ink::FOOTPRINT),
            fell: c(status_text::PROBLEM),
            flash: c(ink::FLASH),
            caption: c(ink::CAPTION),
        }
    }
}

/// One frame's geometry in pixels.
struct Scene {
    screen_from_slope: DAffine2,
    /// Pixels per metre.
    scale: f64,
    /// Stance foot, hip and swing foot on screen.
    foot: Pos2,
    hip: Pos2,
    swing: Pos2,
    hip_r: f32,
    foot_r: f32,
    /// The hip's position along the slope, m.
    hip_x: f64,
    /// The ground under the hip on screen, px.
    ground_y: f32,
}

fn pos(v: DVec2) -> Pos2 {
    Pos2::new(v.x as f32, v.y as f32)
}

/// The drawn tilt of a slope of `slope` rad.
fn drawn_slope(slope: f64, options: WalkerViewOptions) -> f64 {
    if options.exaggerate_slope {
        (slope * SLOPE_FACTOR).clamp(-MAX_DRAWN_SLOPE, MAX_DRAWN_SLOPE)
    } else {
        slope
    }
}

/// The slope the shown stride ran on, rad.
fn stride_slope(sim: &WalkerSim) -> f64 {
    sim.stride().map_or(sim.params().slope, |s| s.slope)
}

/// Stance foot, hip and swing foot in the slope frame, m, kept above the
/// ground (y ≥ 0): a hip below it rests on it, and a leg reaching below it
/// ends where it meets it.
fn above_ground(points: [DVec2; 3], hip_radius: f64) -> [DVec2; 3] {
    let [foot, hip, swing] = points;
    let hip = DVec2::new(hip.x, hip.y.max(hip_radius));
    let stop = |end: DVec2| {
        if end.y >= 0.0 {
            return end;
        }
        let f = hip.y / (hip.y - end.y);
        hip + f * (end - hip)
    };
    [DVec2::new(foot.x, foot.y.max(0.0)), hip, stop(swing)]
}

/// The transforms of this frame: the hip followed, the legs [`LEG_SHARE`] of the height.
fn scene(rect: Rect, text_bottom: f32, sim: &WalkerSim, options: WalkerViewOptions) -> Scene {
    let p = sim.params();
    let state = sim.current_state();
    let rel = kinematics::positions(p, state.theta, state.phi);
    let on_slope =
        [STANCE_FOOT, HIP, SWING_FOOT].map(|k| DVec2::new(sim.stance_x() + rel[k][0], rel[k][1]));
    let legs = above_ground(on_slope, HIP_RADIUS * p.leg_length);
    // Indexed as the kinematics' points: stance foot, hip, swing foot.
    let slope_pt = |k: usize| legs[k];
    let world_from_slope = DAffine2::from_angle(-drawn_slope(stride_slope(sim), options));
    let ground_y = rect.top() + GROUND_SHARE * rect.height();
    // The legs take LEG_SHARE of the height, the hip stays under the text, a
    // leg lying flat from the hip (a fall) stays inside the width.
    let under_text = f64::from(ground_y - text_bottom - 20.0) / (1.0 + HIP_RADIUS);
    let fit = (LEG_SHARE * f64::from(rect.height()))
        .min(0.45 * f64::from(rect.width()))
        .min(under_text)
        .max(20.0);
    let scale = fit / p.leg_length;
    let origin = world_from_slope.transform_point2(DVec2::new(slope_pt(HIP).x, 0.0));
    let anchor = DVec2::new(f64::from(rect.center().x), f64::from(ground_y));
    let screen_from_world = DAffine2::from_translation(anchor)
        * DAffine2::from_scale(DVec2::new(scale, -scale))
        * DAffine2::from_translation(-origin);
    let screen_from_slope = screen_from_world * world_from_slope;
    let [foot, hip, swing] = [STANCE_FOOT, HIP, SWING_FOOT]
        .map(|k| pos(screen_from_slope.transform_point2(slope_pt(k))));
    let hip_r = (HIP_RADIUS * p.leg_length * scale) as f32;
    // Masses are positive (SwmParams::validate): radii as the cube root.
    let ratio = math::powf(p.foot_mass / p.hip_mass, 1.0 / 3.0);
    Scene {
        screen_from_slope,
        scale,
        foot,
        hip,
        swing,
        hip_r,
        foot_r: (hip_r * ratio as f32).max(MIN_FOOT_PX),
        hip_x: slope_pt(HIP).x,
        ground_y: anchor.y as f32,
    }
}

/// Draws the walker in the remaining space of `ui`; `controller` names it.
pub fn walker_ui(ui: &mut Ui, sim: &WalkerSim, controller: &str, options: WalkerViewOptions) {
    let size = ui.available_size().max(vec2(200.0, 160.0));
    let (rect, _) = ui.allocate_exact_size(size, Sense::hover());
    let painter = ui.painter_at(rect);
    let v = variant(ui);
    let inks = Inks::of(v);
    painter.rect_filled(rect, 0.0, inks.background);
    let slope = stride_slope(sim);
    let factor =
        (options.exaggerate_slope && slope != 0.0).then(|| drawn_slope(slope, options) / slope);
    let text_bottom = draw_caption(&painter, rect, sim, controller, factor, v);
    let s = scene(rect, text_bottom, sim, options);
    draw_ground(&painter, &s, sim, &inks);
    let marks = options.mark_angles.then(|| {
        let normal = s.screen_from_slope.transform_vector2(DVec2::Y);
        let leg_px = (s.scale * sim.params().leg_length) as f32;
        let legs = [s.foot, s.hip, s.swing];
        draw_angle_marks(&painter, legs, normal, leg_px, &sim.current_state(), v)
    });
    draw_body(&painter, &s, &inks);
    if let Some(t) = sim.time_since_heel_strike().filter(|t| *t < FLASH_S) {
        let f = (t / FLASH_S) as f32;
        let stroke = Stroke::new(3.0, inks.flash.gamma_multiply(1.0 - f));
        painter.circle_stroke(s.foot, s.foot_r + 6.0 + 26.0 * f, stroke);
    }
    let legs = Rect::from_points(&[s.foot, s.hip, s.swing]).expand(s.hip_r.max(s.foot_r) + 4.0);
    let body = marks.map_or(legs, |m| legs.union(m));
    banner(&painter, rect, sim, (body, s.ground_y, text_bottom), &inks);
}

/// The slope, the earth under it and the footprints.
fn draw_ground(painter: &Painter, s: &Scene, sim: &WalkerSim, inks: &Inks) {
    let p = sim.params();
    let half = GROUND_HALF_WIDTH * p.leg_length;
    let at = |x: f64, y: f64| pos(s.screen_from_slope.transform_point2(DVec2::new(x, y)));
    let (left, right) = (at(s.hip_x - half, 0.0), at(s.hip_x + half, 0.0));
    let deep = vec2(0.0, 4000.0);
    painter.add(Shape::convex_polygon(
        vec![left, right, right + deep, left + deep],
        inks.earth,
        Stroke::NONE,
    ));
    painter.line_segment([left, right], Stroke::new(2.0, inks.ground));
    let mark = 0.03 * p.leg_length;
    let below = -3.0 / s.scale;
    for fx in sim.footprints() {
        let seg = [at(fx - mark, below), at(fx + mark, below)];
        painter.line_segment(seg, Stroke::new(3.0, inks.footprint));
    }
}

/// Legs and point masses (hip mass to scale, feet by the cube root of m_f/m_h).
fn draw_body(painter: &Painter, s: &Scene, inks: &Inks) {
    let leg_px = (s.scale as f32 * 0.015).clamp(2.5, 7.0);
    painter.line_segment([s.foot, s.hip], Stroke::new(leg_px, inks.stance));
    painter.line_segment([s.hip, s.swing], Stroke::new(leg_px, inks.swing));
    painter.circle_filled(s.hip, s.hip_r, inks.hip);
    painter.circle_filled(s.foot, s.foot_r, inks.stance);
    painter.circle_filled(s.swing, s.foot_r, inks.swing);
}

/// The fall or error banner, wrapped to fit, where it covers neither the
/// walker's `body` nor the status lines above `text_bottom`: under the
/// ground at the hip (`ground_y`), else above the walker, else beside it.
fn banner(
    painter: &Painter,
    rect: Rect,
    sim: &WalkerSim,
    (body, ground_y, text_bottom): (Rect, f32, f32),
    inks: &Inks,
) {
    let text = match (sim.error(), sim.fallen()) {
        (Some(e), _) => format!("error: {e}"),
        (None, Some(reason)) => fall_words(reason),
        (None, None) => return,
    };
    let (size, small) = match rect.width() {
        w if w >= 700.0 => (24.0, 13.0),
        w if w >= 450.0 => (18.0, 12.0),
        _ => (14.0, 11.0),
    };
    let layout = |wrap: f32| {
        let wrap = wrap.max(60.0);
        let hint = "press “reset” (R) to start again".to_owned();
        (
            painter.layout(text.clone(), FontId::proportional(size), inks.fell, wrap),
            painter.layout(hint, FontId::proportional(small), inks.caption, wrap),
        )
    };
    let full = rect.width() - 40.0;
    let (left_room, right_room) = (body.left() - rect.left(), rect.right() - body.right());
    let side_x = if right_room >= left_room {
        0.5 * (body.right() + rect.right())
    } else {
        0.5 * (rect.left() + body.left())
    };
    let below = body.bottom().max(ground_y) + 18.0;
    let side = left_room.max(right_room) - 36.0;
    let places = [
        (Some(below), rect.center().x, full),
        (None, rect.center().x, full),
        (Some(text_bottom + 14.0), side_x, side),
    ];
    // The first clear place, else the one that hides least of the walker.
    let mut best: Option<(f32, Arc<Galley>, Arc<Galley>, Rect)> = None;
    for (top, x, wrap) in places {
        let (galley, hint) = layout(wrap);
        let w = galley.size().x.max(hint.size().x);
        let h = galley.size().y + 12.0 + hint.size().y;
        let top = top.unwrap_or(body.top() - 18.0 - h);
        let frame = Rect::from_min_size(egui::pos2(x - 0.5 * w, top), vec2(w, h)).expand(8.0);
        let hidden = frame.intersect(body).area().max(0.0);
        let outside = frame.area() - frame.intersect(rect).area().max(0.0);
        let over_text = (text_bottom - frame.top()).max(0.0) * frame.width();
        let cost = hidden + outside + over_text;
        if best.as_ref().is_none_or(|b| cost < b.0) {
            best = Some((cost, galley, hint, frame));
        }
        if cost <= 0.0 {
            break;
        }
    }
    if let Some((_, galley, hint, frame)) = best {
        draw_banner(painter, (galley, hint), frame, inks);
    }
}

/// The banner in its `frame`: the reason, and the hint under it.
fn draw_banner(
    painter: &Painter,
    (galley, hint): (Arc<Galley>, Arc<Galley>),
    frame: Rect,
    inks: &Inks,
) {
    painter.rect_filled(frame, 4.0, inks.background.gamma_multiply(0.9));
    let border = Stroke::new(2.0, inks.fell);
    painter.rect_stroke(frame, 4.0, border, egui::StrokeKind::Inside);
    let inner = frame.shrink(8.0);
    let x = |g: &Galley| inner.center().x - 0.5 * g.size().x;
    let hint_top = inner.top() + galley.size().y + 12.0;
    painter.galley(egui::pos2(x(&galley), inner.top()), galley, inks.fell);
    painter.galley(egui::pos2(x(&hint), hint_top), hint, inks.caption);
}
