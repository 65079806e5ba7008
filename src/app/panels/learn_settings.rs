//! The settings of the next learning run (thesis Section 3, PoWER): the
//! exploration variance and, in a collapsible "advanced" section, batch,
//! elite, iterations, horizon, trials, seed and reward weights.

use egui::{DragValue, Slider, Ui};

use crate::app::record::UiOut;
use crate::app::state::settings::{
    BATCH_MAX, HORIZON_MAX, ITERATIONS_MAX, MAX_TRIALS, SEED_MAX, VARIANCE_END_MIN, VARIANCE_RANGE,
    WEIGHT_MAX,
};
use crate::app::state::{Action, LearnSettings};

/// The variance slider and the "advanced" section; a change goes to
/// `actions` as the whole new settings (checked when applied).
pub fn learn_settings_ui(ui: &mut Ui, current: &LearnSettings, out: &mut UiOut) {
    let mut edited = *current;
    settings_ui(ui, &mut edited);
    if edited != *current {
        out.send(Action::SetLearnSettings(edited));
    }
}

fn settings_ui(ui: &mut Ui, s: &mut LearnSettings) {
    let mut v = s.variance();
    ui.horizontal(|ui| {
        let r = ui
            .add(
                Slider::new(&mut v, VARIANCE_RANGE)
                    .logarithmic(true)
                    .text("σ²")
                    .custom_formatter(|x, _| format!("{x:.1e}"))
                    .custom_parser(|t| t.trim().parse::<f64>().ok()),
            )
            .on_hover_text(
                "Exploration variance σ² at the first iteration of the next learning run; it \
                 falls linearly to σ² × 1e-5 at the last (PoWER, thesis Section 3).",
            );
        if r.changed() {
            s.set_variance(v.clamp(*VARIANCE_RANGE.start(), *VARIANCE_RANGE.end()));
        }
    });
    ui.label(format!(
        "σ = {:.2e} (weight noise std)",
        s.variance().sqrt()
    ))
    .on_hover_text("σ = √σ², the standard deviation of the Gaussian noise added to each weight.");
    ui.checkbox(&mut s.fast, "learn fast, draw less")
        .on_hover_text(
            "With web workers (the default), the page draws 10 frames per second so that the \
         workers get the CPU. Without them (workers=0 in the URL), spends most of each frame on \
         rollouts (45 ms or more instead of 8 ms, up to 200 ms where drawing is slow). Either \
         way learning runs faster while the animation and plots update less often.",
        );
    egui::CollapsingHeader::new("advanced")
        .default_open(false)
        .show(ui, |ui| advanced_ui(ui, s))
        .header_response
        .on_hover_text(
            "PoWER settings of the next learning run: σ² at the end, batch, elite, iterations, \
             horizon, trials, seed and reward weights (thesis Section 3).",
        );
}

/// A setting's control and its label to the right; the label names the
/// control for screen readers (and tests).
fn row_ui(ui: &mut Ui, label: &str, tip: &str, add: impl FnOnce(&mut Ui) -> egui::Response) {
    ui.horizontal(|ui| {
        let control = add(ui);
        let name = ui.label(label).on_hover_text(tip);
        control.labelled_by(name.id).on_hover_text(tip);
    });
}

fn advanced_ui(ui: &mut Ui, s: &mut LearnSettings) {
    ui.label(egui::RichText::new("applies to the next learning run").small());
    let p = &mut s.power;
    let start = p.variance_start;
    row_ui(
        ui,
        "σ² end",
        "Exploration variance at the last iteration; σ² falls linearly from σ² (above) to this \
         (thesis Section 3). Moving the σ² slider sets it to σ² × 1e-5 again.",
        |ui| {
            ui.add(
                Slider::new(
                    &mut p.variance_end,
                    VARIANCE_END_MIN..=start.max(VARIANCE_END_MIN),
                )
                .logarithmic(true)
                .custom_formatter(|x, _| format!("{x:.1e}"))
                .custom_parser(|t| t.trim().parse::<f64>().ok()),
            )
        },
    );
    row_ui(
        ui,
        "batch",
        "Perturbed episodes per PoWER iteration (thesis Section 3: 100).",
        |ui| ui.add(DragValue::new(&mut p.batch).range(1..=BATCH_MAX)),
    );
    let batch = p.batch;
    row_ui(
        ui,
        "elite",
        "Best episodes of a batch that form the weighted update (thesis Section 3: 10); at most the batch.",
        |ui| ui.add(DragValue::new(&mut p.elite).range(1..=batch)),
    );
    p.elite = p.elite.clamp(1, p.batch.max(1));
    row_ui(
        ui,
        "iterations",
        "PoWER iterations of the run; σ² falls linearly over them.",
        |ui| ui.add(DragValue::new(&mut p.iterations).range(1..=ITERATIONS_MAX)),
    );
    row_ui(
        ui,
        "horizon (steps)",
        "Steps H per episode (Algorithm 1); a fall ends the episode with zero reward.",
        |ui| ui.add(DragValue::new(&mut p.episode.horizon).range(1..=HORIZON_MAX)),
    );
    row_ui(
        ui,
        "trials",
        "Seeded trials run side by side (trial t uses seed + t); the learning curve shows \
         their mean ± std, as the thesis' Figures 9 and 13. The walker shows trial 0.",
        |ui| ui.add(DragValue::new(&mut s.trials).range(1..=MAX_TRIALS)),
    );
    row_ui(
        ui,
        "seed",
        "Seed of the exploration noise: the same seed and settings give the same run.",
        |ui| ui.add(DragValue::new(&mut s.seed).range(0..=SEED_MAX)),
    );
    reward_ui(ui, s);
}

fn reward_ui(ui: &mut Ui, s: &mut LearnSettings) {
    let w = &mut s.power.episode.reward;
    ui.label("reward weights").on_hover_text(
        "Weights of the per-step reward (thesis Section 3, eq. 17; listing Policy_Eval.m).",
    );
    let weights: [(&str, &str, &mut f64); 5] = [
        ("R_step", "Reward per completed step.", &mut w.step),
        (
            "R_Δ",
            "Weight of the penalty on the change of the step from the reference.",
            &mut w.change,
        ),
        (
            "R_t",
            "Weight of the step-time deviation from t₀, per second.",
            &mut w.time,
        ),
        (
            "R_τ,ank",
            "Weight of the ankle-torque penalty, per N·m.",
            &mut w.torque_ankle,
        ),
        (
            "R_τ,hip",
            "Weight of the hip-torque penalty, per N·m (listing reward only).",
            &mut w.torque_hip,
        ),
    ];
    for (label, tip, value) in weights {
        row_ui(ui, label, tip, |ui| {
            ui.add(DragValue::new(value).range(0.0..=WEIGHT_MAX).speed(0.1))
        });
    }
}
