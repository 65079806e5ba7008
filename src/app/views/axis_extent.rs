//! [`LabelExtent`]: how far a plot drawing's labels reach out of its frame.
//! egui_plot sizes a drawing's axes by the tick labels of the drawing before
//! (`PlotMemory`'s axis thickness, which it keeps private), so a drawing is
//! settled, and may be repainted as it is, exactly when its labels need the
//! room the drawing before gave them. egui_plot (pinned at 0.38) places a
//! y tick label's right edge 4 px left of the frame and an x tick label's
//! top on the frame's bottom edge (`AxisWidget::add_tick_labels`); an axis
//! title is rotated (y) or lies below the x tick labels.

use egui::Rect;
use egui::epaint::TextShape;

use super::painted::Painted;

/// What egui_plot makes an axis' thickness of, read from a drawing's text.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LabelExtent {
    /// The widest text left of the frame (the y tick labels), px.
    left_px: f32,
    /// The tallest text below the frame (the x tick labels and title), px.
    below_px: f32,
    /// Whether an x tick label sits on the frame's bottom edge.
    x_ticks: bool,
    /// The tallest rotated text (the y axis' title), px.
    rotated_px: f32,
}

impl LabelExtent {
    /// The labels of `painted`, a plot drawing whose plot frame is `frame`.
    pub fn of(painted: &Painted, frame: Rect) -> Self {
        let mut e = Self::default();
        painted.for_each_text(|t| e.add(t, frame));
        e
    }

    fn add(&mut self, t: &TextShape, frame: Rect) {
        let size = t.galley.size();
        let r = Rect::from_min_size(t.pos, size);
        if t.angle != 0.0 {
            self.rotated_px = self.rotated_px.max(size.y);
        } else if r.max.x <= frame.min.x + 0.5 {
            self.left_px = self.left_px.max(size.x);
        } else if r.min.y >= frame.max.y - 0.5 {
            self.below_px = self.below_px.max(size.y);
            self.x_ticks |= (r.min.y - frame.max.y).abs() < 0.5;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::plot_cache::PlotCache;
    use egui_plot::{Line, Plot, PlotPoints};

    /// A plot of a line up to `top`, drawn through `cache` (not calm: new
    /// data is drawn in its frame); returns whether the cache drew it anew
    /// and, if it then counts as settled, the frame it drew in.
    fn through_cache(
        ctx: &egui::Context,
        cache: &mut PlotCache,
        top: f64,
    ) -> (bool, Option<egui::Rect>) {
        let mut anew = false;
        let _ = ctx.run_ui(egui::RawInput::default(), |ui| {
            cache.show_ui(ui, top.to_bits(), |ui, _| {
                anew = true;
                plot(ui, top)
            });
        });
        (anew, cache.settled_frame())
    }

    fn plot(ui: &mut egui::Ui, top: f64) -> egui_plot::PlotResponse<()> {
        Plot::new("p").height(120.0).width(200.0).show(ui, |p| {
            p.line(Line::new(
                "y",
                PlotPoints::from(vec![[0.0, 0.0], [1.0, top]]),
            ));
        })
    }

    /// The frame egui_plot draws the same plot in at its next drawing (in a
    /// scope, as the cache draws it, so the plot's id is the same).
    fn drawn_again(ctx: &egui::Context, top: f64) -> egui::Rect {
        let mut frame = egui::Rect::NOTHING;
        let _ = ctx.run_ui(egui::RawInput::default(), |ui| {
            frame = *ui.scope(|ui| plot(ui, top)).inner.transform.frame();
        });
        frame
    }

    #[test]
    fn a_drawing_counts_as_settled_only_if_egui_plot_would_keep_its_frame() {
        let ctx = egui::Context::default();
        let mut cache = PlotCache::default();
        let mut settled_at_once = 0;
        // Tops whose tick labels keep their width (1.1 → 1.2), widen
        // (→ 5000, → 1e6) and narrow again (→ 0.9).
        for top in [1.0, 1.1, 1.2, 5000.0, 5100.0, 1e6, 0.9, 0.95] {
            let (anew, settled) = through_cache(&ctx, &mut cache, top);
            assert!(anew, "new data is drawn in a frame that is not calm");
            settled_at_once += usize::from(settled.is_some());
            // Drawn anew until settled; then egui_plot keeps the frame.
            let mut frame = settled;
            for _ in 0..3 {
                if frame.is_some() {
                    break;
                }
                frame = through_cache(&ctx, &mut cache, top).1;
            }
            let frame = frame.expect("settled within three drawings");
            assert_eq!(
                frame,
                drawn_again(&ctx, top),
                "top {top}: settled, yet egui_plot moved the frame"
            );
            assert!(
                !through_cache(&ctx, &mut cache, top).0,
                "a settled drawing is repainted"
            );
        }
        // Labels as wide as the drawing before's need no second drawing (1.1,
        // 1.2, 5100, 0.95); the rule of the same data and frame settled none.
        assert!(
            settled_at_once >= 4,
            "only {settled_at_once} of 8 settled at once"
        );
    }
}
