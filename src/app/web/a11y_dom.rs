//! The screen-reader mirror in the page: the container over the canvas, the
//! polite live region, the mirrored elements ([`crate::app::a11y`] says
//! what they are), and the listeners that turn what a student does to them
//! into [`DomInput`]s.
//!
//! Keys and focus: eframe listens for keys on the canvas only, and only
//! while the canvas has the page's focus. So while a mirrored control has
//! focus, its keys are the control's (Space and Enter press a focused
//! button, arrows move a focused slider) and the page's one-key shortcuts
//! rest; Escape gives the focus back to the canvas, where they work again.
//! Tab on the canvas moves egui's focus, and the page's focus follows it
//! into the mirror; from there Tab moves in page order (the tree's order).

use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

use egui::accesskit::NodeId;
use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

use super::a11y_events::Arrived;
use crate::app::a11y::{Attr, DomOp, LiveRegion, Mirror, dom_id};

/// The container of the mirrored elements.
pub const CONTAINER_ID: &str = "lcl_a11y";
/// The polite live region.
pub const LIVE_ID: &str = "lcl_live";

/// Over the canvas, transparent, and letting the pointer through (eframe
/// finds the canvas with `elementFromPoint`); `overflow: clip` so that a
/// focused element never scrolls the page.
const CONTAINER_STYLE: &str = "position:absolute;left:0;top:0;width:100%;height:100%;\
    overflow:clip;opacity:0;pointer-events:none;z-index:1;margin:0;";
/// Every mirrored element is placed by its own `style` (left, top, size).
const ELEMENT_CSS: &str = "#lcl_a11y *{position:absolute;box-sizing:border-box;margin:0;\
    padding:0;border:0;font-size:12px;white-space:nowrap;overflow:visible}";

/// The mirror's part of the page.
pub struct DomMirror {
    pub mirror: Mirror,
    document: web_sys::Document,
    container: web_sys::HtmlElement,
    live: web_sys::HtmlElement,
    live_text: LiveRegion,
    elements: HashMap<NodeId, web_sys::Element>,
    pub arrived: Rc<RefCell<Arrived>>,
    _listeners: Vec<Closure<dyn FnMut(web_sys::Event)>>,
}

impl DomMirror {
    /// Puts the container (with the live region) before the canvas, so that
    /// Tab reaches the controls first and then the canvas; `wake` asks for
    /// a frame when something arrives.
    pub fn mount(
        canvas: &web_sys::HtmlElement,
        wake: impl Fn() + 'static,
    ) -> Result<Self, JsValue> {
        let document = web_sys::window()
            .and_then(|w| w.document())
            .ok_or("no document")?;
        let style = document.create_element("style")?;
        style.set_text_content(Some(ELEMENT_CSS));
        if let Some(head) = document.head() {
            head.append_child(&style)?;
        }
        let container: web_sys::HtmlElement = document.create_element("div")?.dyn_into()?;
        container.set_id(CONTAINER_ID);
        container.set_attribute("style", CONTAINER_STYLE)?;
        container.set_attribute("role", "main")?;
        let live: web_sys::HtmlElement = document.create_element("div")?.dyn_into()?;
        live.set_id(LIVE_ID);
        live.set_attribute("aria-live", "polite")?;
        live.set_attribute("aria-atomic", "true")?;
        live.set_attribute("style", "left:0;top:0;width:1px;height:1px;overflow:hidden")?;
        container.append_child(&live)?;
        canvas.before_with_node_1(&container)?;
        let arrived = Rc::new(RefCell::new(Arrived::default()));
        let listeners = super::a11y_events::listen(&container, &arrived, Rc::new(wake))?;
        Ok(Self {
            mirror: Mirror::new(),
            document,
            container,
            live,
            live_text: LiveRegion::default(),
            elements: HashMap::new(),
            arrived,
            _listeners: listeners,
        })
    }

    /// Does a mirrored element have the page's focus?
    pub fn has_focus(&self) -> bool {
        let container: &web_sys::Element = &self.container;
        let active = self.document.active_element();
        active.is_some_and(|a| a != *container && container.contains(Some(&a)))
    }

