//! [`LabelExtent`]: the axis thickness a plot drawing's labels ask for.
//! egui_plot sizes a drawing's axes by the labels of the drawing before
//! (`PlotMemory`'s axis thickness, which it keeps private), so a drawing is
//! settled, and may be repainted as it is, exactly when its labels ask for
//! the thickness the drawing before's asked for. This reads it back from the
//! text shapes as egui_plot (pinned at 0.38) computes it
//! (`AxisWidget::ui`, `add_tick_labels`), for plots with one x axis at the
//! bottom and one y axis at the left, as all of ours: a y tick label's right
//! edge is 4 px left of the frame and it asks for its width + 8 px; an x
//! tick label's top is on the frame's bottom edge and it asks for its
//! height; an axis title asks for 1.25 × its height, the y title rotated,
//! the x title at the strip's bottom, painted after the x tick labels. Text
//! of the plot's items is clipped to the frame and asks for nothing.

use egui::Rect;

use super::painted::Painted;

/// An axis title's room: its height and this share of it as a gap (`AXIS_LABEL_GAP`).
const TITLE_ROOM: f32 = 1.25;
/// Room on each side of a y tick label, px (`SIDE_MARGIN`).
const Y_TICK_MARGIN_PX: f32 = 4.0;

/// The thickness a drawing's labels ask egui_plot for, per axis, px.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LabelExtent {
    /// The x axis' strip below the frame.
    x_px: f32,
    /// The y axis' strip left of the frame.
    y_px: f32,
}

impl LabelExtent {
    /// The labels of `painted`, a plot drawing whose plot frame is `frame`
    /// and whose axes and frame fill `outer`.
    pub fn of(painted: &Painted, frame: Rect, outer: Rect) -> Self {
        let (mut x_ticks, mut y_ticks, mut y_title) = (0.0_f32, 0.0_f32, 0.0_f32);
        let mut x_texts = Vec::new();
        painted.for_each_text(|clip, t| {
            let size = t.galley.size();
            let r = Rect::from_min_size(t.pos, size);
            if clip == frame {
                // An item's text.
            } else if t.angle != 0.0 {
                y_title = y_title.max(TITLE_ROOM * size.y);
            } else if r.max.x <= frame.min.x + 0.5 {
                y_ticks = y_ticks.max(size.x + 2.0 * Y_TICK_MARGIN_PX);
            } else if r.min.y >= frame.max.y - 0.5 {
                x_texts.push(r);
            }
        });
        // The x title: painted last, its top 1.25 × its height above the strip's bottom.
        let title = x_texts
            .last()
            .copied()
            .filter(|r| (r.min.y - (outer.max.y - TITLE_ROOM * r.height())).abs() < 0.5);
        let ticks = &x_texts[..x_texts.len() - usize::from(title.is_some())];
        for r in ticks {
            x_ticks = x_ticks.max(r.height());
        }
        Self {
            x_px: x_ticks + title.map_or(0.0, |r| TITLE_ROOM * r.height()),
            y_px: y_ticks + y_title,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::plot_cache::PlotCache;
    use egui_plot::{Line, Plot, PlotPoints, Text};

    /// A plot to `top`, titled, its x ticks labelled if `ticks`.
    #[derive(Clone, Copy)]
    struct Shown {
        top: f64,
        ticks: bool,
    }

    /// One frame of `ctx` running `add` (its textures dropped).
    fn frame(ctx: &egui::Context, add: impl FnMut(&mut egui::Ui)) {
        ctx.run_ui(egui::RawInput::default(), add)
            .textures_delta
            .clear();
    }

    fn plot(ui: &mut egui::Ui, s: Shown) -> egui_plot::PlotResponse<()> {
        Plot::new("p")
            .height(120.0)
            .width(200.0)
            .x_axis_label("t (s)")
            .y_axis_label("y (m)")
            .x_axis_formatter(move |m, _| {
                if s.ticks {
                    format!("{}", m.value)
                } else {
                    String::new()
                }
            })
            .show(ui, |p| {
                p.line(Line::new(
                    "y",
                    PlotPoints::from(vec![[0.0, 0.0], [1.0, s.top]]),
                ));
                // An item's text left of the frame, wider than any tick label.
                p.set_plot_bounds_x(0.0..=1.0);
                let at = egui_plot::PlotPoint::new(-0.1, 0.5 * s.top);
                let note = Text::new("note", at, "a note wider than a label");
                p.text(note.anchor(egui::Align2::RIGHT_CENTER));
            })
    }

    /// `s` drawn through `cache` (not calm: new data is drawn in its
    /// frame): whether the cache drew it anew, and, if it then counts as
    /// settled, the frame it drew in.
    fn through_cache(
        ctx: &egui::Context,
        cache: &mut PlotCache,
        s: Shown,
    ) -> (bool, Option<egui::Rect>) {
        let mut anew = false;
        let key = s.top.to_bits() ^ u64::from(s.ticks);
        frame(ctx, |ui| {
            cache.show_ui(ui, key, |ui, _| {
                anew = true;
                plot(ui, s)
            });
        });
        (anew, cache.settled_frame())
    }

    /// The frame egui_plot draws the same plot in at its next drawing (in a
    /// scope, as the cache draws it, so the plot's id is the same).
    fn drawn_again(ctx: &egui::Context, s: Shown) -> egui::Rect {
        let mut drawn = egui::Rect::NOTHING;
        frame(ctx, |ui| {
            drawn = *ui.scope(|ui| plot(ui, s)).inner.transform.frame();
        });
        drawn
    }

    #[test]
    fn a_drawing_counts_as_settled_only_if_egui_plot_would_keep_its_frame() {
        let ctx = egui::Context::default();
        let mut cache = PlotCache::default();
        let mut settled_at_once = 0;
        // Tops whose tick labels keep their width (1.1 → 1.2), widen
        // (→ 5000, → 1e6) and narrow again (→ 0.9); x tick labels that
        // vanish for a while and come back while the y labels stay (the x
        // title alone is taller than egui_plot's least axis strip).
        let shown = [
            (1.0, true),
            (1.1, true),
            (1.2, true),
            (5000.0, true),
            (5100.0, true),
            (1e6, true),
            (0.9, true),
            (1.1, false),
            (1.2, false),
            (1.1, true),
            (1.2, true),
        ];
        for (top, ticks) in shown {
            let s = Shown { top, ticks };
            let (anew, settled) = through_cache(&ctx, &mut cache, s);
            assert!(anew, "new data is drawn in a frame that is not calm");
            settled_at_once += usize::from(settled.is_some());
            // Drawn anew until settled; then egui_plot keeps the frame.
            let mut drawn = settled;
            for _ in 0..3 {
                if drawn.is_some() {
                    break;
                }
                drawn = through_cache(&ctx, &mut cache, s).1;
            }
            let drawn = drawn.expect("settled within three drawings");
            assert_eq!(
                drawn,
                drawn_again(&ctx, s),
                "top {top}, ticks {ticks}: settled, yet egui_plot moved the frame"
            );
            assert!(
                !through_cache(&ctx, &mut cache, s).0,
                "a settled drawing is repainted"
            );
        }
        // Labels that ask for the room the drawing before's did need no
        // second drawing; the rule of the same data and frame settled none.
        assert!(
            settled_at_once >= 5,
            "only {settled_at_once} of {} settled at once",
            shown.len()
        );
    }
}
