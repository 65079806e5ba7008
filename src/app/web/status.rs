//! The published status (`lcl_status()`) and the layout of the last frame.
//!
//! The app writes a [`Status`] at the end of every frame into a thread-local
//! cell; the exported function reads it. wasm32 is single-threaded, so the
//! cell is the one place both sides share. The panels record where they drew
//! (only what is on screen) for browser tests, which click by these positions.
//! Names, times and plot bounds are kept under `&'static str` names and turned into the status'
//! maps only when `lcl_status()` is called, so a frame allocates nothing for them.

use std::cell::RefCell;

use crate::app::state::Status;

/// A name in `lcl_status().layout`, written out only when the status is read.
#[derive(Clone, Copy, Debug)]
pub enum RectName {
    /// The name as it is.
    Plain(&'static str),
    /// Two parts, e.g. `tab_` and `energy_plot`.
    Joined(&'static str, &'static str),
    /// A prefix and a number, e.g. `lesson_dot_` and 3.
    Numbered(&'static str, usize),
}

impl From<&'static str> for RectName {
    fn from(name: &'static str) -> Self {
        Self::Plain(name)
    }
}

impl std::fmt::Display for RectName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Plain(a) => f.write_str(a),
            Self::Joined(a, b) => write!(f, "{a}{b}"),
            Self::Numbered(a, i) => write!(f, "{a}{i}"),
        }
    }
}

/// What the last frame recorded besides the [`Status`] itself.
#[derive(Default)]
struct Recorded {
    layout: Vec<(RectName, [f32; 4])>,
    times: Vec<(&'static str, f64)>,
    bounds: Vec<(&'static str, [f64; 4])>,
}

thread_local! {
    static CLIP: std::cell::Cell<egui::Rect> = const { std::cell::Cell::new(egui::Rect::EVERYTHING) };
    static STATUS: RefCell<(Status, Recorded)> = RefCell::new(Default::default());
    /// This frame's records so far.
    static RECORDING: RefCell<Recorded> = RefCell::new(Recorded::default());
}

/// Records how long drawing the region `name` took this frame, ms.
pub fn record_time(name: &'static str, ms: f64) {
    RECORDING.with(|r| r.borrow_mut().times.push((name, ms)));
}

/// Records a plot's data bounds and the screen rectangle of its plot area
/// (`NAME_area` in the layout), so tests can click a data point.
pub fn record_plot(name: &'static str, transform: &egui_plot::PlotTransform) {
    let b = transform.bounds();
    let entry = (name, [b.min()[0], b.max()[0], b.min()[1], b.max()[1]]);
    RECORDING.with(|r| r.borrow_mut().bounds.push(entry));
    record_rect(RectName::Joined(name, "_area"), *transform.frame());
}

/// Records where `name` was drawn this frame (for `layout`): the part of
/// `rect` inside the current clip (set by [`set_clip`]); nothing when none of it is visible.
pub fn record_rect(name: impl Into<RectName>, rect: egui::Rect) {
    let rect = rect.intersect(CLIP.with(|c| c.get()));
    if !rect.is_positive() {
        return;
    }
    let entry = (
        name.into(),
        [rect.min.x, rect.min.y, rect.width(), rect.height()],
    );
    RECORDING.with(|r| r.borrow_mut().layout.push(entry));
}

/// The visible area for [`record_rect`] until the next call: a region's rectangle,
/// or a scroll area's viewport.
pub fn set_clip(rect: egui::Rect) {
    CLIP.with(|c| c.set(rect));
}

/// Records a collapsible section: `NAME_header`, and `NAME` when open.
pub fn record_section<R>(name: &'static str, shown: &egui::CollapsingResponse<R>) {
    record_rect(
        RectName::Joined(name, "_header"),
        shown.header_response.rect,
    );
    if let Some(body) = &shown.body_response {
        record_rect(name, body.rect);
    }
}

/// Replaces the published status, with this frame's rectangles, region
/// times and plot bounds; the next frame records into the old ones' storage.
pub fn publish(status: Status) {
    STATUS.with(|s| {
        let mut published = s.borrow_mut();
        published.0 = status;
        RECORDING.with(|r| {
            let mut recording = r.borrow_mut();
            std::mem::swap(&mut published.1, &mut recording);
            recording.layout.clear();
            recording.times.clear();
            recording.bounds.clear();
        });
    });
}

/// The published status as JSON.
pub fn to_json() -> String {
    STATUS.with(|s| {
        let (status, recorded) = &mut *s.borrow_mut();
        // Later records of a name replace earlier ones.
        status.layout = (recorded.layout.iter())
            .map(|(name, r)| (name.to_string(), *r))
            .collect();
        status.work_parts_ms = (recorded.times.iter())
            .map(|(name, ms)| ((*name).to_owned(), *ms))
            .collect();
        status.plot_bounds = (recorded.bounds.iter())
            .map(|(name, b)| ((*name).to_owned(), *b))
            .collect();
        serde_json::to_string(status).unwrap_or_else(|_| {
            r#"{"ready":false,"error":"status serialization failed"}"#.to_owned()
        })
    })
}
