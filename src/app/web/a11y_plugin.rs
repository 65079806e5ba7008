//! The screen-reader mirror as an egui plugin: it turns AccessKit on, takes
//! each frame's tree update before eframe drops it (`output_hook`), and
//! hands egui what the student did to the mirrored elements
//! (`input_hook`). The DOM side lives in a thread-local (wasm32 has one
//! thread; egui plugins must be `Send`, DOM handles are not).

use std::cell::RefCell;

use super::a11y_dom::{DomMirror, focus_without_scroll};
use super::page::now_ms;
use crate::app::a11y::{DomInput, TreeCadence, is_input, set_tree_frame};

thread_local! {
    static DOM: RefCell<Option<DomMirror>> = const { RefCell::new(None) };
    /// Tab was pressed on the canvas this frame (the page's focus may follow egui's).
    static TABBED: RefCell<bool> = const { RefCell::new(false) };
    /// The mirror's work of the last frames, ms.
    static TIMES: RefCell<Vec<f64>> = const { RefCell::new(Vec::new()) };
    /// Which frames build the tree.
    static CADENCE: RefCell<TreeCadence> = RefCell::new(TreeCadence::default());
}

/// Frames whose mirror work the p95 is taken over.
const TIMED_FRAMES: usize = 120;

/// The plugin; register it once with `ctx.add_plugin(A11yPlugin)`.
pub struct A11yPlugin;

impl egui::Plugin for A11yPlugin {
    fn debug_name(&self) -> &'static str {
        "lcl_a11y_mirror"
    }

    fn setup(&mut self, ctx: &egui::Context) {
        ctx.enable_accesskit();
        let Some(canvas) = super::find_canvas() else {
            return;
        };
        let wake_ctx = ctx.clone();
        match DomMirror::mount(&canvas, move || wake_ctx.request_repaint()) {
            Ok(dom) => DOM.with(|d| *d.borrow_mut() = Some(dom)),
            Err(e) => log::warn!("no screen-reader mirror: {}", super::files::js_error(&e)),
        }
    }

    fn input_hook(&mut self, ctx: &egui::Context, input: &mut egui::RawInput) {
        let tabbed = input.events.iter().any(|e| {
            matches!(
                e,
                egui::Event::Key {
                    key: egui::Key::Tab,
                    pressed: true,
                    ..
                }
            )
        });
        TABBED.with(|t| *t.borrow_mut() = tabbed);
        DOM.with(|d| {
            if let Some(dom) = d.borrow_mut().as_mut() {
                fill_input(dom, input);
            }
        });
        let acted = input.events.iter().any(is_input);
        let tree = CADENCE.with_borrow_mut(|c| c.due(now_ms(), acted));
        if tree {
            ctx.enable_accesskit();
        } else {
            ctx.disable_accesskit();
        }
        set_tree_frame(ctx, tree);
    }

    fn output_hook(&mut self, ctx: &egui::Context, output: &mut egui::FullOutput) {
        let passes = output.platform_output.num_completed_passes;
        if output.platform_output.requested_discard()
            && passes < ctx.options(|o| o.max_passes.get())
        {
            return; // egui runs this frame again; the next pass's tree counts.
        }
        let Some(update) = output.platform_output.accesskit_update.take() else {
            record(0.0); // a frame without a tree (`TreeCadence`)
            return;
        };
        let t0 = now_ms();
        let tabbed = TABBED.with(|t| *t.borrow());
        let scale = f64::from(ctx.zoom_factor());
        DOM.with(|d| {
            if let Some(dom) = d.borrow_mut().as_mut() {
                let ops = dom.mirror.update(&update, scale);
                dom.apply(&ops, tabbed);
            }
        });
        record(now_ms() - t0);
    }
}

/// While a mirrored element has the page's focus, egui counts as focused
/// (it draws its focus ring and keeps its keyboard focus); the DOM events
/// become action requests, and Escape drops egui's focus.
fn fill_input(dom: &mut DomMirror, input: &mut egui::RawInput) {
    let arrived = std::mem::take(&mut *dom.arrived.borrow_mut());
    if arrived.escaped {
        if let Some(canvas) = super::find_canvas() {
            let _ = focus_without_scroll(&canvas);
        }
        press(input, egui::Key::Escape);
    } else if dom.has_focus() {
        input.focused = true;
        input
            .events
            .retain(|e| !matches!(e, egui::Event::WindowFocused(false)));
    }
    for i in &arrived.inputs {
        if let DomInput::Key(_, key) = i {
            press(input, *key);
        }
        for request in dom.mirror.requests(i) {
            input
                .events
                .push(egui::Event::AccessKitActionRequest(request));
        }
    }
}

/// A press and release of `key` for egui.
fn press(input: &mut egui::RawInput, key: egui::Key) {
    for pressed in [true, false] {
        input.events.push(egui::Event::Key {
            key,
            physical_key: None,
            pressed,
            repeat: false,
            modifiers: egui::Modifiers::NONE,
        });
    }
}

/// Has the next frame build the accessibility tree (commands or files
/// arrived in this one: the mirror shows what they did at once).
pub fn tree_next_frame() {
    CADENCE.with_borrow_mut(TreeCadence::arrived);
}

/// Writes this frame's announcements into the polite live region.
pub fn announce(messages: &[String]) {
    if messages.is_empty() {
        return;
    }
    DOM.with(|d| {
        if let Some(dom) = d.borrow_mut().as_mut() {
            dom.announce(messages);
        }
    });
}

/// Keeps the mirror's work of this frame, and publishes it with the p95 of
/// the last [`TIMED_FRAMES`] frames (`lcl_status().work_parts_ms`: `a11y`,
/// `a11y_p95`).
fn record(ms: f64) {
    let p95 = TIMES.with(|t| {
        let mut t = t.borrow_mut();
        if t.len() == TIMED_FRAMES {
            t.remove(0);
        }
        t.push(ms);
        crate::math::stats::p95(&t)
    });
    super::status::add_time("a11y", ms);
    if let Some(p95) = p95 {
        super::status::add_time("a11y_p95", p95);
    }
}
