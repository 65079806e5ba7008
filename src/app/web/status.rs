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
    static CLIP: std::cell::Cell<egui::Rect> = const { std::cell::Cell::new(egui::Rect::EVERYTHING) };
    static STATUS: RefCell<Status> = RefCell::new(Status::default());
    static LAYOUT: RefCell<BTreeMap<String, [f32; 4]>> = const { RefCell::new(BTreeMap::new()) };
    static BOUNDS: RefCell<BTreeMap<String, [f64; 4]>> = const { RefCell::new(BTreeMap::new()) };
    static TIMES: RefCell<BTreeMap<String, f64>> = const { RefCell::new(BTreeMap::new()) };
}

/// Records how long drawing the region `name` took this frame, ms.
pub fn record_time(name: &str, ms: f64) {
    TIMES.with(|t| {
        t.borrow_mut().insert(name.to_owned(), ms);
    });
}

/// Takes this frame's region times.
pub fn take_times() -> BTreeMap<String, f64> {
    TIMES.with(|t| std::mem::take(&mut *t.borrow_mut()))
}

/// Records a plot's data bounds and the screen rectangle of its plot area
/// (`NAME_area` in the layout), so tests can click a data point.
pub fn record_plot(name: &str, transform: &egui_plot::PlotTransform) {
    let b = transform.bounds();
    BOUNDS.with(|m| {
        m.borrow_mut().insert(
            name.to_owned(),
            [b.min()[0], b.max()[0], b.min()[1], b.max()[1]],
        );
    });
    record_rect(&format!("{name}_area"), *transform.frame());
}

/// Takes this frame's recorded plot bounds.
pub fn take_bounds() -> BTreeMap<String, [f64; 4]> {
    BOUNDS.with(|m| std::mem::take(&mut *m.borrow_mut()))
}

/// Records where `name` was drawn this frame (for `layout`): the part of
/// `rect` inside the current clip (set by [`set_clip`]); nothing when none of it is visible.
pub fn record_rect(name: &str, rect: egui::Rect) {
    let rect = rect.intersect(CLIP.with(|c| c.get()));
    if !rect.is_positive() {
        return;
    }
    LAYOUT.with(|l| {
        l.borrow_mut().insert(
            name.to_owned(),
            [rect.min.x, rect.min.y, rect.width(), rect.height()],
        );
    });
}

/// The visible area for [`record_rect`] until the next call: a region's rectangle,
/// or a scroll area's viewport.
pub fn set_clip(rect: egui::Rect) {
    CLIP.with(|c| c.set(rect));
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
