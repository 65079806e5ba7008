//! Browser file I/O: save text as a download, and pick a file with the
//! browser's file dialog. A picked file arrives asynchronously; the app takes
//! it with [`take_picked`] on a later frame.

use std::cell::RefCell;

use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

/// What a picked file is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Purpose {
    /// A policy file (`limit-cycle-lab/policy`).
    Policy,
    /// A learning-curve file (`limit-cycle-lab/learning-curve`).
    Curve,
}

/// A file the user picked: its purpose, name, and text (or why it could not be read).
#[derive(Clone, Debug)]
pub struct Picked {
    pub purpose: Purpose,
    pub name: String,
    pub text: Result<String, String>,
}

thread_local! {
    static PICKED: RefCell<Option<Picked>> = const { RefCell::new(None) };
}

/// The file picked since the last call, if any.
pub fn take_picked() -> Option<Picked> {
    PICKED.with(|p| p.borrow_mut().take())
}

/// A JavaScript error as text.
pub fn js_error(e: &JsValue) -> String {
    e.as_string().unwrap_or_else(|| format!("{e:?}"))
}

/// How long a download's blob URL lives, ms.
const REVOKE_AFTER_MS: i32 = 60_000;

/// Offers `text` as a download named `file_name` of type `mime`.
pub fn download(file_name: &str, mime: &str, text: &str) -> Result<(), String> {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no document")?;
    let parts = js_sys::Array::of1(&JsValue::from_str(text));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_str_sequence_and_options(&parts, &options)
        .map_err(|e| js_error(&e))?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(|e| js_error(&e))?;
    let anchor: web_sys::HtmlAnchorElement = document
        .create_element("a")
        .map_err(|e| js_error(&e))?
        .dyn_into()
        .map_err(|_| "not an anchor element")?;
    anchor.set_href(&url);
    anchor.set_download(file_name);
    anchor.click();
    // Revoke later: some browsers read the blob after click() returns.
    let revoke = Closure::once_into_js(move || {
        let _ = web_sys::Url::revoke_object_url(&url);
    });
    if let Some(w) = web_sys::window() {
        let _ = w.set_timeout_with_callback_and_timeout_and_arguments_0(
            revoke.unchecked_ref(),
            REVOKE_AFTER_MS,
        );
    }
    Ok(())
}

/// Opens the browser's file dialog for a `.json` file; the text arrives in
/// [`take_picked`]. `wake` is called once it has (to repaint).
pub fn pick_json(purpose: Purpose, wake: impl Fn() + 'static) -> Result<(), String> {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no document")?;
    let input: web_sys::HtmlInputElement = document
        .create_element("input")
        .map_err(|e| js_error(&e))?
        .dyn_into()
        .map_err(|_| "not an input element")?;
    input.set_type("file");
    input.set_accept(".json,application/json");
    let _ = input.set_attribute("style", "display:none");
    if let Some(body) = document.body() {
        body.append_child(&input).map_err(|e| js_error(&e))?;
    }
    let target = input.clone();
    let on_change = Closure::once_into_js(move || {
        let file = target.files().and_then(|f| f.get(0));
        target.remove();
        let Some(file) = file else {
            return;
        };
        let name = file.name();
        wasm_bindgen_futures::spawn_local(async move {
            let text = wasm_bindgen_futures::JsFuture::from(file.text())
                .await
                .map_err(|e| format!("could not read {name}: {}", js_error(&e)))
                .and_then(|v| v.as_string().ok_or_else(|| format!("{name} is not text")));
            PICKED.with(|p| {
                *p.borrow_mut() = Some(Picked {
                    purpose,
                    name,
                    text,
                });
            });
            wake();
        });
    });
    input.set_onchange(Some(on_change.unchecked_ref()));
    // A cancelled dialog fires "cancel" (no "change"): drop the input then too.
    let cancelled = input.clone();
    let on_cancel = Closure::once_into_js(move || cancelled.remove());
    let _ = input.add_event_listener_with_callback("cancel", on_cancel.unchecked_ref());
    input.click();
    Ok(())
}
