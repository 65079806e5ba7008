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

/// The pinch across frames, from the fingers' positions on the screen.
/// eframe's web runner gives each touch in points at the zoom factor of its
/// moment, and a touch that did not move keeps its old points, so egui's own
/// `zoom_delta` (a ratio of spreads in points) mixes two zoom factors and
/// made the zoom jump back and forth. Here each touch is kept in screen
/// units (points × the zoom it was given at), and the zoom is the gesture's
/// start zoom times the spread's growth since its start.
#[derive(Clone, Debug, Default)]
pub struct PinchZoom {
    /// The touches down, by id: their positions in screen units (CSS px).
    touches: std::collections::BTreeMap<u64, egui::Pos2>,
    /// The zoom factor egui showed in the last frame (0 before the first):
    /// the one the events since were converted with, as egui applies a zoom
    /// set in a frame only when the next one begins.
    last_zoom: f32,
    /// The gesture's zoom factor and fingers' spread (CSS px) at its start
    /// (when the set of fingers last changed); `None` with fewer than two.
    start: Option<(f32, f32)>,
}

impl PinchZoom {
    /// Applies this frame's two-finger pinch, if any, to `ctx`'s zoom factor.
    pub fn frame(&mut self, ctx: &egui::Context) {
        let zoom = ctx.zoom_factor();
        let given_at = std::mem::replace(&mut self.last_zoom, zoom);
        let given_at = if given_at > 0.0 { given_at } else { zoom };
        let changed = ctx.input(|i| self.take_touches(&i.raw.events, given_at));
        let Some(spread) = self.spread() else {
            self.start = None;
            return;
        };
        if changed || self.start.is_none() {
            self.start = Some((zoom, spread));
            return;
        }
        let Some((start_zoom, start_spread)) = self.start else {
            return;
        };
        let width_at_1 = ctx.content_rect().width() * zoom;
        let next = pinched(start_zoom, spread / start_spread, width_at_1);
        if next != zoom {
            ctx.set_zoom_factor(next);
        }
    }

    /// Takes this frame's touch events, given in points at `zoom`; true if a
    /// finger went down or up.
    fn take_touches(&mut self, events: &[egui::Event], zoom: f32) -> bool {
        let mut changed = false;
        for event in events {
            if let egui::Event::Touch { id, phase, pos, .. } = event {
                let on_screen = (pos.to_vec2() * zoom).to_pos2();
                match phase {
                    egui::TouchPhase::Start => {
                        self.touches.insert(id.0, on_screen);
                        changed = true;
                    }
                    egui::TouchPhase::Move => {
                        if let Some(p) = self.touches.get_mut(&id.0) {
                            *p = on_screen;
                        }
                    }
                    egui::TouchPhase::End | egui::TouchPhase::Cancel => {
                        changed |= self.touches.remove(&id.0).is_some();
                    }
                }
            }
        }
        changed
    }

    /// The mean distance of the fingers from their centre, CSS px; `None`
    /// with fewer than two fingers or all on one spot.
    fn spread(&self) -> Option<f32> {
        let n = self.touches.len();
        if n < 2 {
            return None;
        }
        let centre = self
            .touches
            .values()
            .fold(egui::Vec2::ZERO, |a, p| a + p.to_vec2())
            / n as f32;
        let spread = self
            .touches
            .values()
            .map(|p| (p.to_vec2() - centre).length())
            .sum::<f32>()
            / n as f32;
        (spread > 0.0 && spread.is_finite()).then_some(spread)
    }
}