    /// Applies `ops`; the page's focus follows egui's when it is in the
    /// mirror already or `tabbed` (Tab was pressed on the canvas).
    pub fn apply(&mut self, ops: &[DomOp], tabbed: bool) {
        let had_focus = self.has_focus();
        for op in ops {
            if let Err(e) = self.apply_one(op, had_focus || tabbed) {
                log::warn!(
                    "screen-reader mirror: {op:?} failed: {}",
                    super::files::js_error(&e)
                );
            }
        }
        // A focused element that went away leaves the focus on the canvas.
        if had_focus && !self.has_focus() {
            let canvas = super::find_canvas();
            if let Some(c) = canvas {
                let _ = focus_without_scroll(&c);
            }
        }
    }

    fn apply_one(&mut self, op: &DomOp, follow_focus: bool) -> Result<(), JsValue> {
        match op {
            DomOp::Create { id, tag } => {
                let el = self.document.create_element(tag.name())?;
                el.set_id(&dom_id(*id));
                for (name, value) in tag.fixed_attrs() {
                    el.set_attribute(name, value)?;
                }
                if let Some(old) = self.elements.insert(*id, el) {
                    old.remove();
                }
            }
            DomOp::SetAttr { id, attr, value } => {
                if let Some(el) = self.elements.get(id) {
                    set_attr(el, *attr, value)?;
                }
            }
            DomOp::RemoveAttr { id, attr } => {
                if let Some(el) = self.elements.get(id) {
                    el.remove_attribute(attr.name())?;
                }
            }
            DomOp::SetText { id, text } => {
                if let Some(el) = self.elements.get(id) {
                    set_text(&self.document, el, text)?;
                }
            }
            DomOp::Insert { id, parent, before } => self.insert(*id, *parent, *before)?,
            DomOp::Remove { id } => {
                if let Some(el) = self.elements.remove(id) {
                    el.remove();
                }
            }
            DomOp::Focus { id } => {
                let el = self
                    .elements
                    .get(id)
                    .and_then(|e| e.dyn_ref::<web_sys::HtmlElement>());
                let active = self.document.active_element();
                if let Some(el) = el
                    && follow_focus
                    && active.as_ref() != Some(&**el)
                {
                    focus_without_scroll(el)?;
                }
            }
        }
        Ok(())
    }

    fn insert(
        &self,
        id: NodeId,
        parent: Option<NodeId>,
        before: Option<NodeId>,
    ) -> Result<(), JsValue> {
        let Some(el) = self.elements.get(&id) else {
            return Ok(());
        };
        let parent: &web_sys::Node = match parent {
            Some(p) => match self.elements.get(&p) {
                Some(p) => p.as_ref(),
                None => return Ok(()),
            },
            None => self.container.as_ref(),
        };
        let before = before.and_then(|b| self.elements.get(&b)).map(|e| &**e);
        parent.insert_before(el, before)?;
        Ok(())
    }

    /// Writes this frame's announcements into the live region.
    pub fn announce(&mut self, messages: &[String]) {
        if let Some(text) = self.live_text.text_for(messages) {
            self.live.set_text_content(Some(text));
        }
    }
}

fn set_attr(el: &web_sys::Element, attr: Attr, value: &str) -> Result<(), JsValue> {
    if attr == Attr::Value {
        if let Some(input) = el.dyn_ref::<web_sys::HtmlInputElement>() {
            input.set_value(value);
        } else if let Some(area) = el.dyn_ref::<web_sys::HtmlTextAreaElement>() {
            area.set_value(value);
        }
        return Ok(());
    }
    el.set_attribute(attr.name(), value)
}

/// The element's own text: its first child when that is a text node, so
/// that mirrored children after it stay.
fn set_text(
    document: &web_sys::Document,
    el: &web_sys::Element,
    text: &str,
) -> Result<(), JsValue> {
    let first = el
        .first_child()
        .filter(|c| c.node_type() == web_sys::Node::TEXT_NODE);
    match (first, text.is_empty()) {
        (Some(node), true) => {
            el.remove_child(&node)?;
        }
        (Some(node), false) => node.set_node_value(Some(text)),
        (None, true) => {}
        (None, false) => {
            let node = document.create_text_node(text);
            el.insert_before(&node, el.first_child().as_ref())?;
        }
    }
    Ok(())
}

/// Focuses `el` without scrolling anything.
pub fn focus_without_scroll(el: &web_sys::HtmlElement) -> Result<(), JsValue> {
    let options = web_sys::FocusOptions::new();
    options.set_prevent_scroll(true);
    el.focus_with_options(&options)
}
