//! Browser file I/O: save text as a download, and pick a file with the
//! browser's file dialog. A picked file's bytes arrive asynchronously; the
//! app takes them with [`take_picked`] on a later frame, as an action that
//! decodes them by the same rules as the CLI.

use std::cell::RefCell;

use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

use crate::app::state::{Action, FilePurpose};

/// The largest file read, bytes (the core's cap for policy and curve files).
const MAX_FILE_BYTES: f64 = 64.0 * 1024.0 * 1024.0;

thread_local! {
    static PICKED: RefCell<Vec<Action>> = const { RefCell::new(Vec::new()) };
}

/// The files picked since the last call, as [`Action::FileOpened`].
pub fn take_picked() -> Vec<Action> {
    PICKED.with(|p| std::mem::take(&mut *p.borrow_mut()))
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
pub fn pick_json(purpose: FilePurpose, wake: impl Fn() + 'static) -> Result<(), String> {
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
        let size = file.size();
        wasm_bindgen_futures::spawn_local(async move {
            let bytes = if size > MAX_FILE_BYTES {
                Err(format!(
                    "{name} is {:.0} MiB, more than the {:.0} MiB a file may have",
                    size / 1048576.0,
                    MAX_FILE_BYTES / 1048576.0
                ))
            } else {
                wasm_bindgen_futures::JsFuture::from(file.array_buffer())
                    .await
                    .map(|b| js_sys::Uint8Array::new(&b).to_vec())
                    .map_err(|e| format!("could not read {name}: {}", js_error(&e)))
            };
            PICKED.with(|p| {
                p.borrow_mut().push(Action::FileOpened {
                    purpose,
                    name,
                    bytes,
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
