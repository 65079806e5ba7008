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
//!
//! In a calm frame (no input for a while, `super::still::StillFrame`) a
//! plot is redrawn for new data at most every [`CALM_REDRAW_S`]: a learning
//! curve that gains a point every frame is then redrawn once a second, not
//! every frame. While the student acts, new data shows as soon as its turn
//! comes.

use std::hash::{Hash, Hasher};

use egui::{Rect, Ui};
use egui_plot::{PlotResponse, PlotTransform};

use super::axis_extent::LabelExtent;
use super::painted::Painted;
use super::plot_turns::{Turn, Turns};

/// The last drawing of one plot, without its moving parts.
#[derive(Clone, Debug, Default)]
pub struct PlotCache {
    key: Option<u64>,
    /// The [`PlotKey::urgent`] of the cached drawing.
    urgent: u64,
    /// Where and how the cached drawing was drawn (its place, size, scale, theme).
    place: Option<u64>,
    /// The pass since which the cached drawing is out of date.
    waiting_since: Option<u64>,
    /// egui's time of the last drawing anew, s.
    drawn_s: f64,
    rect: Option<Rect>,
    /// Its shapes only: a touch on a plot repainted this way goes to what is
    /// under the plot (the page's pinch zoom), as on a plot drawn anew.
    painted: Painted,
    transform: Option<PlotTransform>,
    /// True if the last drawing's labels ask for the axis thickness the
    /// drawing before's asked for ([`LabelExtent`]): egui_plot sizes its
    /// axes by the labels of the drawing before, so only then may the
    /// drawing be repainted as it is; else it is drawn again (a
    /// [`Turn::Settle`]).
    settled: bool,
    /// The labels of the last drawing of this plot, if drawn by this cache.
    extent: Option<LabelExtent>,
}

/// How a [`PlotCache`] drew its plot this frame.
pub enum Drawn {
    /// Whole, moving parts included (the pointer is over it).
    Whole,
    /// Without its moving parts, anew or from the cache: paint them with
    /// this transform.
    Still(PlotTransform),
}

/// What a plot shows, hashed ([`key_of`]): `data` may wait for its turn
/// (and, in a calm frame, for [`CALM_REDRAW_S`]); a change of `urgent` is
/// drawn at once: a new texture (the old one is freed) or a new range (the
/// moving parts are painted, clipped, in the new one).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PlotKey {
    pub data: u64,
    pub urgent: u64,
}

impl From<u64> for PlotKey {
    fn from(data: u64) -> Self {
        Self { data, urgent: 0 }
    }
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
        key: impl Into<PlotKey>,
        show: impl FnOnce(&mut Ui, bool) -> PlotResponse<()>,
    ) -> Drawn {
        let key = key.into();
        if super::still::frame(ui.ctx()).fonts_changed {
            (self.key, self.extent) = (None, None);
        }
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
        let key = PlotKey {
            data: key_of(|h| (key.data, place).hash(h)),
            urgent: key.urgent,
        };
        if hovered {
            (self.key, self.extent) = (None, None);
            self.waiting_since = None;
            self.rect = Some(ui.scope(|ui| show(ui, true)).response.rect);
            return Drawn::Whole;
        }
        if let (true, Some(rect), Some(t)) =
            (self.replays(ui, key, place), self.rect, self.transform)
        {
            self.painted.repaint_ui(ui, rect);
            return Drawn::Still(t);
        }
        self.redraw_ui(ui, key, place, show)
    }

    /// True if this pass repaints the last drawing of a plot showing `key`
    /// at `place` (asking for the pass that will draw it anew, if it is out
    /// of date); false if it draws the plot anew.
    fn replays(&mut self, ui: &Ui, key: PlotKey, place: u64) -> bool {
        let ctx = ui.ctx();
        let up_to_date = self.settled && self.key == Some(key.data);
        let (pass, now_s) = (ctx.cumulative_pass_nr(), ui.input(|i| i.time));
        let Some(kept) = self.key.filter(|_| self.place == Some(place)) else {
            return false;
        };
        if self.urgent != key.urgent {
            return false;
        }
        if up_to_date {
            self.waiting_since = None;
            return true;
        }
        let new_data = kept != key.data;
        let since_drawn_s = now_s - self.drawn_s;
        if new_data
            && super::still::frame(ctx).calm
            && (0.0..CALM_REDRAW_S).contains(&since_drawn_s)
        {
            self.waiting_since = None;
            ctx.request_repaint_after_secs((CALM_REDRAW_S - since_drawn_s) as f32);
            return true;
        }
        let since = *self.waiting_since.get_or_insert(pass);
        let why = if new_data {
            Turn::NewData
        } else {
            Turn::Settle
        };
        let waits = !Turns::take(ctx, pass, since, why);
        if waits {
            ctx.request_repaint();
        }
        waits
    }

    /// Draws the plot anew, without its moving parts, and keeps its shapes.
    fn redraw_ui(
        &mut self,
        ui: &mut Ui,
        key: PlotKey,
        place: u64,
        show: impl FnOnce(&mut Ui, bool) -> PlotResponse<()>,
    ) -> Drawn {
        // The scope's rectangle holds the axes too, which the plot's own response does not.
        let (painted, shown) = Painted::record_ui(ui, false, |ui| ui.scope(|ui| show(ui, false)));
        let (frame, outer) = (*shown.inner.transform.frame(), shown.response.rect);
        let extent = LabelExtent::of(&painted, frame, outer);
        self.settled = self.extent == Some(extent);
        self.extent = Some(extent);
        self.painted = painted;
        if !self.settled {
            // The next drawing sizes its axes by these labels.
            ui.ctx().request_repaint();
        }
        self.key = Some(key.data);
        self.urgent = key.urgent;
        self.place = Some(place);
        self.waiting_since = None;
        self.drawn_s = ui.input(|i| i.time);
        self.rect = Some(shown.response.rect);
        self.transform = Some(shown.inner.transform);
        Drawn::Still(shown.inner.transform)
    }
}

