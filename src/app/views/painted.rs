//! [`Painted`]: what a piece of UI painted in one frame, to paint again in a
//! later one without laying it out, and [`FontsProbe`], which says when the
//! kept text went stale. egui has no such cache of its own; the plot cache,
//! the still regions and the plot parts ([`crate::app::views::still`]) use
//! this one.

use std::sync::Arc;

use egui::epaint::{ClippedShape, Shape};
use egui::{Color32, FontId, Galley, Rect, Sense, Ui};

/// The shapes a piece of UI added to its layer, and, if asked, its widgets.
#[derive(Clone, Debug, Default)]
pub struct Painted {
    shapes: Vec<ClippedShape>,
    /// The widgets' ids, interactive rectangles and senses ([`live_sense`]).
    widgets: Vec<(egui::Id, Rect, Sense)>,
}

impl Painted {
    /// Runs `add` on `ui` and keeps what it painted, and its widgets if
    /// `widgets` (for a piece with buttons a press may land on).
    pub fn record_ui<R>(ui: &mut Ui, widgets: bool, add: impl FnOnce(&mut Ui) -> R) -> (Self, R) {
        let layer = ui.layer_id();
        let ctx = ui.ctx().clone();
        let start = ctx.graphics(|g| g.get(layer).map_or(0, |l| l.next_idx().0));
        let widgets_start = widgets.then(|| widget_count(&ctx, layer));
        let value = add(ui);
        let shapes = ctx.graphics(|g| {
            (g.get(layer)).map_or(Vec::new(), |l| {
                l.all_entries().skip(start).cloned().collect()
            })
        });
        let widgets = widgets_start.map_or(Vec::new(), |from| {
            ctx.viewport(|v| {
                (v.this_pass.widgets.get_layer(layer))
                    .skip(from)
                    .map(|w| (w.id, w.interact_rect, live_sense(w)))
                    .collect()
            })
        });
        (Self { shapes, widgets }, value)
    }

    /// Paints the kept shapes into `ui`'s layer over `rect` (allocated, so
    /// the layout goes on below it) and registers the kept widgets: egui
    /// hit-tests a press against the widgets of the pass before
    /// (`prev_pass.widgets`), so they must be there, though not drawn. Their
    /// text is asked for again, as epaint's galley cache keeps only what the
    /// pass used (`GalleyCache::flush_cache`): the next drawing anew finds
    /// the labels it shares with this one laid out.
    pub fn repaint_ui(&self, ui: &mut Ui, rect: Rect) {
        ui.allocate_rect(rect, Sense::hover());
        let layer = ui.layer_id();
        ui.ctx().graphics_mut(|g| {
            let list = g.entry(layer);
            for s in &self.shapes {
                list.add(s.clip_rect, s.shape.clone());
            }
        });
        // Asking for a galley again marks it used.
        ui.ctx().fonts_mut(|f| {
            self.for_each_text(|_, t| {
                f.layout_job((*t.galley.job).clone());
            });
        });
        for (id, rect, sense) in &self.widgets {
            ui.interact(*rect, *id, *sense);
        }
    }

    /// Calls `f` on every text shape kept, nested ones too, with its clip rectangle.
    pub fn for_each_text(&self, mut f: impl FnMut(Rect, &egui::epaint::TextShape)) {
        fn visit(clip: Rect, shape: &Shape, f: &mut impl FnMut(Rect, &egui::epaint::TextShape)) {
            match shape {
                Shape::Text(t) => f(clip, t),
                Shape::Vec(shapes) => shapes.iter().for_each(|s| visit(clip, s, f)),
                _ => {}
            }
        }
        (self.shapes.iter()).for_each(|s| visit(s.clip_rect, &s.shape, &mut f));
    }
}

/// What `w` senses as egui hit-tests and focuses it: a disabled widget only
/// hovers (`hit_test` drops its click and drag, `create_widget` its focus).
/// `Ui::interact` registers every widget as enabled, so the repainted one
/// carries that in its sense.
fn live_sense(w: &egui::WidgetRect) -> Sense {
    if w.enabled { w.sense } else { Sense::hover() }
}

/// How many widgets `layer` holds so far in this pass.
fn widget_count(ctx: &egui::Context, layer: egui::LayerId) -> usize {
    ctx.viewport(|v| v.this_pass.widgets.get_layer(layer).count())
}

/// A galley laid out once a frame: egui hands out the same one until it
/// drops all its laid-out text (a new font atlas), which makes every kept
/// text shape stale.
#[derive(Clone, Debug, Default)]
pub struct FontsProbe(Option<Arc<Galley>>);

impl FontsProbe {
    /// True if egui kept its laid-out text since this probe's last call.
    pub fn unchanged(&mut self, ctx: &egui::Context) -> bool {
        let painter = ctx.layer_painter(egui::LayerId::background());
        let probe = painter.layout_no_wrap("0".to_owned(), FontId::monospace(8.0), Color32::WHITE);
        let kept = self.0.as_ref().is_some_and(|p| Arc::ptr_eq(p, &probe));
        self.0 = Some(probe);
        kept
    }
}
