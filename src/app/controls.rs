//! The controls side panel: model sliders and presets, playback, push, fit and
//! learn. It only reads state and returns [`Action`]s; the app applies them.

use egui::{ProgressBar, RichText, Slider, Ui};

use super::playback::{MAX_SPEED, MIN_SPEED, Playback};
use super::{help, model_controls};
use crate::control::PolicyForm;
use crate::model::{Case, SwmParams};

/// Slope slider range, rad.
pub const SLOPE_RANGE: std::ops::RangeInclusive<f64> = -0.01..=0.02;
/// Foot-mass slider range, kg.
pub const FOOT_MASS_RANGE: std::ops::RangeInclusive<f64> = 1e-4..=0.2;
/// Push slider range (fraction of θ̇).
pub const PUSH_RANGE: std::ops::RangeInclusive<f64> = -0.3..=0.3;

/// What the user asked for this frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Action {
    /// New slope and foot mass (applies from the next stride).
    SetParams(SwmParams),
    /// A thesis case: its parameters, walker reset.
    Preset(Case),
    /// Skip to the next stride.
    OneStride,
    /// Back to x0.
    Reset,
    /// Disturb the next stride by this fraction.
    Push(f64),
    /// Fit the initial policy of this form.
    Fit(PolicyForm),
    /// Drop the controller.
    Passive,
    /// Back to the policy of the last fit or import (a learning run is kept).
    ResetPolicy,
    /// Everything back to a fresh page's state.
    ResetAll,
    /// Start or pause learning.
    ToggleLearn,
    /// Finish one PoWER iteration now.
    OneIteration,
}

/// Settings that live only in the panel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PanelSettings {
    /// Push magnitude, fraction of θ̇.
    pub push: f64,
    /// Form for the next fit.
    pub param: PolicyForm,
}

impl Default for PanelSettings {
    fn default() -> Self {
        Self {
            push: -0.05,
            param: PolicyForm::Pf,
        }
    }
}

/// What the learning run shows in the panel.
#[derive(Clone, Debug, PartialEq)]
pub struct LearnView {
    /// Learning frame by frame.
    pub running: bool,
    /// All iterations done.
    pub finished: bool,
    /// Completed and planned iterations.
    pub iteration: (usize, usize),
    /// Fraction of the current iteration done.
    pub progress: f32,
    /// Noise-free return now and the best so far.
    pub returns: (f64, f64),
    /// σ² of the current iteration.
    pub variance: f64,
    /// Where and how fast learning runs, one line.
    pub pace: String,
    /// Why the web workers stopped, if they did.
    pub note: Option<String>,
    /// Every episode of the last batch earned 0, so the update was zero.
    pub batch_earned_nothing: bool,
}

/// Everything the panel reads.
#[derive(Debug)]
pub struct PanelView<'a> {
    /// The walker's model.
    pub params: SwmParams,
    /// Which controller the walker uses, for display.
    pub controller: &'a str,
    /// A fit's stage and progress (done, total), while it runs.
    pub fitting: Option<(&'static str, (usize, usize))>,
    /// The last fit's result line.
    pub fit_note: Option<&'a str>,
    /// The walker's policy differs from the last fit's or import's, or a run exists.
    pub can_reset_policy: bool,
    /// The learning run, if one exists.
    pub learn: Option<LearnView>,
    /// The last error.
    pub error: Option<&'a str>,
}

/// Draws the panel; returns the actions to apply. `after_model` draws right
/// below the model sliders and presets (the model-change notice), so what it
/// adds never moves the sliders while they are dragged.
pub fn controls_ui(
    ui: &mut Ui,
    view: &PanelView<'_>,
    playback: &mut Playback,
    settings: &mut PanelSettings,
    after_model: impl FnOnce(&mut Ui),
) -> Vec<Action> {
    let mut actions = Vec::new();
    ui.heading("Limit Cycle Lab");
    ui.label(RichText::new("Simplest Walking Model, RBF impedance control, PoWER").small());
    ui.separator();
    model_controls::model_ui(ui, view.params, &mut actions);
    after_model(ui);
    ui.separator();
    playback_ui(ui, playback, settings, &mut actions);
    ui.separator();
    fit_ui(ui, view, settings, &mut actions);
    ui.separator();
    learn_ui(ui, view, &mut actions);
    if let Some(err) = view.error {
        ui.separator();
        ui.colored_label(egui::Color32::from_rgb(255, 110, 110), err);
    }
    actions
}

