//! What the browser says about the student, from CSS media queries:
//! `prefers-color-scheme` and `prefers-reduced-motion` (read once, when the
//! page opens). Through `window.matchMedia` by reflection, so no web-sys
//! feature is needed for it.

use wasm_bindgen::{JsCast as _, JsValue};

use crate::app::startup::BrowserPrefs;

/// Whether the media query `query` matches (false where it cannot be asked).
fn matches(query: &str) -> bool {
    let Some(window) = web_sys::window() else {
        return false;
    };
    let Ok(match_media) = js_sys::Reflect::get(&window, &JsValue::from_str("matchMedia")) else {
        return false;
    };
    let Ok(match_media) = match_media.dyn_into::<js_sys::Function>() else {
        return false;
    };
    match_media
        .call1(&window, &JsValue::from_str(query))
        .and_then(|list| js_sys::Reflect::get(&list, &JsValue::from_str("matches")))
        .is_ok_and(|m| m.as_bool() == Some(true))
}

/// The browser's colour scheme and motion preference.
pub fn browser_prefs() -> BrowserPrefs {
    BrowserPrefs {
        light: matches("(prefers-color-scheme: light)"),
        reduced_motion: matches("(prefers-reduced-motion: reduce)"),
    }
}
