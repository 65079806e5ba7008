//! Repainting what nobody uses from its last drawing: what a piece of UI
//! painted and which widgets it laid out ([`Painted`]), whether the fonts
//! that drew it are still there ([`FontsProbe`]), whether this frame may
//! repaint ([`StillFrame`], decided by the shell once a frame), and parts
//! of a region drawn that way ([`part_ui`]): a plot's title and key, its
//! lines of figures. The shell's regions (`app::shell::still`) and the
//! plots ([`super::plot_cache::PlotCache`]) are drawn the same way. egui has no such
//! cache of its own.

use std::sync::Arc;

use egui::epaint::ClippedShape;
use egui::{Color32, FontId, Galley, Id, Rect, Sense, Ui};

/// The shapes a piece of UI added to its layer, and its widgets.
#[derive(Clone, Debug, Default)]
pub struct Painted {
    shapes: Vec<ClippedShape>,
    /// Each widget's id, interactive rectangle and sense.
    widgets: Vec<(Id, Rect, Sense)>,
}

impl Painted {
    /// Runs `add` in `ui`, keeping what it painted and laid out.
    pub fn record_ui<R>(ui: &mut Ui, add: impl FnOnce(&mut Ui) -> R) -> (R, Self) {
        let layer = ui.layer_id();
        let ctx = ui.ctx().clone();
        let shapes_start = ctx.graphics(|g| g.get(layer).map_or(0, |l| l.next_idx().0));
        let widgets_start = ctx.viewport(|v| v.this_pass.widgets.get_layer(layer).count());
        let inner = add(ui);
        let shapes = ctx.graphics(|g| {
            (g.get(layer)).map_or(Vec::new(), |l| {
                l.all_entries().skip(shapes_start).cloned().collect()
            })
        });
        let widgets = ctx.viewport(|v| {
            (v.this_pass.widgets.get_layer(layer))
                .skip(widgets_start)
                .map(|w| (w.id, w.interact_rect, w.sense))
                .collect()
        });
        (inner, Self { shapes, widgets })
    }

    /// Paints the kept shapes into `ui`'s layer, and registers the kept
    /// widgets: egui finds what a press lands on among the widgets of the
    /// pass before, so a tap after a quiet while presses what it lands on.
    pub fn repaint_ui(&self, ui: &mut Ui) {
        let layer = ui.layer_id();
        ui.ctx().graphics_mut(|g| {
            let list = g.entry(layer);
            for s in &self.shapes {
                list.add(s.clip_rect, s.shape.clone());
            }
        });
        for (id, rect, sense) in &self.widgets {
            ui.interact(*rect, *id, *sense);
        }
    }
}

/// Tells whether egui still has the fonts kept shapes were drawn with: it
/// hands out the same laid-out galley until it drops its laid-out text (a
/// new font atlas), which makes every kept text shape stale.
#[derive(Clone, Debug, Default)]
pub struct FontsProbe(Option<Arc<Galley>>);

impl FontsProbe {
    /// True if the fonts are those of the last call.
    pub fn kept(&mut self, ctx: &egui::Context) -> bool {
        let painter = ctx.layer_painter(egui::LayerId::background());
        let probe = painter.layout_no_wrap("0".to_owned(), FontId::monospace(8.0), Color32::WHITE);
        let kept = self.0.as_ref().is_some_and(|p| Arc::ptr_eq(p, &probe));
        self.0 = Some(probe);
        kept
    }
}

/// Whether this frame may repaint parts from their last drawing.
#[derive(Clone, Copy, Debug, Default)]
pub struct StillFrame {
    /// No input for a while, no focus, popup or button held, no
    /// accessibility tree built, the fonts unchanged (`app::shell::still`).
    pub replay: bool,
}

fn frame_id() -> egui::Id {
    egui::Id::unique("lcl_still_frame")
}

/// Notes this frame's [`StillFrame`] on `ctx`.
pub fn set_frame(ctx: &egui::Context, frame: StillFrame) {
    ctx.data_mut(|d| d.insert_temp(frame_id(), frame.replay));
}

/// This frame's [`StillFrame`] (no replay unless the shell allowed it).
pub fn frame(ctx: &egui::Context) -> StillFrame {
    StillFrame {
        replay: ctx
            .data(|d| d.get_temp::<bool>(frame_id()))
            .unwrap_or(false),
    }
}

/// A part's last drawing, where it was drawn and what `add` returned.
#[derive(Clone, Debug)]
struct Part<R> {
    place: [f32; 5],
    rect: Rect,
    painted: Painted,
    value: R,
}

/// Draws `add` in `ui` (in a scope), or, in a frame that allows it, repaints
/// its last drawing and returns what it returned then. For parts that hold
/// no state and record nothing (`add` may return what the caller needs);
/// `salt` tells the part from every other in the same `ui`'s id (the
/// layout's regions are all `Ui`s of one id).
pub fn part_ui<R: Clone + Send + Sync + 'static>(
    ui: &mut Ui,
    salt: impl std::hash::Hash + std::fmt::Debug,
    add: impl FnOnce(&mut Ui) -> R,
) -> R {
    let id = ui.make_persistent_id(salt);
    let place = [
        ui.cursor().min.x,
        ui.cursor().min.y,
        ui.available_width(),
        ui.ctx().pixels_per_point(),
        f32::from(u8::from(ui.visuals().dark_mode)),
    ];
    let kept = (ui.ctx().data_mut(|d| d.remove_temp::<Option<Part<R>>>(id))).flatten();
    let pointer = ui.ctx().pointer_hover_pos();
    let usable = kept.filter(|p| {
        frame(ui.ctx()).replay
            && p.place == place
            && !pointer.is_some_and(|q| p.rect.expand(4.0).contains(q))
    });
    let part = match usable {
        Some(p) => {
            ui.allocate_rect(p.rect, Sense::hover());
            p.painted.repaint_ui(ui);
            p
        }
        None => {
            let (shown, painted) = Painted::record_ui(ui, |ui| ui.scope(add));
            Part {
                place,
                rect: shown.response.rect,
                painted,
                value: shown.inner,
            }
        }
    };
    let value = part.value.clone();
    ui.ctx().data_mut(|d| d.insert_temp(id, Some(part)));
    value
}
