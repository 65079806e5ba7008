//! Pinch to zoom on a touch screen (WCAG 1.4.4): the browser cannot zoom a
//! page whose canvas takes every touch (eframe cancels their defaults so a
//! drag moves a slider, not the page), so a two-finger pinch sets egui's
//! zoom factor instead, as the browser's own zoom would: the layout reflows
//! at the new size. Capped so the page keeps at least [`MIN_WIDTH_POINTS`]
//! of width, the narrowest it lays out in one column; never below 1 (the
//! browser's zoom). Ctrl+wheel and a trackpad's pinch go to the browser's
//! zoom instead (`web/`).

/// The narrowest layout, points (320 CSS px: WCAG 1.4.10's reflow width).
pub const MIN_WIDTH_POINTS: f32 = 320.0;

/// The zoom factor after a pinch by `pinch` (the ratio of the fingers'
/// spread to the last frame's) from `zoom`, on a page `width_at_1` points
/// wide at zoom factor 1.
pub fn pinched(zoom: f32, pinch: f32, width_at_1: f32) -> f32 {
    let max = (width_at_1 / MIN_WIDTH_POINTS).max(1.0);
    let next = zoom * pinch;
    if next.is_finite() {
        next.clamp(1.0, max)
    } else {
        zoom.clamp(1.0, max)
    }
}

/// The pinch across frames: egui measures the fingers' spread in points,
/// which shrink as the zoom grows, so its ratio is corrected by the zoom's
/// own change since the last frame to the fingers' spread on the screen.
#[derive(Clone, Copy, Debug, Default)]
pub struct PinchZoom {
    /// The zoom factor of the last frame (0 before the first).
    last_zoom: f32,
}

impl PinchZoom {
    /// Applies this frame's two-finger pinch, if any, to `ctx`'s zoom factor.
    pub fn frame(&mut self, ctx: &egui::Context) {
        let zoom = ctx.zoom_factor();
        let last = std::mem::replace(&mut self.last_zoom, zoom);
        let Some(touch) = ctx.multi_touch() else {
            return;
        };
        let on_screen = touch.zoom_delta * if last > 0.0 { zoom / last } else { 1.0 };
        if on_screen == 1.0 {
            return;
        }
        let width_at_1 = ctx.content_rect().width() * zoom;
        let next = pinched(zoom, on_screen, width_at_1);
        if next != zoom {
            ctx.set_zoom_factor(next);
        }
    }
}
