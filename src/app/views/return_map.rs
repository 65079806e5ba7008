//! The return map: θ at one heel strike against θ at the next, on the
//! Poincaré section φ = 2θ (docs/conventions.md "Analysis"; Garcia et al. 1998). The
//! stride map acts on three numbers, so the points (θ_k, θ_k+1) do not lie
//! on one curve: near a stable cycle with complex eigenvalues they spiral in
//! towards the period-one gait θ*, which lies on the slope-one line, and the
//! attractor's points show its period (two points mirrored about the line
//! after the first period doubling).

use egui::{Color32, RichText, TextStyle, Ui};
use egui_plot::{Line, LineStyle, MarkerShape, PlotBounds, PlotPoints, PlotUi, Points};

use super::plots::{KeyEntry, Mark, key_row_ui};
use super::teaching_plot::teaching_plot;
use super::theme::color;
use crate::app::jobs::{Attractor, Cycle};
use crate::app::palette::return_map as ink;
use crate::app::walker::WalkerSim;

/// What the return map shows.
#[derive(Clone, Copy, Debug)]
pub struct ReturnMapInputs<'a> {
    /// The walker, with its heel strikes since the last reset.
    pub sim: &'a WalkerSim,
    /// The period-one cycle of its model, if there is one.
    pub cycle: Option<&'a Cycle>,
    /// Where the walker settles at this model, if known.
    pub attractor: Option<&'a Attractor>,
    /// Height of the plot, its key beyond one row and its fact line, px.
    pub height: f32,
}

/// The last heel strikes the shown range is fitted to.
const RECENT_STRIDES: usize = 12;
/// Smallest half-width of the shown range, rad.
const MIN_HALF_SPAN: f64 = 0.002;
/// Margin around the data, as a share of its span.
const PAD: f64 = 0.15;

/// The map's colours in one theme.
#[derive(Clone, Copy)]
struct Inks {
    strides: Color32,
    diagonal: Color32,
    stable: Color32,
    unstable: Color32,
    attractor: Color32,
}

impl Inks {
    fn of(ui: &Ui) -> Self {
        Self {
            strides: color(ui, &ink::STRIDES),
            diagonal: color(ui, &ink::DIAGONAL),
            stable: color(ui, &ink::STABLE),
            unstable: color(ui, &ink::UNSTABLE),
            attractor: color(ui, &ink::ATTRACTOR),
        }
    }
}

/// The map's hover text.
const HELP: &str = "Each dot is one stride: θ_k at its heel strike against θ_k+1 at the next. The \
    stride map acts on three numbers (θ, dθ/dt, dφ/dt), so θ_k alone does not fix θ_k+1 and \
    the dots do not lie on one curve; near a stable cycle with complex eigenvalues they spiral \
    in towards θ*, which lies on the slope-one line. After the first period doubling (between \
    0.0149 and 0.0150 rad) the walker settles on two points mirrored about the slope-one line \
    (Garcia et al. 1998; thesis Section 5.3).";

/// What one frame draws, in rad.
struct Layers {
    pairs: Vec<[f64; 2]>,
    fixed: Option<([f64; 2], bool)>,
    attractor: Vec<[f64; 2]>,
    /// The shown square: [lo, hi] on both axes.
    range: [f64; 2],
    inks: Inks,
}

impl Layers {
    fn of(input: &ReturnMapInputs<'_>, inks: Inks) -> Self {
        let thetas: Vec<f64> = input.sim.heel_strikes().iter().map(|s| s.theta).collect();
        let pairs: Vec<[f64; 2]> = thetas.windows(2).map(|w| [w[0], w[1]]).collect();
        let recent = &thetas[thetas.len().saturating_sub(RECENT_STRIDES + 1)..];
        let fixed = input.cycle.map(|c| {
            let t = c.fixed_point.state.theta;
            ([t, t], c.fixed_point.stable())
        });
        let attractor: Vec<[f64; 2]> = input
            .attractor
            .map(|a| a.thetas.windows(2).map(|w| [w[0], w[1]]).collect())
            .unwrap_or_default();
        let range = range_of(recent, fixed.map(|f| f.0[0]), input.attractor);
        Self {
            pairs,
            fixed,
            attractor,
            range,
            inks,
        }
    }

    /// Points drawn: pairs, the slope-one line's ends, θ*, the attractor's.
    fn count(&self) -> usize {
        self.pairs.len() + 2 + usize::from(self.fixed.is_some()) + self.attractor.len()
    }

