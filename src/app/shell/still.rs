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
//! such cache; the plots' `PlotCache` is the same idea.

use std::collections::BTreeMap;

use egui::{Rect, Sense, Ui};

use crate::app::record::{RectName, UiOut};
use crate::app::views::still::{self, FontsProbe, Painted, StillFrame};

/// After the student's last input (a key, a click, the pointer moving), s,
/// regions are drawn whole: egui's hover and open/close animations run
/// about a tenth of a second, a scroll's momentum a little longer.
pub const QUIET_S: f64 = 1.0;

/// A region's last drawing: where and how, what it painted and laid out,
/// and the layout records it made.
#[derive(Debug)]
struct Drawing {
    rect: Rect,
    scale: f32,
    dark: bool,
    painted: Painted,
    layout: Vec<(RectName, [f32; 4])>,
    bounds: Vec<(&'static str, [f64; 4])>,
}

/// The regions' last drawings, and what decides whether a frame may use them.
#[derive(Debug, Default)]
pub struct StillRegions {
    drawings: BTreeMap<&'static str, Drawing>,
    fonts: FontsProbe,
    /// egui's time of the last input, s.
    last_input_s: Option<f64>,
    /// This frame's decision.
    frame: StillFrame,
}

impl StillRegions {
    /// Decides for this frame (and notes it on `ctx` for [`still::part_ui`]);
    /// `tree` says whether it builds the accessibility tree, `acted` whether
    /// actions arrived or were asked for since the last frame (their effect
    /// shows in this one).
    pub fn frame(&mut self, ctx: &egui::Context, tree: bool, acted: bool) {
        let fonts_kept = self.fonts.kept(ctx);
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
        self.frame = StillFrame {
            replay: fonts_kept && quiet && !tree && !acted && !busy,
        };
        still::set_frame(ctx, self.frame);
    }

    /// Draws region `name` in `ui` with `add`, or repaints its last drawing
    /// when this frame allows it and the region is where it was, unhovered.
    pub fn region_ui(
        &mut self,
        ui: &mut Ui,
        out: &mut UiOut,
        name: &'static str,
        add: impl FnOnce(&mut Ui, &mut UiOut),
    ) {
        let rect = ui.max_rect();
        let (scale, dark) = (ui.ctx().pixels_per_point(), ui.visuals().dark_mode);
        let hovered = (ui.ctx().pointer_hover_pos()).is_some_and(|p| rect.expand(4.0).contains(p));
        let kept = (self.drawings.get(name))
            .filter(|d| d.rect == rect && d.scale == scale && d.dark == dark);
        if let (true, false, Some(d)) = (self.frame.replay, hovered, kept) {
            ui.allocate_rect(rect, Sense::hover());
            d.painted.repaint_ui(ui);
            out.rec.layout.extend_from_slice(&d.layout);
            out.rec.bounds.extend_from_slice(&d.bounds);
            return;
        }
        let (layout_start, bounds_start) = (out.rec.layout.len(), out.rec.bounds.len());
        let ((), painted) = Painted::record_ui(ui, |ui| add(ui, out));
        let drawing = Drawing {
            rect,
            scale,
            dark,
            painted,
            layout: out.rec.layout[layout_start..].to_vec(),
            bounds: out.rec.bounds[bounds_start..].to_vec(),
        };
        self.drawings.insert(name, drawing);
    }
}
