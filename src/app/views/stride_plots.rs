//! The current stride's energies and torques over time, with the walker's
//! clock as a dashed cursor. A stride's curves are computed when it starts,
//! so each plot is drawn once a stride ([`PlotCache`]) and only the cursor
//! moves between.

use egui::{Color32, RichText, TextStyle, Ui};
use egui_plot::{LineStyle, PlotPoint, PlotResponse, PlotTransform, VLine};

use super::help;
use super::plot_cache::{Drawn, PlotCache, hash_f64s, key_of};
use super::plots::{KeyEntry, key_row_ui, swatch_line};
use super::still;
use super::teaching_plot::teaching_plot;
use super::theme::color;
use crate::app::jobs::PfBudget;
use crate::app::palette::{energy, torques};
use crate::app::walker::WalkerSim;
use crate::sim::Sample;

/// The cursor's dots as egui_plot's `LineStyle::dotted_dense` draws them:
/// their spacing and radius, px.
const DOTS: (f32, f32) = (5.0, 1.0);

/// The stride's samples (none before the first stride).
fn samples(sim: &WalkerSim) -> &[Sample] {
    sim.stride().map_or(&[], |s| s.samples.as_slice())
}

/// Columns of the current stride's samples: time and one value per sample.
fn series(sim: &WalkerSim, value: impl Fn(&Sample) -> f64) -> Vec<[f64; 2]> {
    samples(sim).iter().map(|p| [p.t, value(p)]).collect()
}

/// The cursor time when it lies outside the samples' time span (it then
/// widens the plot's range, so it is part of what the plot shows); else none.
fn cursor_outside(sim: &WalkerSim) -> Option<f64> {
    let now = sim.clock();
    match (samples(sim).first(), samples(sim).last()) {
        (Some(a), Some(b)) if (a.t..=b.t).contains(&now) => None,
        _ => Some(now),
    }
}

/// A time the plots include: the cursor's when outside the samples, else the
/// first sample's (which changes nothing).
fn x_included(sim: &WalkerSim) -> f64 {
    cursor_outside(sim)
        .or_else(|| samples(sim).first().map(|p| p.t))
        .unwrap_or(0.0)
}

/// A plot of one stride's curves, from `cache` while they are unchanged;
/// `key` hashes the curves. The cursor at the walker's clock goes on top.
fn stride_plot_ui(
    ui: &mut Ui,
    cache: &mut PlotCache,
    key: u64,
    sim: &WalkerSim,
    plot: impl FnOnce(&mut Ui, Option<f64>) -> PlotResponse<()>,
) {
    let outside = cursor_outside(sim);
    let key = key_of(|h| {
        std::hash::Hash::hash(&key, h);
        hash_f64s(h, outside);
    });
    let now = sim.clock();
    let cursor = color(ui, &energy::CURSOR);
    match cache.show_ui(ui, key, |ui, whole| plot(ui, whole.then_some(now))) {
        Drawn::Whole => {}
        Drawn::Still(t) => paint_cursor(ui, &t, now, cursor),
    }
}

/// The cursor as egui_plot's dotted `VLine` draws it, over the plot area.
fn paint_cursor(ui: &Ui, t: &PlotTransform, now: f64, color: Color32) {
    let b = t.bounds();
    let ends = [
        t.position_from_point(&PlotPoint::new(now, b.min()[1])),
        t.position_from_point(&PlotPoint::new(now, b.max()[1])),
    ];
    let painter = ui.painter().with_clip_rect(*t.frame());
    painter.extend(egui::Shape::dotted_line(&ends, color, DOTS.0, DOTS.1));
}

/// The cursor as a plot item (when the plot is drawn whole).
fn cursor_line(ui: &Ui, now: f64) -> VLine {
    VLine::new("", now)
        .color(color(ui, &energy::CURSOR))
        .style(LineStyle::dotted_dense())
}

