//! Drawing a region of the layout: a child `Ui` clipped to its rectangle,
//! recorded (with its drawing time) for `lcl_status()`.

use crate::app::layout;
use crate::app::web::page::now_ms;
use crate::app::web::status;

/// An egui rectangle from a layout one.
pub fn egui_rect(r: layout::Rect) -> egui::Rect {
    egui::Rect::from_min_size(egui::pos2(r.x, r.y), egui::vec2(r.w, r.h))
}

/// Draws `add` inside `rect` only (clipped), with a small margin, and
/// records the region's place for browser tests.
pub fn region_ui<R>(
    ui: &mut egui::Ui,
    rect: layout::Rect,
    name: &'static str,
    add: impl FnOnce(&mut egui::Ui) -> R,
) -> R {
    let t0 = now_ms();
    let r = egui_rect(rect).intersect(ui.clip_rect());
    status::set_clip(egui::Rect::EVERYTHING);
    status::record_rect(name, r);
    status::set_clip(r);
    let inner = r.shrink(4.0);
    let mut child = ui.new_child(
        egui::UiBuilder::new()
            .max_rect(inner)
            .layout(egui::Layout::top_down(egui::Align::Min)),
    );
    child.set_clip_rect(r);
    let out = add(&mut child);
    status::set_clip(egui::Rect::EVERYTHING);
    status::record_time(name, now_ms() - t0);
    out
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
