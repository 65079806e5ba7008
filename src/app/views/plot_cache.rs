//! `PlotCache`: a plot drawn once and repainted from its shapes while what it
//! shows stays the same, with only its moving parts (the walker's trail, the
//! time cursor) painted anew each frame. egui_plot lays out its axes, ticks
//! and items every frame; for a plot whose data changes once a stride (or
//! once an overlay) that is most of its cost. egui has no such cache of its
//! own, so this keeps the shapes the plot added to its layer.
//!
//! Only for plots that react to hovering alone: while the pointer is over
//! one it is drawn whole, as before, so its tooltips and highlights work.
//!
//! The plots take turns ([`Turns`]): a frame redraws at most one plot
//! whose data changed, the one waiting longest; the others repaint their
//! last drawing until their turn. On a slow machine, where every frame
//! brings new data to every plot, a frame then lays out one plot instead of
//! all of them; at 60 frames a second a plot is at most a few frames late.
//! A plot that moved, resized or changed theme is redrawn at once.

use std::hash::{Hash, Hasher};
use std::sync::Arc;

use egui::epaint::ClippedShape;
use egui::{Color32, FontId, Galley, Rect, Sense, Ui};
use egui_plot::{PlotResponse, PlotTransform};

/// The last drawing of one plot, without its moving parts.
#[derive(Clone, Debug, Default)]
pub struct PlotCache {
    key: Option<u64>,
    /// Where and how the cached drawing was drawn (its place, size, scale, theme).
    place: Option<u64>,
    /// The pass since which the cached drawing is out of date.
    waiting_since: Option<u64>,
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
    /// unchanged, or when only `key` changed and it is not this plot's turn
    /// to be redrawn ([`Turns`]).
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
        let place = key_of(|h| {
            // The theme too: the shapes keep the colours they were drawn in.
            ui.visuals().dark_mode.hash(h);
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
        let key = key_of(|h| (key, place).hash(h));
        if hovered {
            self.key = None;
            self.waiting_since = None;
            self.rect = Some(ui.scope(|ui| show(ui, true)).response.rect);
            return Drawn::Whole;
        }
        let up_to_date = self.settled && self.key == Some(key);
        let pass = ui.ctx().cumulative_pass_nr();
        let replay = match (self.key, self.place == Some(place)) {
            (Some(_), true) if !up_to_date => {
                let since = *self.waiting_since.get_or_insert(pass);
                !Turns::take(ui.ctx(), pass, since)
            }
            (Some(_), _) => up_to_date,
            (None, _) => false,
        };
        if let (true, Some(rect), Some(t)) = (replay, self.rect, self.transform) {
            if !up_to_date {
                ui.ctx().request_repaint();
            }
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
        self.redraw_ui(ui, key, place, show)
    }

    /// Draws the plot anew, without its moving parts, and keeps its shapes.
    fn redraw_ui(
        &mut self,
        ui: &mut Ui,
        key: u64,
        place: u64,
        show: impl FnOnce(&mut Ui, bool) -> PlotResponse<()>,
    ) -> Drawn {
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
        if !self.settled {
            // The next drawing, with these axes, is the settled one.
            ui.ctx().request_repaint();
        }
        self.key = Some(key);
        self.place = Some(place);
        self.waiting_since = None;
        self.rect = Some(shown.response.rect);
        self.transform = Some(shown.inner.transform);
        Drawn::Still(shown.inner.transform)
    }
}

/// Which out-of-date plot may be redrawn in this pass: one a pass, the one
/// out of date since the earliest pass among those that waited in the pass
/// before (so none waits for ever), or any that waited [`MOST_PASSES_LATE`].
#[derive(Clone, Debug, Default)]
pub struct Turns {
    pass: u64,
    taken: bool,
    /// The earliest pass a plot that waited in this pass has waited since.
    earliest_now: Option<u64>,
    /// The same, of the pass before.
    earliest_before: Option<u64>,
}

/// A plot is redrawn at the latest this many passes after its data changed.
pub const MOST_PASSES_LATE: u64 = 8;

impl Turns {
    /// True if the plot out of date since pass `since` is redrawn in `pass`
    /// (then no other is, unless it waited [`MOST_PASSES_LATE`]).
    pub fn next(&mut self, pass: u64, since: u64) -> bool {
        if pass != self.pass {
            self.earliest_before = self.earliest_now.take();
            self.taken = false;
            self.pass = pass;
        }
        let overdue = pass.saturating_sub(since) >= MOST_PASSES_LATE;
        let first = self.earliest_before.is_none_or(|e| since <= e);
        let turn = overdue || (!self.taken && first);
        if turn {
            self.taken = true;
        } else {
            self.earliest_now = Some(self.earliest_now.map_or(since, |e| e.min(since)));
        }
        turn
    }

    /// [`Turns::next`] on `ctx`'s turns.
    fn take(ctx: &egui::Context, pass: u64, since: u64) -> bool {
        let id = egui::Id::unique("lcl_plot_turns");
        ctx.data_mut(|d| d.get_temp_mut_or_default::<Self>(id).next(pass, since))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Which of `waiting` (each plot's first out-of-date pass) are redrawn in `pass`.
    fn redrawn(t: &mut Turns, pass: u64, waiting: &[u64]) -> Vec<usize> {
        (waiting.iter().enumerate())
            .filter(|(_, since)| t.next(pass, **since))
            .map(|(i, _)| i)
            .collect()
    }

    #[test]
    fn one_plot_a_pass_the_longest_waiting_first() {
        let mut t = Turns::default();
        // Four plots out of date since pass 1: the first takes pass 1.
        assert_eq!(redrawn(&mut t, 1, &[1, 1, 1, 1]), [0]);
        // Plot 0 changes again at once; the others waited since 1 and go first, in turn.
        assert_eq!(redrawn(&mut t, 2, &[2, 1, 1, 1]), [1]);
        assert_eq!(redrawn(&mut t, 3, &[2, 3, 1, 1]), [2]);
        assert_eq!(redrawn(&mut t, 4, &[2, 3, 4, 1]), [3]);
        assert_eq!(redrawn(&mut t, 5, &[2, 3, 4, 5]), [0]);
    }

    #[test]
    fn a_plot_waits_at_most_most_passes_late() {
        let mut t = Turns::default();
        let late = MOST_PASSES_LATE;
        // Two plots out of date since pass 0: one a pass, until both are overdue.
        assert_eq!(redrawn(&mut t, late - 1, &[0, 0]), [0]);
        assert_eq!(redrawn(&mut t, late, &[0, 0]), [0, 1], "both: both overdue");
    }
}