fn playback_ui(
    ui: &mut Ui,
    playback: &mut Playback,
    settings: &mut PanelSettings,
    actions: &mut Vec<Action>,
) {
    ui.label(RichText::new("Walker").strong());
    ui.add(
        Slider::new(&mut playback.speed, MIN_SPEED..=MAX_SPEED)
            .logarithmic(true)
            .text("speed (×)")
            .max_decimals(2),
    )
    .on_hover_text(help::SPEED);
    ui.horizontal(|ui| {
        let label = if playback.playing { "pause" } else { "play" };
        if ui.button(label).on_hover_text(help::PLAY).clicked() {
            playback.toggle();
        }
        if ui
            .button("one stride")
            .on_hover_text(help::ONE_STRIDE)
            .clicked()
        {
            actions.push(Action::OneStride);
        }
        if ui
            .button("reset walker")
            .on_hover_text(help::RESET)
            .clicked()
        {
            actions.push(Action::Reset);
        }
    });
    ui.horizontal(|ui| {
        if ui.button("push").on_hover_text(help::PUSH).clicked() {
            actions.push(Action::Push(settings.push));
        }
        ui.add(Slider::new(&mut settings.push, PUSH_RANGE).max_decimals(3))
            .on_hover_text(help::PUSH);
    });
    ui.label(RichText::new("push: θ̇ ← θ̇(1 − mag), negative = faster").small());
}

fn fit_ui(
    ui: &mut Ui,
    view: &PanelView<'_>,
    settings: &mut PanelSettings,
    actions: &mut Vec<Action>,
) {
    ui.label(RichText::new("Controller").strong());
    ui.label(format!("walker uses: {}", view.controller));
    ui.horizontal(|ui| {
        ui.radio_value(&mut settings.param, PolicyForm::Pf, "potential field")
            .on_hover_text(help::FORM_PF);
        ui.radio_value(
            &mut settings.param,
            PolicyForm::Unconstrained,
            "unconstrained",
        )
        .on_hover_text(help::FORM_UNCONSTRAINED);
    });
    ui.horizontal(|ui| {
        let busy = view.fitting.is_some();
        if ui
            .add_enabled(!busy, egui::Button::new("Fit"))
            .on_hover_text(help::FIT)
            .on_disabled_hover_text("A fit is running.")
            .clicked()
        {
            actions.push(Action::Fit(settings.param));
        }
        if ui.button("passive").on_hover_text(help::PASSIVE).clicked() {
            actions.push(Action::Passive);
        }
        if ui
            .add_enabled(view.can_reset_policy, egui::Button::new("reset policy"))
            .on_hover_text(help::RESET_POLICY)
            .on_disabled_hover_text(help::RESET_POLICY)
            .clicked()
        {
            actions.push(Action::ResetPolicy);
        }
    });
    if let Some((stage, (done, total))) = view.fitting {
        let f = if total > 0 {
            done as f32 / total as f32
        } else {
            0.0
        };
        ui.add(ProgressBar::new(f).text(format!("{stage}, {:.0} %", 100.0 * f)));
    }
    if let Some(note) = view.fit_note {
        ui.label(RichText::new(note).small());
    }
}

fn learn_ui(ui: &mut Ui, view: &PanelView<'_>, actions: &mut Vec<Action>) {
    ui.label(RichText::new("Learning (PoWER)").strong());
    // Without a policy, "learn" fits one of the selected form first.
    let can_learn = view.fitting.is_none();
    let finished = view.learn.as_ref().is_some_and(|l| l.finished);
    ui.horizontal(|ui| {
        let label = if view.learn.as_ref().is_some_and(|l| l.running) {
            "pause learning"
        } else if finished {
            "learn more"
        } else {
            "learn"
        };
        let learn = ui
            .add_enabled(can_learn, egui::Button::new(label))
            .on_hover_text(help::LEARN)
            .on_disabled_hover_text("Waits for the fit to finish.");
        super::status::record_rect("learn_button", learn.rect);
        if learn.clicked() {
            actions.push(Action::ToggleLearn);
        }
        if ui
            .add_enabled(
                can_learn && !finished && (view.learn.is_some() || view.controller != "passive"),
                egui::Button::new("one iteration"),
            )
            .on_hover_text(help::ONE_ITERATION)
            .on_disabled_hover_text(
                "Needs a policy (press Fit) and an unfinished run; \"learn more\" starts a new one.",
            )
            .clicked()
        {
            actions.push(Action::OneIteration);
        }
    });
    match &view.learn {
        None if view.controller == "passive" => {
            ui.label(RichText::new("learn fits a policy first").small());
        }
        None => {}
        Some(l) => {
            let (i, n) = l.iteration;
            ui.add(ProgressBar::new(l.progress).text(format!("iteration {i}/{n}")));
            ui.label(format!(
                "return {:.4}   best {:.4}\nσ² = {:.1e}   {}",
                l.returns.0, l.returns.1, l.variance, l.pace
            ));
            if l.batch_earned_nothing {
                ui.label(
                    RichText::new(help::BATCH_EARNED_NOTHING)
                        .small()
                        .color(ui.visuals().warn_fg_color),
                );
            }
            if let Some(note) = &l.note {
                ui.label(
                    RichText::new(note)
                        .small()
                        .color(ui.visuals().warn_fg_color),
                );
            }
        }
    }
}
