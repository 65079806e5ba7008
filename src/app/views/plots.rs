//! Plots (egui_plot): the learning curve and what every small plot shares;
//! the stride's energies and torques are in [`super::stride_plots`], the
//! (θ, φ) plane in [`super::phase_plot`]. Each plot's key is drawn outside it
//! ([`key_row_ui`]), so no legend covers the data.

use std::hash::Hash;

use egui::Ui;
use egui_plot::{FilledArea, Line, PlotPoints, PlotResponse};

use super::help;
use super::plot_cache::{PlotCache, hash_f64s, key_of};
pub use super::plot_key::{KeyEntry, Mark, key_row_ui, tick_label};
use super::still;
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
fn curve_key_ui(ui: &mut Ui, band: bool, earlier: &[&str]) -> f32 {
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
        for (i, label) in earlier.iter().enumerate() {
            entries.push(KeyEntry::of(ui, &trials::nth(i), (*label).to_owned()));
        }
    }
    let title = |ui: &mut Ui| {
        ui.label("learning curve (return J)")
            .on_hover_text(help::CURVE);
    };
    let (extra, responses) = key_row_ui(ui, title, &entries);
    if let (true, Some(r)) = (summed, responses.last()) {
        r.clone().on_hover_ui(|ui| {
            for (i, label) in earlier.iter().enumerate() {
                let s = trials::nth(i);
                ui.horizontal(|ui| {
                    let key = KeyEntry::of(ui, &s, (*label).to_owned());
                    key_row_ui(ui, |_| {}, &[key]);
                });
            }
        });
    }
    extra
}

/// The learning curve: the primary trial's noise-free return, batch mean and
/// best; the trials' mean ± std band; earlier runs as thin lines (thesis
/// Figures 9 and 13 overlay PF and unconstrained), drawn from `cache` while
/// they are unchanged. Returns the points drawn.
pub fn learning_plot_ui(
    ui: &mut Ui,
    cache: &mut PlotCache,
    curve: &[CurvePoint],
    extras: CurveExtras<'_>,
    height: f32,
) -> usize {
    let band = extras.band.as_ref();
    let drawn = 3 * curve.len() - curve.iter().filter(|c| c.batch_mean.is_none()).count()
        + band.map_or(0, |b| 3 * b.0.len())
        + extras.earlier.iter().map(|e| e.1.len()).sum::<usize>();
    let labels: Vec<&str> = extras.earlier.iter().map(|e| e.0).collect();
    let has_band = band.is_some();
    let shows = key_of(|h| (has_band, &labels).hash(h));
    let key_height = still::part_ui(ui, "curve_key", shows, |ui| {
        curve_key_ui(ui, has_band, &labels)
    });
    let height = height - key_height;
    let key = key_of(|h| {
        hash_f64s(h, [f64::from(height)]);
        for c in curve {
            (c.iteration, c.batch_mean.map(f64::to_bits)).hash(h);
            hash_f64s(h, [c.noise_free_return, c.best_return]);
        }
        if let Some((m, sd)) = band {
            hash_f64s(h, m.iter().chain(sd).copied());
        }
        for (label, ys) in &extras.earlier {
            label.hash(h);
            hash_f64s(h, ys.iter().copied());
        }
    });
    cache.show_ui(ui, key, |ui, _| curve_plot_ui(ui, curve, &extras, height));
    drawn
}

/// The learning curve's plot itself, `height` px high.
fn curve_plot_ui(
    ui: &mut Ui,
    curve: &[CurvePoint],
    extras: &CurveExtras<'_>,
    height: f32,
) -> PlotResponse<()> {
    let at = |f: fn(&CurvePoint) -> Option<f64>| -> Vec<[f64; 2]> {
        (curve.iter())
            .filter_map(|c| f(c).map(|y| [c.iteration as f64, y]))
            .collect()
    };
    let indexed = |ys: &[f64]| -> Vec<[f64; 2]> {
        ys.iter().enumerate().map(|(i, y)| [i as f64, *y]).collect()
    };
    let earlier: Vec<Line<'_>> = (extras.earlier.iter().enumerate())
        .map(|(i, (label, ys))| swatch_line(ui, label, indexed(ys), &trials::nth(i)).width(1.0))
        .collect();
    let band_fill = color(ui, &lc::TRIALS_BAND).gamma_multiply(0.2);
    let band = extras.band.as_ref().map(|(m, sd)| {
        let xs: Vec<f64> = (0..m.len()).map(|i| i as f64).collect();
        let lo: Vec<f64> = m.iter().zip(sd).map(|(a, b)| a - b).collect();
        let hi: Vec<f64> = m.iter().zip(sd).map(|(a, b)| a + b).collect();
        let mean = swatch_line(ui, lc::TRIALS_BAND.name, indexed(m), &lc::TRIALS_BAND);
        (xs, lo, hi, mean)
    });
    let nf = at(|c| Some(c.noise_free_return));
    let nf = swatch_line(ui, lc::NOISE_FREE.name, nf, &lc::NOISE_FREE).width(2.0);
    let mean = swatch_line(
        ui,
        lc::BATCH_MEAN.name,
        at(|c| c.batch_mean),
        &lc::BATCH_MEAN,
    );
    let best = swatch_line(ui, lc::BEST.name, at(|c| Some(c.best_return)), &lc::BEST);
    // Returns change in the third digit: scale to the data.
    teaching_plot("learning", height, "iteration", "return")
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
        })
}
