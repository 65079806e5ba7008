//! The published status (`lcl_status()`) and the layout of the last frame.
//!
//! The app writes a [`Status`] at the end of every frame into a thread-local
//! cell; the exported function reads it. wasm32 is single-threaded, so the
//! cell is the one place both sides share. The panels record where they drew
//! (only what is on screen) for browser tests, which click by these positions.

use std::cell::RefCell;
use std::collections::BTreeMap;

use crate::app::state::Status;

thread_local! {
    static STATUS: RefCell<Status> = RefCell::new(Status::default());
    static LAYOUT: RefCell<BTreeMap<String, [f32; 4]>> = const { RefCell::new(BTreeMap::new()) };
}

/// Records where `name` was drawn this frame (for `layout`).
pub fn record_rect(name: &str, rect: egui::Rect) {
    LAYOUT.with(|l| {
        l.borrow_mut().insert(
            name.to_owned(),
            [rect.min.x, rect.min.y, rect.width(), rect.height()],
        );
    });
}

/// Records a collapsible section: `NAME_header`, and `NAME` when open.
pub fn record_section<R>(name: &str, shown: &egui::CollapsingResponse<R>) {
    record_rect(&format!("{name}_header"), shown.header_response.rect);
    if let Some(body) = &shown.body_response {
        record_rect(name, body.rect);
    }
}

/// Takes this frame's recorded rectangles.
pub fn take_layout() -> BTreeMap<String, [f32; 4]> {
    LAYOUT.with(|l| std::mem::take(&mut *l.borrow_mut()))
}

/// Replaces the published status.
pub fn publish(status: Status) {
    STATUS.with(|s| *s.borrow_mut() = status);
}

/// The published status as JSON.
pub fn to_json() -> String {
    STATUS.with(|s| {
        serde_json::to_string(&*s.borrow()).unwrap_or_else(|_| {
            r#"{"ready":false,"error":"status serialization failed"}"#.to_owned()
        })
    })
}
