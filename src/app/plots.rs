//! Plots (egui_plot): the current stride's energies and torques and the
//! learning curve; the phase portrait is in [`super::phase_plot`].

use egui::{Color32, Ui};
use egui_plot::{Corner, FilledArea, Legend, Line, LineStyle, Plot, PlotPoints, VLine};

use super::help;
use super::learn_job::CurvePoint;
use super::walker_sim::WalkerSim;

const CURSOR: Color32 = Color32::from_rgb(255, 190, 80);

pub(super) fn small_plot(id: &str, height: f32) -> Plot<'static> {
    Plot::new(id.to_owned())
        .height(height)
        .legend(Legend::default())
        .allow_scroll(false)
        .allow_zoom(false)
        .allow_drag(false)
        .allow_boxed_zoom(false)
}

/// Columns of the current stride's samples: time and one value per sample.
fn series(sim: &WalkerSim, value: impl Fn(&crate::sim::Sample) -> f64) -> Vec<[f64; 2]> {
    sim.stride()
        .map(|s| s.samples.iter().map(|p| [p.t, value(p)]).collect())
        .unwrap_or_default()
}

/// V, T and E = V + T over the current stride.
/// Height of the two lines of named quantities under the energy plot, px.
pub const ENERGY_FACTS_HEIGHT: f32 = 34.0;

/// V, T and E over the current stride, with the stride's work and
/// `energy_max` and the policy's `pf_budget` underneath.
pub fn energy_plot_ui(ui: &mut Ui, sim: &WalkerSim, pf_budget: Option<f64>, height: f32) {
    // V ≈ m_h g L dwarfs T, so V and E are drawn relative to the stride's start E₀.
    let e0 = sim
        .stride()
        .and_then(|s| s.samples.first())
        .map_or(0.0, |p| p.potential + p.kinetic);
    ui.label(format!("energy of this stride (J), E₀ = {e0:.4}"))
        .on_hover_text(help::ENERGY);
    let v = series(sim, |p| p.potential - e0);
    let t = series(sim, |p| p.kinetic);
    let e = series(sim, |p| p.potential + p.kinetic - e0);
    let now = sim.clock();
    small_plot("energy", height - ENERGY_FACTS_HEIGHT)
        .x_axis_label("t (s)")
        .show(ui, move |plot| {
            plot.line(Line::new("V − E₀", PlotPoints::from(v)));
            plot.line(Line::new("T", PlotPoints::from(t)));
            plot.line(Line::new("E − E₀", PlotPoints::from(e)).width(2.0));
            plot.vline(
                VLine::new("", now)
                    .color(CURSOR)
                    .style(LineStyle::dashed_loose()),
            );
        });
    let small = |t: String| egui::RichText::new(t).small();
    let (work, e_max) = sim
        .stride()
        .map_or((None, None), |s| (Some(s.work), Some(s.energy_max)));
    let fmt =
        |x: Option<f64>, digits: usize| x.map_or("–".to_owned(), |v| format!("{v:.digits$}"));
    ui.horizontal(|ui| {
        ui.label(small(format!("work {} J", fmt(work, 4))))
            .on_hover_text(
                "Actuator work ∫τ·q̇ dt over this stride (eq. 18); on flat ground it replaces \
             what the heel-strike impact dissipates.",
            );
        ui.label(small(format!("energy_max {} J", fmt(e_max, 4))))
            .on_hover_text(
                "energy_max: the largest total energy E = V + T during this stride, the \
             energy bound of Table 1 (Section 5.3).",
            );
    });
    ui.label(small(format!("pf_budget {} J", fmt(pf_budget, 4))))
        .on_hover_text(
            "pf_budget: max ψ − min ψ over the RBF supports, the most work the potential \
         field can ever do along any path: the energy bound a PF promises (Section 2.2). \
         None for the unconstrained form, which promises no bound.",
        );
}

/// τ_θ and τ_φ over the current stride.
pub fn torque_plot_ui(ui: &mut Ui, sim: &WalkerSim, height: f32) {
    ui.label("torques of this stride (N·m)")
        .on_hover_text(help::TORQUE);
    let ankle = series(sim, |p| p.torque[0]);
    let hip = series(sim, |p| p.torque[1]);
    let now = sim.clock();
    small_plot("torque", height)
        .x_axis_label("t (s)")
        .include_y(0.0)
        .show(ui, move |plot| {
            plot.line(Line::new("τ_θ", PlotPoints::from(ankle)));
            plot.line(Line::new("τ_φ", PlotPoints::from(hip)));
            plot.vline(
                VLine::new("", now)
                    .color(CURSOR)
                    .style(LineStyle::dashed_loose()),
            );
        });
}

/// What the learning plot shows besides the primary trial.
pub struct CurveExtras<'a> {
    /// Mean and std over the trials of the current run (with more than one trial).
    pub band: Option<(Vec<f64>, Vec<f64>)>,
    /// Earlier runs: label and mean curve.
    pub earlier: Vec<(&'a str, &'a [f64])>,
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
    ui.label("learning curve (return J)")
        .on_hover_text(help::CURVE);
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
    // Returns change in the third digit: scale to the data, legend out of the way.
    small_plot("learning", height)
        .legend(
            Legend::default()
                .position(Corner::RightBottom)
                .text_style(egui::TextStyle::Small)
                .background_alpha(0.35),
        )
        .x_axis_label("iteration")
        .include_x(0.0)
        .show(ui, move |plot| {
            for (label, pts) in earlier {
                plot.line(Line::new(label, PlotPoints::from(pts)).width(1.0));
            }
            if let Some((xs, lo, hi, m)) = band {
                plot.add(
                    FilledArea::new("trials mean ± std", &xs, &lo, &hi)
                        .fill_color(Color32::from_rgba_unmultiplied(120, 180, 255, 50)),
                );
                plot.line(
                    Line::new("trials mean ± std", PlotPoints::from(m))
                        .color(Color32::from_rgb(120, 180, 255))
                        .style(LineStyle::dashed_loose()),
                );
            }
            plot.line(Line::new("noise-free (trial 0)", PlotPoints::from(nf)).width(2.0));
            plot.line(Line::new("batch mean", PlotPoints::from(mean)));
            plot.line(Line::new("best", PlotPoints::from(best)).style(LineStyle::dashed_dense()));
        });
    drawn
}
