//! The listeners on the mirror's container (events bubble up to it from
//! every mirrored element): focus, clicks, step keys, Escape and edits
//! become [`DomInput`]s for the next frame.

use std::cell::RefCell;
use std::rc::Rc;

use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

use egui::accesskit::NodeId;

use crate::app::a11y::{DomInput, Step, Tag, node_of_dom_id};

/// What arrived from the page since the last frame.
#[derive(Default)]
pub struct Arrived {
    /// Events on mirrored elements.
    pub inputs: Vec<DomInput>,
    /// Escape on a mirrored element: egui's focus is dropped.
    pub escaped: bool,
}

type Listener = Closure<dyn FnMut(web_sys::Event)>;
/// What an event of one kind notes.
type Handler = fn(&web_sys::Event, &mut Arrived);

/// Listens on `container`; each event is noted in `arrived` and `wake` asks for a frame.
pub fn listen(
    container: &web_sys::HtmlElement,
    arrived: &Rc<RefCell<Arrived>>,
    wake: Rc<dyn Fn()>,
) -> Result<Vec<Listener>, JsValue> {
    let handlers: [(&str, Handler); 4] = [
        ("focusin", on_focus),
        ("click", on_click),
        ("keydown", on_key),
        ("input", on_input),
    ];
    let mut listeners = Vec::new();
    for (name, handler) in handlers {
        let arrived = Rc::clone(arrived);
        let wake = Rc::clone(&wake);
        let listener: Listener = Closure::new(move |event: web_sys::Event| {
            if let Ok(mut a) = arrived.try_borrow_mut() {
                handler(&event, &mut a);
            }
            wake();
        });
        container.add_event_listener_with_callback(name, listener.as_ref().unchecked_ref())?;
        listeners.push(listener);
    }
    Ok(listeners)
}

fn on_focus(event: &web_sys::Event, arrived: &mut Arrived) {
    if let Some((id, _)) = node_of_target(event.target()) {
        // Back in the mirror after an Escape of this frame: the focus counts.
        arrived.escaped = false;
        arrived.inputs.push(DomInput::Focus(id));
    }
}

fn on_click(event: &web_sys::Event, arrived: &mut Arrived) {
    if let Some((id, el)) = node_of_target(event.target()) {
        // A link's page is egui's to open (it opens it on the click).
        if el.tag_name().eq_ignore_ascii_case("a") {
            event.prevent_default();
        }
        arrived.inputs.push(DomInput::Click(id));
    }
}

fn on_key(event: &web_sys::Event, arrived: &mut Arrived) {
    let Some(key) = event.dyn_ref::<web_sys::KeyboardEvent>() else {
        return;
    };
    let Some((id, el)) = node_of_target(event.target()) else {
        return;
    };
    if key.key() == "Escape" {
        // A focus that arrived in the same frame would give egui its focus back.
        event.prevent_default();
        arrived.escaped = true;
        (arrived.inputs).retain(|i| !matches!(i, DomInput::Focus(_)));
        return;
    }
    if el.get_attribute("role").as_deref() == Some("application")
        && let Some(k) = own_key(&key.key())
    {
        // The widget moves its own cursor; the page must not scroll.
        event.prevent_default();
        arrived.inputs.push(DomInput::Key(id, k));
        return;
    }
    if is_stepped(&el)
        && let Some(step) = step_of(key)
    {
        // egui steps the value; the range input's own step would differ.
        event.prevent_default();
        arrived.inputs.push(DomInput::Step {
            id,
            step,
            fine: key.shift_key(),
        });
    }
}

fn on_input(event: &web_sys::Event, arrived: &mut Arrived) {
    let Some((id, el)) = node_of_target(event.target()) else {
        return;
    };
    if let Some(input) = el.dyn_ref::<web_sys::HtmlInputElement>() {
        if input.type_() == "range" {
            if let Ok(x) = input.value().parse::<f64>() {
                arrived.inputs.push(DomInput::SetNumber(id, x));
            }
        } else {
            arrived.inputs.push(DomInput::SetText(id, input.value()));
        }
    } else if let Some(area) = el.dyn_ref::<web_sys::HtmlTextAreaElement>() {
        arrived.inputs.push(DomInput::SetText(id, area.value()));
    }
}

/// The mirrored node an event's target belongs to.
pub fn node_of_target(target: Option<web_sys::EventTarget>) -> Option<(NodeId, web_sys::Element)> {
    let el: web_sys::Element = target?.dyn_into().ok()?;
    let el = el.closest("[id^=\"lcl-ak-\"]").ok()??;
    Some((node_of_dom_id(&el.id())?, el))
}

/// A slider or number field (arrow keys step it).
pub fn is_stepped(el: &web_sys::Element) -> bool {
    let range = el.tag_name().eq_ignore_ascii_case(Tag::Range.name())
        && el.get_attribute("type").as_deref() == Some("range");
    range || el.get_attribute("role").as_deref() == Some("spinbutton")
}

/// The egui key of a `KeyboardEvent.key` that a widget with its own keys
/// takes: the arrows and Enter.
fn own_key(key: &str) -> Option<egui::Key> {
    use egui::Key::{ArrowDown, ArrowLeft, ArrowRight, ArrowUp, Enter};
    egui::Key::from_name(key)
        .filter(|k| matches!(k, ArrowUp | ArrowDown | ArrowLeft | ArrowRight | Enter))
}

/// The [`Step`] of a key event, if it moves sliders.
pub fn step_of(event: &web_sys::KeyboardEvent) -> Option<Step> {
    Step::of_key(&event.key())
}
