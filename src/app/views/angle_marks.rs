//! The angles of the walker drawn on it for teaching: θ from the slope
//! normal to the stance leg, φ between the legs (thesis Fig. 1; docs/conventions.md
//! "Model"), as arcs with their names and values.

use egui::{Align2, Color32, FontId, Painter, Pos2, Rect, Shape, Stroke, Vec2, vec2};
use glam::DVec2;

use super::theme::srgb;
use crate::app::palette::{Variant, angle_marks, ink};
use crate::math;
use crate::model::State;

/// Shorter legs get angle names without values, px.
const VALUES_PX: f32 = 140.0;

/// θ from the slope normal to the stance leg (at the stance foot) and φ
/// between the legs (at the hip), as arcs with their values. `legs`: stance
/// foot, hip and swing foot on screen; `normal`: the slope normal on screen;
/// `leg`: the leg length, px; colours of `variant`. Returns the screen rect
/// the marks cover.
pub fn draw_angle_marks(
    painter: &Painter,
    legs: [Pos2; 3],
    normal: DVec2,
    leg: f32,
    state: &State,
    variant: Variant,
) -> Rect {
    let [foot, hip, swing] = legs;
    let [normal_ink, theta_ink, phi_ink] =
        [ink::NORMAL, angle_marks::THETA, angle_marks::PHI].map(|s| srgb(s.on(variant)));
    let dir = |a: Pos2, b: Pos2| DVec2::new(f64::from(b.x - a.x), f64::from(b.y - a.y));
    let normal = normal.normalize_or_zero();
    let tip = foot + vec2(normal.x as f32, normal.y as f32) * 0.62 * leg;
    let dashed = Shape::dashed_line(&[foot, tip], Stroke::new(1.5, normal_ink), 6.0, 4.0);
    painter.extend(dashed);
    let theta = AngleMark {
        centre: foot,
        from: normal,
        to: dir(foot, hip),
        radius: 0.3 * leg,
        color: theta_ink,
    };
    // A small walker gets the names only.
    let values = leg >= VALUES_PX;
    let name = |n: &str, v: f64| {
        if values {
            format!("{n} = {v:.2} rad")
        } else {
            n.to_owned()
        }
    };
    let a = theta.draw(painter, name("θ", state.theta));
    let phi = AngleMark {
        centre: hip,
        from: dir(hip, foot),
        to: dir(hip, swing),
        radius: 0.22 * leg,
        color: phi_ink,
    };
    let b = phi.draw(painter, name("φ", state.phi));
    Rect::from_points(&[foot, tip]).union(a).union(b)
}

/// An angle mark: an arc at `centre` from direction `from` to `to` (screen).
struct AngleMark {
    centre: Pos2,
    from: DVec2,
    to: DVec2,
    radius: f32,
    color: Color32,
}

impl AngleMark {
    /// Draws the arc and its label beside it (beyond `from` when the angle is
    /// too narrow to hold it); returns the rect of both.
    fn draw(&self, painter: &Painter, label: String) -> Rect {
        const CORNERS: usize = 24;
        /// Narrower angles put their label beyond `from`, rad.
        const NARROW: f64 = 0.7;
        let (a0, sweep) = (self.from.to_angle(), self.from.angle_to(self.to));
        if !(a0.is_finite() && sweep.is_finite()) {
            return Rect::from_center_size(self.centre, Vec2::ZERO);
        }
        let at = |a: f64, r: f32| self.centre + vec2(math::cos(a) as f32, math::sin(a) as f32) * r;
        let points = (0..=CORNERS)
            .map(|k| at(a0 + sweep * k as f64 / CORNERS as f64, self.radius))
            .collect();
        painter.add(Shape::line(points, Stroke::new(2.0, self.color)));
        let mid = if sweep.abs() >= NARROW {
            a0 + 0.5 * sweep
        } else {
            a0 - sweep.signum() * 0.5 * NARROW
        };
        let align = if math::cos(mid) >= 0.0 {
            Align2::LEFT_CENTER
        } else {
            Align2::RIGHT_CENTER
        };
        let galley = painter.layout_no_wrap(label, FontId::proportional(14.0), self.color);
        let mut anchor = at(mid, self.radius + 8.0);
        let clip = painter.clip_rect().shrink(4.0);
        let mut rect = align.anchor_size(anchor, galley.size());
        if rect.right() > clip.right() || rect.left() < clip.left() {
            // Mirror it to the other side of the centre, where there is room.
            anchor.x = 2.0 * self.centre.x - anchor.x;
            rect = align.flipped_x().anchor_size(anchor, galley.size());
        }
        painter.galley(rect.min, galley, self.color);
        Rect::from_center_size(self.centre, Vec2::splat(2.0 * self.radius)).union(rect)
    }
}
