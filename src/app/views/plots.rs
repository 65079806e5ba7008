//! Plots (egui_plot): the learning curve and what every small plot shares;
//! the stride's energies and torques are in [`super::stride_plots`], the
//! (θ, φ) plane in [`super::phase_plot`]. Each plot's key is drawn outside it
//! ([`key_row_ui`]), so no legend covers the data.

use egui::{Color32, Ui};
use egui_plot::{FilledArea, Line, LineStyle, PlotPoints};

use super::help;
pub use super::plot_key::{KeyEntry, Mark, key_row_ui, tick_label};
pub use super::teaching_plot::small_plot;
use super::teaching_plot::teaching_plot;
use crate::app::jobs::CurvePoint;

pub const RED: Color32 = Color32::from_rgb(230, 110, 100);
pub const BLUE: Color32 = Color32::from_rgb(110, 160, 240);
pub const GREEN: Color32 = Color32::from_rgb(160, 210, 90);
const ORANGE: Color32 = Color32::from_rgb(240, 170, 70);
const PURPLE: Color32 = Color32::from_rgb(200, 140, 240);
const BAND: Color32 = Color32::from_rgb(120, 180, 255);
/// Colours of earlier runs on the learning plot, in turn.
const EARLIER: [Color32; 4] = [
    Color32::from_rgb(150, 150, 150),
    Color32::from_rgb(90, 190, 180),
    Color32::from_rgb(200, 120, 160),
    Color32::from_rgb(190, 190, 110),
];

/// What the learning plot shows besides the primary trial.
pub struct CurveExtras<'a> {
    /// Mean and std over the trials of the current run (with more than one trial).
    pub band: Option<(Vec<f64>, Vec<f64>)>,
    /// Earlier runs: label and mean curve.
    pub earlier: Vec<(&'a str, &'a [f64])>,
}

/// Earlier runs named one by one in the key; more are summed up in one entry.
const EARLIER_IN_KEY: usize = 2;

/// The learning plot's title and key; earlier runs beyond
/// [`EARLIER_IN_KEY`] share one entry that names them on hover.
fn curve_key_ui(ui: &mut Ui, band: bool, earlier: &[(String, Vec<[f64; 2]>)]) -> f32 {
    let mut entries = vec![
        KeyEntry::new(Mark::Line, GREEN, "noise-free (trial 0)"),
        KeyEntry::new(Mark::Line, ORANGE, "batch mean"),
        KeyEntry::new(Mark::Dashed, PURPLE, "best"),
    ];
    if band {
        entries.push(KeyEntry::new(Mark::Band, BAND, "trials mean ± std"));
    }
    let summed = earlier.len() > EARLIER_IN_KEY;
    if summed {
        let name = format!("{} earlier runs (hover)", earlier.len());
        entries.push(KeyEntry::new(Mark::Line, earlier_color(0), name));
    } else {
        for (i, (label, _)) in earlier.iter().enumerate() {
            entries.push(KeyEntry::new(Mark::Line, earlier_color(i), label.clone()));
        }
    }
    let title = |ui: &mut Ui| {
        ui.label("learning curve (return J)")
            .on_hover_text(help::CURVE);
    };
    let (extra, responses) = key_row_ui(ui, title, &entries);
    if let (true, Some(r)) = (summed, responses.last()) {
        r.clone().on_hover_ui(|ui| {
            for (i, (label, _)) in earlier.iter().enumerate() {
                ui.colored_label(earlier_color(i), label);
            }
        });
    }
    extra
}

fn earlier_color(i: usize) -> Color32 {
    EARLIER[i % EARLIER.len()]
}

/// The learning curve: the primary trial's noise-free return, batch mean and
/// best; the trials' mean ± std band; earlier runs as thin lines (thesis
/// Figures 9 and 13 overlay PF and unconstrained). Returns the points drawn.
pub fn learning_plot_ui(
    ui: &mut Ui,
    curve: &[CurvePoint],
    extras: CurveExtras<'_>,
    height: f32,
) -> usize {
    let nf: Vec<[f64; 2]> = curve
        .iter()
        .map(|c| [c.iteration as f64, c.noise_free_return])
        .collect();
    let mean: Vec<[f64; 2]> = curve
        .iter()
        .filter_map(|c| c.batch_mean.map(|m| [c.iteration as f64, m]))
        .collect();
    let best: Vec<[f64; 2]> = curve
        .iter()
        .map(|c| [c.iteration as f64, c.best_return])
        .collect();
    let indexed = |ys: &[f64]| -> Vec<[f64; 2]> {
        ys.iter().enumerate().map(|(i, y)| [i as f64, *y]).collect()
    };
    let band = extras.band.map(|(m, sd)| {
        let xs: Vec<f64> = (0..m.len()).map(|i| i as f64).collect();
        let lo: Vec<f64> = m.iter().zip(&sd).map(|(a, b)| a - b).collect();
        let hi: Vec<f64> = m.iter().zip(&sd).map(|(a, b)| a + b).collect();
        (xs, lo, hi, indexed(&m))
    });
    let earlier: Vec<(String, Vec<[f64; 2]>)> = extras
        .earlier
        .iter()
        .map(|(label, ys)| ((*label).to_owned(), indexed(ys)))
        .collect();
    let drawn = nf.len()
        + mean.len()
        + best.len()
        + band.as_ref().map_or(0, |b| 3 * b.0.len())
        + earlier.iter().map(|e| e.1.len()).sum::<usize>();
    let key = curve_key_ui(ui, band.is_some(), &earlier);
    // Returns change in the third digit: scale to the data.
    teaching_plot("learning", height - key, "iteration", "return")
        .include_x(0.0)
        .show(ui, move |plot| {
            for (i, (label, pts)) in earlier.into_iter().enumerate() {
                plot.line(
                    Line::new(label, PlotPoints::from(pts))
                        .color(earlier_color(i))
                        .width(1.0),
                );
            }
            if let Some((xs, lo, hi, m)) = band {
                plot.add(
                    FilledArea::new("trials mean ± std", &xs, &lo, &hi)
                        .fill_color(Color32::from_rgba_unmultiplied(120, 180, 255, 50)),
                );
                plot.line(
                    Line::new("trials mean ± std", PlotPoints::from(m))
                        .color(BAND)
                        .style(LineStyle::dashed_loose()),
                );
            }
            plot.line(
                Line::new("noise-free (trial 0)", PlotPoints::from(nf))
                    .color(GREEN)
                    .width(2.0),
            );
            plot.line(Line::new("batch mean", PlotPoints::from(mean)).color(ORANGE));
            plot.line(
                Line::new("best", PlotPoints::from(best))
                    .color(PURPLE)
                    .style(LineStyle::dashed_dense()),
            );
        });
    drawn
}
