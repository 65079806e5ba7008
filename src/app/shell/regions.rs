//! Drawing a region of the layout: a child `Ui` clipped to its rectangle,
//! recorded (with its drawing time) for `lcl_status()`.

use crate::app::layout;
use crate::app::record::UiOut;

/// An egui rectangle from a layout one.
pub fn egui_rect(r: layout::Rect) -> egui::Rect {
    egui::Rect::from_min_size(egui::pos2(r.x, r.y), egui::vec2(r.w, r.h))
}

/// Draws `add` inside `rect` only (clipped), with a small margin, and
/// records the region's place and drawing time (on `clock`, ms) in `out`.
pub fn region_ui<R>(
    ui: &mut egui::Ui,
    out: &mut UiOut,
    clock: fn() -> f64,
    rect: layout::Rect,
    name: &'static str,
    add: impl FnOnce(&mut egui::Ui, &mut UiOut) -> R,
) -> R {
    let t0 = clock();
    let r = egui_rect(rect).intersect(ui.clip_rect());
    out.rec.set_clip(egui::Rect::EVERYTHING);
    out.rec.rect(name, r);
    out.rec.set_clip(r);
    let inner = r.shrink(4.0);
    let mut child = ui.new_child(
        egui::UiBuilder::new()
            .max_rect(inner)
            .layout(egui::Layout::top_down(egui::Align::Min)),
    );
    child.set_clip_rect(r);
    let result = add(&mut child, out);
    out.rec.set_clip(egui::Rect::EVERYTHING);
    out.rec.time(name, clock() - t0);
    result
}

/// Bigger touch targets on narrow screens (at least 32 px).
pub fn touch_sized(ui: &mut egui::Ui, narrow: bool) {
    let style = ui.style_mut();
    style.spacing.interact_size.y = if narrow { 32.0 } else { 20.0 };
    style.spacing.button_padding = if narrow {
        egui::vec2(8.0, 7.0)
    } else {
        egui::vec2(4.0, 1.0)
    };
}
