//! The bifurcation diagram (Garcia et al. 1998): θ at the last heel strikes
//! after transients against the slope γ; one row of dots is a period-one gait,
//! two rows a period-two gait. Drawn as the slopes are computed.

use egui::{RichText, Ui};
use egui_plot::{PlotPoints, Points, VLine};

use super::teaching_plot::teaching_plot;
use super::theme::color;
use crate::app::jobs::{BIFURCATION_RECORDED, BIFURCATION_TRANSIENT, Bifurcation, slope_count};
use crate::app::palette::bifurcation;

/// The diagram in `height` px, with the walker's slope marked; returns the points drawn.
pub fn bifurcation_plot_ui(ui: &mut Ui, b: Option<&Bifurcation>, slope: f64, height: f32) -> usize {
    let Some(b) = b else {
        ui.label("The bifurcation diagram is computed in the gait analysis section.");
        return 0;
    };
    if let Err(e) = &b.tracker {
        ui.colored_label(ui.visuals().error_fg_color, e);
        return 0;
    }
    let n = slope_count();
    let title = if b.next < n {
        format!("bifurcation: slope {}/{n}", b.next)
    } else {
        "bifurcation diagram".to_owned()
    };
    let hint = format!(
        "Each dot is θ at one of the last {BIFURCATION_RECORDED} heel strikes after \
         {BIFURCATION_TRANSIENT} strides: one row is a period-one gait, two rows a period-two \
         gait. Drag to pan, right-drag a box to zoom, double-click to reset."
    );
    ui.label(RichText::new(title)).on_hover_text(hint);
    let pts = b.points.clone();
    let drawn = pts.len();
    let (dots, line) = (
        color(ui, &bifurcation::POINTS),
        color(ui, &bifurcation::SLOPE),
    );
    teaching_plot(
        "bifurcation",
        height,
        "slope γ (rad)",
        "θ at heel strike (rad)",
    )
    .allow_drag(true)
    .allow_zoom(true)
    .allow_boxed_zoom(true)
    .include_x(0.0)
    .include_x(0.02)
    .show(ui, move |plot| {
        plot.points(
            Points::new("θ at heel strike", PlotPoints::from(pts))
                .radius(1.0)
                .color(dots),
        );
        plot.vline(VLine::new("the walker's slope", slope).color(line));
    });
    drawn
}
