//! Regions repainted from their last drawing while nobody uses them: the
//! bars, the plot tabs, the lesson text and the lab's controls. Their
//! widgets are most of a frame's layout work, and between two of the
//! student's inputs nothing in them changes but a few figures (an
//! iteration count, a return). So a frame that builds no accessibility
//! tree ([`crate::app::a11y::TreeCadence`]), with no input in the last
//! [`QUIET_S`], no focused widget, no open popup and no button held,
//! repaints such a region from the shapes and layout records of its last
//! drawing, unless the pointer is over it or it moved. Every tree frame
//! draws them whole, so their figures are at most a tree's interval old,
//! and the screen-reader mirror always sees every widget. egui has no
//! such cache; [`crate::app::views::PlotCache`] is the same idea for a plot.

use std::collections::BTreeMap;

use egui::{Rect, Ui};

use crate::app::record::{RectName, UiOut};
use crate::app::views::painted::{FontsProbe, Painted};
use crate::app::views::still;
pub use crate::app::views::still::StillFrame;

/// After the student's last input (a key, a click, the pointer moving), s,
/// regions are drawn whole: egui's hover and open/close animations run
/// about a tenth of a second, a scroll's momentum a little longer.
pub const QUIET_S: f64 = 1.0;

/// A region's last drawing: its shapes and the layout records it made.
#[derive(Debug)]
struct Drawing {
    rect: Rect,
    scale: f32,
    dark: bool,
    /// Its shapes and widgets (a tap after a quiet while then presses the
    /// button it lands on).
    painted: Painted,
    layout: Vec<(RectName, [f32; 4])>,
    bounds: Vec<(&'static str, [f64; 4])>,
}

impl Default for Drawing {
    fn default() -> Self {
        Self {
            rect: Rect::NOTHING,
            scale: 0.0,
            dark: false,
            painted: Painted::default(),
            layout: Vec::new(),
            bounds: Vec::new(),
        }
    }
}

/// The regions' last drawings, and what decides whether a frame may use them.
#[derive(Debug, Default)]
pub struct StillRegions {
    drawings: BTreeMap<&'static str, Drawing>,
    fonts: FontsProbe,
    /// egui's time of the last input, s.
    last_input_s: Option<f64>,
}

impl StillRegions {
    /// Decides for this frame; `tree` says whether it builds the
    /// accessibility tree, `acted` whether actions arrived or were asked for
    /// since the last frame (their effect shows in this one).
    pub fn frame(&mut self, ctx: &egui::Context, tree: bool, acted: bool) -> StillFrame {
        let fonts_changed = !self.fonts.unchanged(ctx);
        let (now, input, held) =
            ctx.input(|i| (i.time, !i.raw.events.is_empty(), i.pointer.any_down()));
        if input || held {
            self.last_input_s = Some(now);
        }
        let quiet = self
            .last_input_s
            .is_none_or(|t| now - t >= QUIET_S || now < t);
        let busy = ctx.memory(|m| m.focused().is_some())
            || ctx.dragged_id().is_some()
            || egui::Popup::is_any_open(ctx);
        let calm = !fonts_changed && quiet && !acted && !busy;
        let frame = StillFrame {
            fonts_changed,
            calm,
            replay: calm && !tree,
        };
        still::set_frame(ctx, frame);
        frame
    }

    /// Draws region `name` in `ui` with `add`, or repaints its last drawing
    /// when `frame` allows it and the region is where it was, unhovered.
    pub fn region_ui(
        &mut self,
        ui: &mut Ui,
        out: &mut UiOut,
        frame: StillFrame,
        name: &'static str,
        add: impl FnOnce(&mut Ui, &mut UiOut),
    ) {
        let rect = ui.max_rect();
        let (scale, dark) = (ui.ctx().pixels_per_point(), ui.visuals().dark_mode);
        let hovered = (ui.ctx().pointer_hover_pos()).is_some_and(|p| rect.expand(4.0).contains(p));
        let kept = (self.drawings.get(name))
            .filter(|d| d.rect == rect && d.scale == scale && d.dark == dark);
        if let (true, false, Some(d)) = (frame.replay, hovered, kept) {
            d.painted.repaint_ui(ui, rect);
            out.rec.layout.extend_from_slice(&d.layout);
            out.rec.bounds.extend_from_slice(&d.bounds);
            return;
        }
        let (layout_start, bounds_start) = (out.rec.layout.len(), out.rec.bounds.len());
        let (painted, ()) = Painted::record_ui(ui, true, |ui| add(ui, out));
        let d = self.drawings.entry(name).or_default();
        (d.rect, d.scale, d.dark, d.painted) = (rect, scale, dark, painted);
        d.layout.clear();
        d.layout.extend_from_slice(&out.rec.layout[layout_start..]);
        d.bounds.clear();
        d.bounds.extend_from_slice(&out.rec.bounds[bounds_start..]);
    }
}
