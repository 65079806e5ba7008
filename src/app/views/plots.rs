//! Plots (egui_plot): the learning curve and what every small plot shares;
//! the stride's energies and torques are in [`super::stride_plots`], the
//! (θ, φ) plane in [`super::phase_plot`]. Each plot's key is drawn outside it
//! ([`key_row_ui`]), so no legend covers the data.

use egui::Ui;
use egui_plot::{FilledArea, Line, PlotPoints};

use super::help;
pub use super::plot_key::{KeyEntry, Mark, key_row_ui, tick_label};
pub use super::teaching_plot::small_plot;
use super::teaching_plot::teaching_plot;
use super::theme::{self, color};
use crate::app::jobs::CurvePoint;
use crate::app::palette::{Pattern, Swatch, learning_curve as lc, trials};

/// A line of `points` in palette swatch `s`'s colour (in `ui`'s theme) and dash.
pub fn swatch_line<'a>(ui: &Ui, name: &str, points: Vec<[f64; 2]>, s: &Swatch) -> Line<'a> {
    let line = Line::new(name.to_owned(), PlotPoints::from(points)).color(color(ui, s));
    match s.pattern {
        Pattern::Line(dash) => line.style(theme::line_style(dash)),
        _ => line,
    }
}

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
        KeyEntry::of(ui, &lc::NOISE_FREE, lc::NOISE_FREE.name),
        KeyEntry::of(ui, &lc::BATCH_MEAN, lc::BATCH_MEAN.name),
        KeyEntry::of(ui, &lc::BEST, lc::BEST.name),
    ];
    if band {
        entries.push(KeyEntry::of(ui, &lc::TRIALS_BAND, lc::TRIALS_BAND.name));
    }
    let summed = earlier.len() > EARLIER_IN_KEY;
    if summed {
        let name = format!("{} earlier runs (hover)", earlier.len());
        entries.push(KeyEntry::of(ui, &trials::nth(0), name));
    } else {
        for (i, (label, _)) in earlier.iter().enumerate() {
            entries.push(KeyEntry::of(ui, &trials::nth(i), label.clone()));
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
                let s = trials::nth(i);
                ui.horizontal(|ui| {
                    let key = KeyEntry::of(ui, &s, label.clone());
                    key_row_ui(ui, |_| {}, &[key]);
                });
            }
        });
    }
    extra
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
    let earlier: Vec<Line<'_>> = (earlier.into_iter().enumerate())
        .map(|(i, (label, pts))| swatch_line(ui, &label, pts, &trials::nth(i)).width(1.0))
        .collect();
    let band_fill = color(ui, &lc::TRIALS_BAND).gamma_multiply(0.2);
    let band = band.map(|(xs, lo, hi, m)| {
        let mean = swatch_line(ui, lc::TRIALS_BAND.name, m, &lc::TRIALS_BAND);
        (xs, lo, hi, mean)
    });
    let nf = swatch_line(ui, lc::NOISE_FREE.name, nf, &lc::NOISE_FREE).width(2.0);
    let mean = swatch_line(ui, lc::BATCH_MEAN.name, mean, &lc::BATCH_MEAN);
    let best = swatch_line(ui, lc::BEST.name, best, &lc::BEST);
    // Returns change in the third digit: scale to the data.
    teaching_plot("learning", height - key, "iteration", "return")
        .include_x(0.0)
        .show(ui, move |plot| {
            for line in earlier {
                plot.line(line);
            }
            if let Some((xs, lo, hi, m)) = band {
                plot.add(
                    FilledArea::new(lc::TRIALS_BAND.name, &xs, &lo, &hi).fill_color(band_fill),
                );
                plot.line(m);
            }
            plot.line(nf);
            plot.line(mean);
            plot.line(best);
        });
    drawn
}
