//! The collapsible "diagnostics" section: frame timing, where learning runs,
//! and what the plots drew (also in `lcl_status()`).

use crate::app::lab::Lab;
use crate::app::record::UiOut;
use crate::app::report::{drawn_line, learning_line};
use crate::app::state::Drawn;

/// The collapsible "diagnostics" section; its lines are made only when it is open.
pub fn diagnostics_ui(ui: &mut egui::Ui, lab: &Lab, drawn: &Drawn, out: &mut UiOut) {
    let stats = &lab.res.frames;
    let shown = egui::CollapsingHeader::new("diagnostics")
        .default_open(false)
        .show(ui, |ui| {
            let fmt = |x: Option<f64>| x.map_or("–".to_owned(), |v| format!("{v:.1} ms"));
            ui.label(format!(
                "frame interval over the last {} frames\nmean {}   p95 {}",
                stats.len(),
                fmt(stats.mean()),
                fmt(stats.p95())
            ))
            .on_hover_text(
                "Time between frames from performance.now(); the browser paints at most at \
                 the display rate (16.7 ms at 60 Hz), so larger values mean dropped frames.",
            );
            ui.label(format!(
                "app work per frame (simulation, learning, layout): p95 {}",
                fmt(stats.work_p95())
            ))
            .on_hover_text(
                "Time spent in the app's update per frame; the rest of a frame interval is \
                 egui's tessellation and the browser's WebGL painting (slow without a GPU).",
            );
            ui.label(learning_line(lab)).on_hover_text(
                "Learning runs in web workers beside the drawing (workers=N in the URL sets \
                 how many; workers=0 runs it in slices of the page's own frames).",
            );
            ui.label(egui::RichText::new(drawn_line(drawn)).small());
        });
    out.rec.section("diagnostics", &shown);
    shown
        .header_response
        .on_hover_text("Frame timing and what the plots drew (also in lcl_status()).");
}
