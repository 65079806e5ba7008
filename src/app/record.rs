//! What the UI hands back from a frame ([`UiOut`]): the [`Action`]s it asked
//! for, and a [`Recorder`] of what it drew for `lcl_status()` (where each
//! region and control landed, the regions' drawing times, some plots' data
//! bounds, the drawn counts). One value is passed down the UI each frame; the
//! web glue publishes its records, a native test reads them. Names are kept as
//! `&'static str` parts and joined only when the status is read, so a frame
//! allocates nothing for them.

use crate::app::state::{Action, Drawn, Status};

/// A name in `lcl_status().layout`, written out only when the status is read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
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

/// A frame's records for `lcl_status()`.
#[derive(Clone, Debug)]
pub struct Recorder {
    /// Where things were drawn: `[x, y, w, h]` in points, the visible part only.
    pub layout: Vec<(RectName, [f32; 4])>,
    /// How long regions took to draw, ms.
    pub times: Vec<(&'static str, f64)>,
    /// Plots' data bounds `[x_min, x_max, y_min, y_max]`.
    pub bounds: Vec<(&'static str, [f64; 4])>,
    /// What the plots drew.
    pub drawn: Drawn,
    /// The visible area that [`Recorder::rect`] clips to.
    clip: egui::Rect,
}

impl Default for Recorder {
    fn default() -> Self {
        Self {
            layout: Vec::new(),
            times: Vec::new(),
            bounds: Vec::new(),
            drawn: Drawn::default(),
            clip: egui::Rect::EVERYTHING,
        }
    }
}

impl Recorder {
    /// Records where `name` was drawn: the part of `rect` inside the current
    /// clip ([`Recorder::set_clip`]); nothing when none of it is visible.
    pub fn rect(&mut self, name: impl Into<RectName>, rect: egui::Rect) {
        let rect = rect.intersect(self.clip);
        if rect.is_positive() {
            let r = [rect.min.x, rect.min.y, rect.width(), rect.height()];
            self.layout.push((name.into(), r));
        }
    }

    /// Records how long drawing `name` took, ms.
    pub fn time(&mut self, name: &'static str, ms: f64) {
        self.times.push((name, ms));
    }

    /// Records a plot's data bounds and its plot area (`NAME_area`), so a
    /// test can click a data point.
    pub fn plot(&mut self, name: &'static str, transform: &egui_plot::PlotTransform) {
        let b = transform.bounds();
        let entry = (name, [b.min()[0], b.max()[0], b.min()[1], b.max()[1]]);
        self.bounds.push(entry);
        self.rect(RectName::Joined(name, "_area"), *transform.frame());
    }

    /// Records a collapsible section: `NAME_header`, and `NAME` when open.
    pub fn section<R>(&mut self, name: &'static str, shown: &egui::CollapsingResponse<R>) {
        let header = shown.header_response.rect;
        self.rect(RectName::Joined(name, "_header"), header);
        if let Some(body) = &shown.body_response {
            self.rect(name, body.rect);
        }
    }

    /// The visible area for [`Recorder::rect`] until the next call: a
    /// region's rectangle, or a scroll area's viewport.
    pub fn set_clip(&mut self, rect: egui::Rect) {
        self.clip = rect;
    }

    /// Where `name` was last drawn, `[x, y, w, h]` (later records win).
    pub fn find(&self, name: &str) -> Option<[f32; 4]> {
        let hit = self
            .layout
            .iter()
            .rev()
            .find(|(n, _)| n.to_string() == name);
        hit.map(|(_, r)| *r)
    }

    /// Writes the records into `status`' layout, region times, plot bounds and
    /// drawn counts (later records of a name replace earlier ones).
    pub fn fill(&self, status: &mut Status) {
        status.layout = (self.layout.iter())
            .map(|(name, r)| (name.to_string(), *r))
            .collect();
        status.work_parts_ms = (self.times.iter())
            .map(|(name, ms)| ((*name).to_owned(), *ms))
            .collect();
        status.plot_bounds = (self.bounds.iter())
            .map(|(name, b)| ((*name).to_owned(), *b))
            .collect();
        status.drawn = self.drawn;
    }

    /// Empties the records for the next frame, keeping their storage.
    pub fn clear(&mut self) {
        self.layout.clear();
        self.times.clear();
        self.bounds.clear();
        self.drawn = Drawn::default();
        self.clip = egui::Rect::EVERYTHING;
    }
}

/// What the UI asks for and records in one frame.
#[derive(Debug, Default)]
pub struct UiOut {
    /// The actions, in the order they were asked for.
    pub actions: Vec<Action>,
    /// The records for `lcl_status()`.
    pub rec: Recorder,
}

impl UiOut {
    /// Asks for `a` (applied after the frame is drawn).
    pub fn send(&mut self, a: Action) {
        self.actions.push(a);
    }
}
