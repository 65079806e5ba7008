//! A slider for a scrolled panel on a touch screen (the lesson's): a drag
//! that starts on it changes it only once it moves more sideways than up or
//! down; a vertical swipe scrolls the panel instead, as the finger meant. A
//! tap still sets it, and so do the keys and assistive technology.

use egui::{Response, Slider, Ui, vec2};

/// Movement of a press, px, before it counts as a drag one way or the other.
const DECIDE_PX: f32 = 6.0;

/// What a press on the slider turned out to be.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Swipe {
    /// Not yet moved far enough: a tap so far, holding the value it would set.
    Undecided(Option<f64>),
    /// A drag along the slider: it changes the value.
    Sideways,
    /// A swipe across it: it scrolls.
    Vertical,
}

/// Adds the slider `build` makes over a copy of `value`; returns its
/// response and the new value, only when the user meant to change it.
pub fn swipe_safe_slider(
    ui: &mut Ui,
    value: f64,
    build: impl FnOnce(&mut f64) -> Slider<'_>,
) -> (Response, Option<f64>) {
    let mut v = value;
    let r = ui.add(build(&mut v));
    let changed = (r.changed() && v != value).then_some(v);
    let key = r.id.with("swipe");
    let before = ui.data(|d| d.get_temp::<Swipe>(key));
    if r.is_pointer_button_down_on() {
        let moved = ui
            .input(|i| i.pointer.total_drag_delta())
            .unwrap_or_default();
        let held = match before {
            Some(Swipe::Undecided(h)) => h,
            Some(Swipe::Sideways | Swipe::Vertical) | None => None,
        };
        let swipe = match before {
            Some(s @ (Swipe::Sideways | Swipe::Vertical)) => s,
            _ if moved.length() < DECIDE_PX => Swipe::Undecided(changed.or(held)),
            _ if moved.x.abs() >= moved.y.abs() => Swipe::Sideways,
            _ => Swipe::Vertical,
        };
        ui.data_mut(|d| d.insert_temp(key, swipe));
        return match swipe {
            Swipe::Sideways => (r, changed),
            Swipe::Vertical => {
                let dy = ui.input(|i| i.pointer.delta().y);
                // The content follows the finger at once, as a drag scroll does.
                ui.scroll_with_delta_animation(vec2(0.0, dy), egui::style::ScrollAnimation::none());
                (r, None)
            }
            Swipe::Undecided(_) => (r, None),
        };
    }
    // Released (or never pressed: keys, assistive technology).
    ui.data_mut(|d| d.remove::<Swipe>(key));
    match before {
        Some(Swipe::Vertical) => (r, None),
        Some(Swipe::Undecided(held)) => (r, changed.or(held)),
        Some(Swipe::Sideways) | None => (r, changed),
    }
}