    fn draw(self, plot: &mut PlotUi<'_>) {
        let [lo, hi] = self.range;
        let inks = self.inks;
        plot.set_plot_bounds(PlotBounds::from_min_max([lo, lo], [hi, hi]));
        plot.line(
            Line::new("slope-one line", PlotPoints::from(vec![[lo, lo], [hi, hi]]))
                .color(inks.diagonal)
                .style(LineStyle::dashed_loose()),
        );
        if !self.attractor.is_empty() {
            plot.points(
                Points::new("attractor", PlotPoints::from(self.attractor))
                    .shape(MarkerShape::Circle)
                    .radius(7.0)
                    .filled(false)
                    .color(inks.attractor),
            );
        }
        plot.points(
            Points::new("strides", PlotPoints::from(self.pairs))
                .radius(2.5)
                .color(inks.strides),
        );
        if let Some((p, stable)) = self.fixed {
            let (color, shape) = if stable {
                (inks.stable, MarkerShape::Diamond)
            } else {
                (inks.unstable, MarkerShape::Cross)
            };
            plot.points(
                Points::new("θ*", PlotPoints::from(p))
                    .shape(shape)
                    .radius(6.0)
                    .color(color),
            );
        }
    }
}

/// The square [lo, hi] around the recent heel strikes, θ* and the
/// attractor, padded, at least 2 × [`MIN_HALF_SPAN`] wide.
fn range_of(recent: &[f64], fixed: Option<f64>, attractor: Option<&Attractor>) -> [f64; 2] {
    let all = recent
        .iter()
        .chain(fixed.iter())
        .chain(attractor.into_iter().flat_map(|a| a.thetas.iter()))
        .filter(|t| t.is_finite());
    let (lo, hi) = all.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), t| {
        (lo.min(*t), hi.max(*t))
    });
    if lo > hi {
        return [0.1, 0.3];
    }
    let mid = 0.5 * (lo + hi);
    let half = (0.5 * (hi - lo) * (1.0 + 2.0 * PAD)).max(MIN_HALF_SPAN);
    [mid - half, mid + half]
}

/// One line under the map: θ*, its largest |λ| and the attractor's period.
fn facts(cycle: Option<&Cycle>, attractor: Option<&Attractor>) -> String {
    let gait = cycle.map_or("no period-one gait".to_owned(), |c| {
        let fp = &c.fixed_point;
        let verdict = if fp.stable() { "stable" } else { "unstable" };
        format!(
            "θ* = {:.4} rad, |λ|max = {:.2}: {verdict}",
            fp.state.theta, fp.spectral_radius
        )
    });
    let settles = match attractor {
        None => String::new(),
        Some(a) if a.fall.is_some() => " · the walker falls".to_owned(),
        Some(
            a @ Attractor {
                period: Some(p), ..
            },
        ) => {
            let tight = if a.tight { " (tight tolerances)" } else { "" };
            format!(" · settles with period {p}{tight}")
        }
        Some(_) => " · no period ≤ 8 (chaotic or unsettled)".to_owned(),
    };
    format!("{gait}{settles}")
}

/// The return map with its key and a fact line; returns the points drawn.
pub fn return_map_ui(ui: &mut Ui, input: ReturnMapInputs<'_>) -> usize {
    let inks = Inks::of(ui);
    let mut key = vec![
        KeyEntry::new(Mark::Dot, inks.strides, "strides"),
        KeyEntry::new(Mark::Dashed, inks.diagonal, "θ_k+1 = θ_k"),
    ];
    if let Some(c) = input.cycle {
        key.push(if c.fixed_point.stable() {
            KeyEntry::new(Mark::Diamond, inks.stable, "θ* (stable)")
        } else {
            KeyEntry::new(Mark::Cross, inks.unstable, "θ* (unstable)")
        });
    }
    if let Some(a) = input.attractor.filter(|a| !a.thetas.is_empty()) {
        let name = a.period.map_or("attractor".to_owned(), |p| {
            format!("attractor (period {p})")
        });
        key.push(KeyEntry::new(Mark::Ring, inks.attractor, name));
    }
    let (extra, _) = key_row_ui(
        ui,
        |ui| {
            ui.label("return map θ_k → θ_k+1").on_hover_text(HELP);
        },
        &key,
    );
    let layers = Layers::of(&input, inks);
    let drawn = layers.count();
    let fact = ui.text_style_height(&TextStyle::Small) + ui.spacing().item_spacing.y;
    teaching_plot(
        "return_map",
        input.height - extra - fact,
        "θ_k (rad)",
        "θ_k+1 (rad)",
    )
    .show(ui, move |plot| layers.draw(plot));
    let text = facts(input.cycle, input.attractor);
    ui.add(egui::Label::new(RichText::new(text).small()).truncate())
        .on_hover_text(HELP);
    drawn
}