#[cfg(test)]
impl PlotCache {
    /// The last drawing's plot frame, if it is settled.
    pub fn settled_frame(&self) -> Option<Rect> {
        (self.transform.filter(|_| self.settled)).map(|t| *t.frame())
    }
}

/// In a calm frame, a plot is redrawn for new data at most this often, s.
pub const CALM_REDRAW_S: f64 = 1.0;

#[cfg(test)]
mod tests {
    use super::*;

    /// Frames 0.1 s apart for 3 s, calm or not, the plot showing
    /// `data(frame)`: how many draw it anew, and whether every frame that
    /// repainted an out-of-date drawing asked for another frame.
    fn drawings_anew(calm: bool, data: impl Fn(u32) -> PlotKey) -> (usize, bool) {
        let ctx = egui::Context::default();
        let mut cache = PlotCache::default();
        let (mut anew, mut asked, mut drawn) = (0, true, None);
        for frame in 0..30u32 {
            let input = egui::RawInput {
                time: Some(0.1 * f64::from(frame)),
                ..Default::default()
            };
            let mut output = ctx.run_ui(input, |ui| {
                let still = super::super::still::StillFrame {
                    fonts_changed: false,
                    calm,
                    replay: calm,
                };
                super::super::still::set_frame(ui.ctx(), still);
                cache.show_ui(ui, data(frame), |ui, _| {
                    anew += 1;
                    drawn = Some(data(frame));
                    egui_plot::Plot::new("p").height(100.0).show(ui, |_| {})
                });
            });
            output.textures_delta.clear();
            let out_of_date = drawn != Some(data(frame)) || !cache.settled;
            let soon = std::time::Duration::from_secs(2);
            let repaint = output
                .viewport_output
                .values()
                .any(|v| v.repaint_delay < soon);
            asked &= !out_of_date || repaint;
        }
        (anew, asked)
    }

    #[test]
    fn in_calm_frames_new_data_is_drawn_at_most_every_calm_redraw_s() {
        let every_frame = |f: u32| PlotKey::from(u64::from(f));
        // At 0, 1.0 and 2.0 s.
        assert_eq!(drawings_anew(true, every_frame), (3, true), "calm frames");
        assert_eq!(
            drawings_anew(false, every_frame).0,
            30,
            "while the student acts: every frame"
        );
        // Data that stops at 0.5 s: drawn at 1.0 s, settled at once (its
        // labels are those of the drawing before).
        let stops = |f: u32| PlotKey::from(u64::from(f.min(5)));
        assert_eq!(drawings_anew(true, stops), (2, true), "it stopped");
        // A new texture or range does not wait.
        let urgent = |f: u32| PlotKey {
            data: 0,
            urgent: u64::from(f),
        };
        assert_eq!(drawings_anew(true, urgent).0, 30, "urgent");
    }
}