/// A plot's title (with its tooltip) and key above it, repainted while still
/// ([`still::part_ui`]); the key's extra height.
fn title_key_ui(ui: &mut Ui, (title, tip): (&str, &str), key: &[KeyEntry]) -> f32 {
    still::part_ui(ui, ("title_key", title), 0, |ui| {
        let title = |ui: &mut Ui| {
            ui.label(title).on_hover_text(tip);
        };
        key_row_ui(ui, title, key).0
    })
}

/// A one-line small label, cut with "…" if the column is narrow.
fn fact_ui(ui: &mut Ui, text: String, hover: &str) {
    ui.add(egui::Label::new(RichText::new(text).small()).truncate())
        .on_hover_text(hover);
}

/// What the energy plot's footer shows besides E₀ and the highest E.
#[derive(Clone, Debug)]
pub struct EnergyFacts {
    /// A controller acts: its work this stride.
    pub work: bool,
    /// The potential field's max ψ − min ψ, where the page has explained it.
    pub budget: Option<PfBudget>,
    /// The quantities' names as Table 1 and the status use them (the lab).
    pub names: bool,
}

impl EnergyFacts {
    fn lines(&self) -> f32 {
        let budget = !matches!(self.budget, None | Some(PfBudget::None));
        2.0 + f32::from(u8::from(budget))
    }
}

/// V, T and E over the current stride, with E₀ (and the stride's work under
/// a controller), the highest E and the field's bound underneath, one line each.
pub fn energy_plot_ui(
    ui: &mut Ui,
    cache: &mut PlotCache,
    sim: &WalkerSim,
    facts: EnergyFacts,
    height: f32,
) {
    // V ≈ m_h g L dwarfs T, so V and E are drawn relative to the stride's start E₀.
    let e0 = samples(sim)
        .first()
        .map_or(0.0, |p| p.potential + p.kinetic);
    let key = title_key_ui(
        ui,
        ("energy (J)", help::ENERGY),
        &[
            KeyEntry::of(ui, &energy::POTENTIAL, "V − E₀"),
            KeyEntry::of(ui, &energy::KINETIC, "T"),
            KeyEntry::of(ui, &energy::TOTAL_CHANGE, "E − E₀"),
            KeyEntry::of(ui, &energy::CURSOR, "now"),
        ],
    );
    let lines =
        facts.lines() * (ui.text_style_height(&TextStyle::Small) + ui.spacing().item_spacing.y);
    let height = height - key - lines;
    let curves = key_of(|h| {
        hash_f64s(h, [height.into()]);
        hash_f64s(
            h,
            samples(sim)
                .iter()
                .flat_map(|p| [p.t, p.potential, p.kinetic]),
        );
    });
    stride_plot_ui(ui, cache, curves, sim, |ui, cursor| {
        let v = swatch_line(
            ui,
            "V − E₀",
            series(sim, |p| p.potential - e0),
            &energy::POTENTIAL,
        );
        let t = swatch_line(ui, "T", series(sim, |p| p.kinetic), &energy::KINETIC);
        let e = series(sim, |p| p.potential + p.kinetic - e0);
        let e = swatch_line(ui, "E − E₀", e, &energy::TOTAL_CHANGE).width(2.0);
        let cursor = cursor.map(|now| cursor_line(ui, now));
        teaching_plot("energy", height, "t (s)", "energy (J)")
            .include_x(x_included(sim))
            .show(ui, move |plot| {
                plot.line(v);
                plot.line(t);
                plot.line(e);
                if let Some(c) = cursor {
                    plot.vline(c);
                }
            })
    });
    still::part_ui(ui, "energy_facts", 0, |ui| {
        energy_facts_ui(ui, sim, e0, facts)
    });
}

