//! Lesson 6's work plot (the data of [`crate::app::lessons::step_work`]):
//! above, the potential field's work in each stance phase beside that
//! step's bound ψ(q₀) − min ψ; below, the running total against
//! max ψ − min ψ. Within a stance phase the field's work is ψ(q₀) − ψ(q),
//! so no bar passes its bound; at each heel strike the legs swap and the
//! next step starts again near the same place in ψ, so the total grows
//! past max ψ − min ψ (thesis Section 2.2).

use egui::{RichText, TextStyle, Ui};
use egui_plot::{Bar, BarChart, HLine, Line, PlotPoints, Points};

use super::plot_key::{KeyEntry, Mark};
use super::plots::key_row_ui;
use super::teaching_plot::teaching_plot;
use super::theme;
use crate::app::lessons::step_work::StepWorkLog;
use crate::app::palette_lessons::step_work::{BOUND, BUDGET, TOTAL, WORK};

/// The plot's hover text.
const HELP: &str = "Above: the potential field's work in each stance phase (bars), beside that \
    step's bound ψ(q₀) − min ψ (rings), where q₀ is the configuration the step started from. \
    Below: the work summed over the steps since the walker's last reset, against \
    max ψ − min ψ (dashed). Within one step the field gives only what ψ drops; every step starts \
    again near the same place in ψ, so the field pays again in every step (thesis Section 2.2).";

/// Share of the plots' height for the per-step plot.
const STEP_SHARE: f32 = 0.55;

/// The per-step series: bars of work and points of bounds, and the running total.
struct Series {
    bars: Vec<Bar>,
    bounds: Vec<[f64; 2]>,
    total: Vec<[f64; 2]>,
    steps: usize,
}

fn series(log: &StepWorkLog) -> Series {
    let steps: Vec<_> = log.steps().collect();
    // The running total of the kept steps ends at the log's total.
    let kept: f64 = steps.iter().map(|s| s.work).sum();
    let mut sum = log.total() - kept;
    let mut total = Vec::with_capacity(steps.len() + 1);
    if let Some(first) = steps.first() {
        total.push([first.index as f64 - 0.5, sum]);
    }
    for s in &steps {
        sum += s.work;
        total.push([s.index as f64 + 0.5, sum]);
    }
    Series {
        bars: (steps.iter())
            .map(|s| Bar::new(s.index as f64, s.work).width(0.6))
            .collect(),
        bounds: (steps.iter())
            .filter_map(|s| s.bound.map(|b| [s.index as f64, b]))
            .collect(),
        total,
        steps: steps.len(),
    }
}

/// One line under the plots: what the steps show so far.
fn facts(log: &StepWorkLog, has_pf: bool) -> String {
    if !has_pf {
        return "no potential field on the walker: fit one (PF form) to see its work".to_owned();
    }
    let Some(budget) = log.budget() else {
        return format!("{} steps · finding min ψ and max ψ…", log.count());
    };
    let within = match log.over_bounds() {
        0 => "each under its bound".to_owned(),
        1 => "one over its bound".to_owned(),
        n => format!("{n} over their bounds"),
    };
    format!(
        "{} steps, {within} · total {:.4} J = {:.1} × (max ψ − min ψ = {budget:.4} J)",
        log.count(),
        log.total(),
        log.total() / budget
    )
}

/// The work plots with their key and fact line; returns the steps drawn.
pub fn work_plot_ui(ui: &mut Ui, log: &StepWorkLog, has_pf: bool, height: f32) -> usize {
    let key = [
        // Bars: a band, not the palette's square marker.
        KeyEntry::new(Mark::Band, theme::color(ui, &WORK), WORK.name),
        KeyEntry::of(ui, &BOUND, BOUND.name),
        KeyEntry::of(ui, &TOTAL, TOTAL.name),
        KeyEntry::of(ui, &BUDGET, BUDGET.name),
    ];
    let (extra, _) = key_row_ui(
        ui,
        |ui| {
            ui.label("field's work per step (J)").on_hover_text(HELP);
        },
        &key,
    );
    let fact = ui.text_style_height(&TextStyle::Small) + ui.spacing().item_spacing.y;
    let plots = height - extra - fact - ui.spacing().item_spacing.y;
    let s = series(log);
    let text = facts(log, has_pf);
    let (work, bound) = (theme::color(ui, &WORK), theme::color(ui, &BOUND));
    let (total, budget) = (theme::color(ui, &TOTAL), theme::color(ui, &BUDGET));
    let (ring, filled) = theme::swatch_marker(&BOUND);
    let first = s.total.first().map_or(0.0, |p| p[0]);
    teaching_plot("work_per_step", STEP_SHARE * plots, "stride k", "work (J)")
        .include_y(0.0)
        .include_x(first)
        .include_x(first + 4.0)
        .show(ui, move |plot| {
            plot.bar_chart(BarChart::new("work in the step", s.bars).color(work));
            plot.points(
                Points::new("bound ψ(q₀) − min ψ", PlotPoints::from(s.bounds))
                    .shape(ring)
                    .filled(filled)
                    .radius(4.0)
                    .color(bound),
            );
        });
    let budget_y = log.budget();
    teaching_plot(
        "work_total",
        (1.0 - STEP_SHARE) * plots,
        "stride k",
        "total (J)",
    )
    .include_y(0.0)
    .include_y(budget_y.unwrap_or(0.0) * 1.2)
    .include_x(first)
    .include_x(first + 4.0)
    .show(ui, move |plot| {
        if let Some(b) = budget_y {
            plot.hline(
                HLine::new("max ψ − min ψ", b)
                    .color(budget)
                    .style(theme::swatch_line_style(&BUDGET)),
            );
        }
        plot.line(
            Line::new("running total", PlotPoints::from(s.total))
                .color(total)
                .style(theme::swatch_line_style(&TOTAL))
                .width(2.0),
        );
    });
    ui.add(egui::Label::new(RichText::new(text).small()).truncate())
        .on_hover_text(HELP);
    s.steps
}
