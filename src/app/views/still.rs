//! A frame that may repaint what nobody uses from its last drawing
//! ([`StillFrame`], decided by the shell once a frame), and parts of a
//! region drawn that way ([`part_ui`]): a plot's title and key, its lines of
//! figures. Each part keeps its shapes in egui's memory, as egui keeps a
//! widget's state, and is drawn anew when the frame does not allow it, when
//! it moved or resized, or while the pointer is over it.

use egui::{Rect, Ui};

use super::painted::Painted;

/// Whether this frame may repaint parts from their last drawing.
#[derive(Clone, Copy, Debug, Default)]
pub struct StillFrame {
    /// egui dropped its laid-out text (a new font atlas): every kept
    /// drawing's text shapes are stale.
    pub fonts_changed: bool,
    /// No input for a while, no focus, popup or button held, no actions
    /// asked or arrived, the fonts unchanged (`app::shell::still`).
    pub calm: bool,
    /// Calm, and no accessibility tree built.
    pub replay: bool,
}

fn frame_id() -> egui::Id {
    egui::Id::unique("lcl_still_frame")
}

/// Notes this frame's [`StillFrame`] on `ctx`.
pub fn set_frame(ctx: &egui::Context, frame: StillFrame) {
    ctx.data_mut(|d| d.insert_temp(frame_id(), frame));
}

/// This frame's [`StillFrame`] (no replay unless the shell allowed it).
pub fn frame(ctx: &egui::Context) -> StillFrame {
    ctx.data(|d| d.get_temp::<StillFrame>(frame_id()))
        .unwrap_or_default()
}

/// A part's last drawing, where it was drawn and what `add` returned.
#[derive(Clone, Debug)]
struct Part<R> {
    place: [f32; 5],
    shows: u64,
    rect: Rect,
    painted: Painted,
    value: R,
}

/// Draws `add` in `ui` (in a scope), or, in a frame that allows it, repaints
/// its last drawing and returns what it returned then; drawn anew too when
/// `shows` (a hash of what it shows, 0 for a part that shows the same each
/// time) changed. Its widgets are registered when it is repainted, so a
/// press after a quiet while lands on them; a repainting frame has no
/// input, so `add`'s widgets would have changed nothing. `salt` tells the
/// part from every other in the same `ui`'s id (the layout's regions are all
/// `Ui`s of one id).
pub fn part_ui<R: Clone + Send + Sync + 'static>(
    ui: &mut Ui,
    salt: impl std::hash::Hash + std::fmt::Debug,
    shows: u64,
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
            && p.shows == shows
            && !pointer.is_some_and(|q| p.rect.expand(4.0).contains(q))
    });
    let part = match usable {
        Some(p) => {
            p.painted.repaint_ui(ui, p.rect);
            p
        }
        None => {
            let (painted, shown) = Painted::record_ui(ui, true, |ui| ui.scope(add));
            Part {
                place,
                shows,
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