/// The energy plot's lines of figures: E₀ (and the controller's work), the
/// highest E this stride, and where explained the field's max ψ − min ψ.
fn energy_facts_ui(ui: &mut Ui, sim: &WalkerSim, e0: f64, facts: EnergyFacts) {
    let (work, e_max) = sim
        .stride()
        .map_or((None, None), |s| (Some(s.work), Some(s.energy_max)));
    let fmt = |x: Option<f64>| x.map_or("–".to_owned(), |v| format!("{v:.4}"));
    let first = if facts.work {
        format!(
            "E₀ = {e0:.4} J at the step's start; the controller's work this step {} J",
            fmt(work)
        )
    } else {
        format!("E₀ = {e0:.4} J at the step's start")
    };
    fact_ui(
        ui,
        first,
        "E₀: the total energy V + T at the start of this stride. Work: the actuator work ∫τ·dq/dt dt \
         over this stride (eq. 18); on flat ground, over a walk, it replaces what the heel strikes \
         dissipate (step by step only on the controlled cycle).",
    );
    let name = if facts.names { " (energy_max)" } else { "" };
    fact_ui(
        ui,
        format!("highest E = V + T this step{name}: {} J", fmt(e_max)),
        "energy_max: the largest total energy E = V + T during this stride, the \
         energy bound of Table 1 (Section 5.3).",
    );
    let Some(budget) = facts.budget.filter(|b| !matches!(b, PfBudget::None)) else {
        return;
    };
    let name = if facts.names { " (pf_budget)" } else { "" };
    let line = match budget {
        PfBudget::None => format!("max ψ − min ψ{name}: –"),
        PfBudget::Scanning(f) => format!(
            "max ψ − min ψ{name}: (computing, {:.0} %), a bound for one step, not for a walk",
            100.0 * f
        ),
        PfBudget::Done(b) => {
            format!("max ψ − min ψ{name}: {b:.4} J, a bound for one step, not for a walk")
        }
        // An earlier policy's value bounds none of the steps shown.
        PfBudget::Earlier(b) => {
            format!("max ψ − min ψ{name} of an earlier policy: {b:.4} J (updating…)")
        }
    };
    fact_ui(
        ui,
        line,
        "pf_budget: max ψ − min ψ over the region the RBF supports cover (Section 2.2). \
         Within one step the field's work is ψ(q₀) − ψ(q) ≤ ψ(q₀) − min ψ, so \
         E ≤ E(step start) + ψ(q₀) − min ψ. It bounds a step, not a walk: at each heel \
         strike the legs swap roles and the next step starts again from the same place in ψ, \
         so over many steps the field's work passes it. While the policy changes, the line \
         shows an earlier policy's value, a few seconds old, which does not bound the step \
         above. None for the unconstrained form, which has no ψ.",
    );
}

/// τ_θ and τ_φ over the current stride.
pub fn torque_plot_ui(ui: &mut Ui, cache: &mut PlotCache, sim: &WalkerSim, height: f32) {
    let key = title_key_ui(
        ui,
        ("torques (N·m)", help::TORQUE),
        &[
            KeyEntry::of(ui, &torques::ANKLE, torques::ANKLE.name),
            KeyEntry::of(ui, &torques::HIP, torques::HIP.name),
            KeyEntry::of(ui, &energy::CURSOR, "now"),
        ],
    );
    let height = height - key;
    let curves = key_of(|h| {
        hash_f64s(h, [height.into()]);
        hash_f64s(
            h,
            samples(sim)
                .iter()
                .flat_map(|p| [p.t, p.torque[0], p.torque[1]]),
        );
    });
    stride_plot_ui(ui, cache, curves, sim, |ui, cursor| {
        let ankle = series(sim, |p| p.torque[0]);
        let ankle = swatch_line(ui, torques::ANKLE.name, ankle, &torques::ANKLE);
        let hip = swatch_line(
            ui,
            torques::HIP.name,
            series(sim, |p| p.torque[1]),
            &torques::HIP,
        );
        let cursor = cursor.map(|now| cursor_line(ui, now));
        teaching_plot("torque", height, "t (s)", "τ (N·m)")
            .include_x(x_included(sim))
            .include_y(0.0)
            .show(ui, move |plot| {
                plot.line(ankle);
                plot.line(hip);
                if let Some(c) = cursor {
                    plot.vline(c);
                }
            })
    });
}
