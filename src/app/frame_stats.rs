//! Frame-time diagnostics: the last frame-to-frame intervals from a
//! millisecond clock (`performance.now()` in the browser), their mean and p95.

use std::collections::VecDeque;

/// Intervals kept.
pub const WINDOW: usize = 120;

/// A rolling window of frame intervals, ms.
#[derive(Clone, Debug, Default)]
pub struct FrameStats {
    last_ms: Option<f64>,
    intervals: VecDeque<f64>,
}

impl FrameStats {
    /// Records a frame that started at `now_ms`.
    pub fn tick(&mut self, now_ms: f64) {
        if let Some(last) = self.last_ms {
            let dt = now_ms - last;
            if dt.is_finite() && dt >= 0.0 {
                if self.intervals.len() == WINDOW {
                    self.intervals.pop_front();
                }
                self.intervals.push_back(dt);
            }
        }
        self.last_ms = Some(now_ms);
    }

    /// Intervals recorded (at most [`WINDOW`]).
    pub fn len(&self) -> usize {
        self.intervals.len()
    }

    /// Mean interval, ms.
    pub fn mean(&self) -> Option<f64> {
        let n = self.intervals.len();
        (n > 0).then(|| self.intervals.iter().sum::<f64>() / n as f64)
    }

    /// 95th percentile (nearest rank), ms.
    pub fn p95(&self) -> Option<f64> {
        let mut v: Vec<f64> = self.intervals.iter().copied().collect();
        if v.is_empty() {
            return None;
        }
        v.sort_by(f64::total_cmp);
        let rank = (0.95 * v.len() as f64).ceil() as usize;
        v.get(rank.clamp(1, v.len()) - 1).copied()
    }
}

/// The collapsible "diagnostics" section.
pub fn diagnostics_ui(ui: &mut egui::Ui, stats: &FrameStats, drawn: &str) {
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
            ui.label(egui::RichText::new(drawn).small());
        });
    super::status::record_section("diagnostics", &shown);
    shown
        .header_response
        .on_hover_text("Frame timing and what the plots drew (also in lcl_status()).");
}
