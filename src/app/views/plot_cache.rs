//! `PlotCache`: a plot drawn once and repainted from its shapes while what it
//! shows stays the same, with only its moving parts (the walker's trail, the
//! time cursor) painted anew each frame. egui_plot lays out its axes, ticks
//! and items every frame; for a plot whose data changes once a stride (or
//! once an overlay) that is most of its cost. egui has no such cache of its
//! own, so this keeps the shapes the plot added to its layer.
//!
//! Only for plots that react to hovering alone: while the pointer is over
//! one it is drawn whole, as before, so its tooltips and highlights work.

use std::hash::{Hash, Hasher};
use std::sync::Arc;

use egui::epaint::ClippedShape;
use egui::{Color32, FontId, Galley, Rect, Sense, Ui};
use egui_plot::{PlotResponse, PlotTransform};

/// The last drawing of one plot, without its moving parts.
#[derive(Clone, Debug, Default)]
pub struct PlotCache {
    key: Option<u64>,
    rect: Option<Rect>,
    shapes: Vec<ClippedShape>,
    transform: Option<PlotTransform>,
    /// True once two drawings in a row had the same key and plot frame:
    /// egui_plot sizes its axes by the tick labels of the drawing before, so
    /// only then is the drawing settled enough to repaint.
    settled: bool,
    /// A galley laid out every frame: egui hands out the same one until it
    /// drops its laid-out text (a new font atlas), which makes the cached
    /// text shapes stale.
    probe: Option<Arc<Galley>>,
}

/// How a [`PlotCache`] drew its plot this frame.
pub enum Drawn {
    /// Whole, moving parts included (the pointer is over it).
    Whole,
    /// Without its moving parts, anew or from the cache: paint them with
    /// this transform.
    Still(PlotTransform),
}

/// A key for what a plot shows: hash the data into it.
pub fn key_of(feed: impl FnOnce(&mut std::hash::DefaultHasher)) -> u64 {
    let mut h = std::hash::DefaultHasher::new();
    feed(&mut h);
    h.finish()
}

/// Feeds `xs` to `h` bit for bit.
pub fn hash_f64s(h: &mut impl Hasher, xs: impl IntoIterator<Item = f64>) {
    for x in xs {
        x.to_bits().hash(h);
    }
}

impl PlotCache {
    /// Draws a plot with `show(ui, whole)`: whole (moving parts too) while
    /// the pointer is over it; otherwise without them, from the cache when
    /// `key` (what it shows), its place, the screen scale and the theme are
    /// unchanged.
    pub fn show_ui(
        &mut self,
        ui: &mut Ui,
        key: u64,
        show: impl FnOnce(&mut Ui, bool) -> PlotResponse<()>,
    ) -> Drawn {
        let probe =
            (ui.painter()).layout_no_wrap("0".to_owned(), FontId::monospace(8.0), Color32::WHITE);
        if !self.probe.as_ref().is_some_and(|p| Arc::ptr_eq(p, &probe)) {
            self.key = None;
        }
        self.probe = Some(probe);
        let hovered = (self.rect.zip(ui.ctx().pointer_hover_pos()))
            .is_some_and(|(r, p)| r.expand(2.0).contains(p));
        let key = key_of(|h| {
            // The theme too: the shapes keep the colours they were drawn in.
            (key, ui.visuals().dark_mode).hash(h);
            hash_f64s(
                h,
                [
                    ui.cursor().min.x,
                    ui.cursor().min.y,
                    ui.available_width(),
                    ui.ctx().pixels_per_point(),
                ]
                .map(f64::from),
            );
        });
        if hovered {
            self.key = None;
            self.rect = Some(ui.scope(|ui| show(ui, true)).response.rect);
            return Drawn::Whole;
        }
        if let (true, Some(k), Some(rect), Some(t)) =
            (self.settled, self.key, self.rect, self.transform)
            && k == key
        {
            ui.allocate_rect(rect, Sense::hover());
            let layer = ui.layer_id();
            ui.ctx().graphics_mut(|g| {
                let list = g.entry(layer);
                for s in &self.shapes {
                    list.add(s.clip_rect, s.shape.clone());
                }
            });
            return Drawn::Still(t);
        }
        let layer = ui.layer_id();
        let start = ui
            .ctx()
            .graphics(|g| g.get(layer).map_or(0, |l| l.next_idx().0));
        // The scope's rectangle holds the axes too, which the plot's own response does not.
        let shown = ui.scope(|ui| show(ui, false));
        self.shapes.clear();
        ui.ctx().graphics(|g| {
            if let Some(list) = g.get(layer) {
                self.shapes.extend(list.all_entries().skip(start).cloned());
            }
        });
        let frame = *shown.inner.transform.frame();
        self.settled = self.key == Some(key) && self.transform.is_some_and(|t| *t.frame() == frame);
        self.key = Some(key);
        self.rect = Some(shown.response.rect);
        self.transform = Some(shown.inner.transform);
        Drawn::Still(shown.inner.transform)
    }
}
