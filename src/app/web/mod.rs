//! The browser glue: the entry point (finds the canvas, starts eframe on it,
//! shows any panic in the page), the exported `lcl_status()`/`lcl_command()`
//! hooks, the clock and the URL. Element ids match `web/index.html`.

mod a11y_dom;
mod a11y_events;
mod a11y_plugin;
mod app;
pub mod commands;
pub mod files;
mod heap;
mod media;
pub mod page;
pub mod status;
mod worker_entry;
pub mod worker_pool;
mod zoom;

use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

pub use app::App;
pub use worker_entry::{
    lcl_worker_completed, lcl_worker_compute, lcl_worker_receive, lcl_worker_setup,
    lcl_worker_target,
};

/// The canvas eframe draws on.
pub const CANVAS_ID: &str = "the_canvas_id";
/// The "Loading…" text, removed once the app runs.
pub const LOADING_ID: &str = "lcl_loading";
/// A hidden box that shows a panic or start-up error.
pub const PANIC_ID: &str = "lcl_panic";

/// Runs when the wasm module is instantiated (Trunk's loader does that).
///
/// Does nothing if the page has no canvas `the_canvas_id`, so that a page or
/// test that loads the module for its exports is left alone.
/// (`wasm-bindgen-test-runner` does not call start functions at all.)
#[wasm_bindgen(start)]
pub fn start() {
    let Some(canvas) = find_canvas() else {
        return;
    };
    // Ignore the error if some other code set a logger already.
    let _ = eframe::WebLogger::init(log::LevelFilter::Info);

    // `WebRunner::new` installs eframe's panic handler; ours goes on top and
    // calls eframe's after writing the message into the page.
    let runner = eframe::WebRunner::new();
    install_panic_hook();
    prepare_webgl_context(&canvas);

    wasm_bindgen_futures::spawn_local(async move {
        let started = runner
            .start(
                canvas,
                eframe::WebOptions {
                    // Dithering adds shader work per pixel; our flat colours do not band.
                    dithering: false,
                    // Ctrl+wheel and a trackpad's pinch zoom the page (WCAG 1.4.4).
                    should_prevent_default: Box::new(zoom::should_prevent_default),
                    ..eframe::WebOptions::default()
                },
                Box::new(|cc| Ok(Box::new(App::new(cc)))),
            )
            .await;
        match started {
            Ok(()) => {
                remove_element(LOADING_ID);
                name_text_agent();
            }
            Err(err) => {
                let msg = files::js_error(&err);
                log::error!("the app failed to start: {msg}");
                remove_element(LOADING_ID);
                show_error(&format!("The app failed to start: {msg}"));
            }
        }
    });
}

/// Status for browser tests and scripts, as a JSON string: see
/// [`crate::app::state::Status`] (`{"ready":false,…}` before the first frame).
#[wasm_bindgen]
pub fn lcl_status() -> String {
    status::to_json()
}

/// Queues a command for the app, as a JSON string: `{"action":"learn"|"pause"|
/// "iterate"|"fit"|"reset"|"reset_policy"|"reset_all"|"push"|"stride"}` or
/// `{"set":{"slope":…,"foot_mass":…,"variance":…,"param":"pf"|"unconstrained",
/// "case":…,"fast":true|false}}`. Returns "ok", or why the command was refused
/// (not a string, bad JSON, unknown keys, values outside the slider ranges).
/// The app applies it on its next frame.
#[wasm_bindgen]
pub fn lcl_command(json: JsValue) -> String {
    match json.as_string() {
        Some(text) => commands::submit(&text),
        None => format!(
            "lcl_command expects a JSON string, got {}; e.g. lcl_command('{{\"action\":\"learn\"}}')",
            js_kind(&json)
        ),
    }
}

/// The kind of a JavaScript value, for messages.
fn js_kind(v: &JsValue) -> String {
    if v.is_undefined() {
        "undefined".into()
    } else if v.is_null() {
        "null".into()
    } else if let Some(b) = v.as_bool() {
        format!("the boolean {b}")
    } else if let Some(x) = v.as_f64() {
        format!("the number {x}")
    } else if v.is_object() {
        "an object (pass JSON.stringify(…) of it)".into()
    } else {
        "a value that is not a string".into()
    }
}

fn document() -> Option<web_sys::Document> {
    web_sys::window()?.document()
}

/// Creates the canvas' WebGL2 context before eframe asks for it, without
/// multisampling, alpha or depth: egui anti-aliases its own shapes (feathering)
/// and needs neither. The browser keeps the first context's attributes, so
/// eframe's own `getContext("webgl2")` gets this one. On software rendering
/// (no GPU) multisampling would be most of each frame's cost. If WebGL2 is
/// missing, eframe falls back to WebGL1 with the browser's defaults.
fn prepare_webgl_context(canvas: &web_sys::HtmlCanvasElement) {
    let attributes = js_sys::Object::new();
    for (key, value) in [
        ("antialias", false),
        ("alpha", false),
        ("depth", false),
        ("stencil", false),
        ("premultipliedAlpha", true),
    ] {
        let _ = js_sys::Reflect::set(
            &attributes,
            &JsValue::from_str(key),
            &JsValue::from_bool(value),
        );
    }
    // An opaque canvas starts black; show the panel colour until egui's first paint.
    let context = canvas.get_context_with_context_options("webgl2", &attributes);
    if let Ok(Some(gl)) = context
        && let Ok(gl) = gl.dyn_into::<web_sys::WebGl2RenderingContext>()
    {
        let visuals = if media::browser_prefs().light {
            egui::Visuals::light()
        } else {
            egui::Visuals::dark()
        };
        let [r, g, b, _] = visuals.panel_fill.to_normalized_gamma_f32();
        gl.clear_color(r, g, b, 1.0);
        gl.clear(web_sys::WebGl2RenderingContext::COLOR_BUFFER_BIT);
    }
}

fn find_canvas() -> Option<web_sys::HtmlCanvasElement> {
    document()?
        .get_element_by_id(CANVAS_ID)?
        .dyn_into::<web_sys::HtmlCanvasElement>()
        .ok()
}

/// Names eframe's hidden text input beside the canvas (it takes the typed
/// characters for egui's text fields), which eframe leaves without a name
/// (WCAG 4.1.2; axe's rule `label`).
fn name_text_agent() {
    let Some(doc) = document() else { return };
    let Ok(Some(input)) = doc.query_selector(&format!("#{CANVAS_ID} ~ input[type=\"text\"]"))
    else {
        return;
    };
    let _ = input.set_attribute("aria-label", "text entry for the page's focused field");
}

fn remove_element(id: &str) {
    if let Some(el) = document().and_then(|d| d.get_element_by_id(id)) {
        el.remove();
    }
}

/// Writes `text` into the hidden error box and makes it visible.
fn show_error(text: &str) {
    if let Some(el) = document().and_then(|d| d.get_element_by_id(PANIC_ID)) {
        el.set_text_content(Some(text));
        // Ignore failures: there is nothing better to do inside a panic hook.
        let _ = el.remove_attribute("hidden");
    }
}

fn install_panic_hook() {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        show_error(&format!(
            "Limit Cycle Lab crashed; reload the page to start again.\n\n{info}"
        ));
        previous(info);
    }));
}
