//! The controls section of the side panel: the model sliders and presets,
//! the push (and the speed where the playback bar has no room), the fit and
//! the learning run. It reads the lab and
//! sends [`Action`]s; the lab applies them.

use egui::{RichText, Slider, Ui};

use super::help;
use super::model::model_ui;
use super::model_change::model_change_ui;
use super::run_figures::{
    LearnFigures, fit_progress_ui, learn_figures, learn_lines_ui, learn_progress_ui,
};
use super::swipe_slider::swipe_safe_slider;
use crate::app::jobs::ControlRef;
use crate::app::lab::Lab;
use crate::app::record::UiOut;
use crate::app::report::controller_name;
use crate::app::shown::Shown;
use crate::app::state::{Action, AppState, settings};
use crate::control::PolicyForm;
use crate::sim::DisturbanceKind;

/// Draws the section; the requests go to `out`. The model-change notice
/// sits right below the model sliders, so what it adds never moves the
/// sliders while they are dragged.
pub fn controls_ui(
    ui: &mut Ui,
    lab: &Lab,
    with_speed: bool,
    shown: &mut Shown<LearnFigures>,
    out: &mut UiOut,
) {
    let s = &lab.state;
    model_ui(ui, *s.walker.params(), out);
    if let Some(change) = &s.notes.model_change {
        egui::Frame::group(ui.style()).show(ui, |ui| model_change_ui(ui, change, out));
    }
    ui.separator();
    playback_ui(ui, s, with_speed, out);
    ui.separator();
    fit_ui(ui, lab, out);
    ui.separator();
    learn_ui(ui, lab, shown, out);
    if let Some(err) = s.notes.error.as_deref().or_else(|| s.walker.error()) {
        ui.separator();
        ui.colored_label(ui.visuals().error_fg_color, format!("⚠ {err}"));
    }
}

/// The walker's push, and its speed `with_speed`; play, step and reset (and
/// the speed where it has room) are in the playback bar: one place for each,
/// as in PhET's sims.
fn playback_ui(ui: &mut Ui, s: &AppState, with_speed: bool, out: &mut UiOut) {
    ui.label(RichText::new("Walker").strong());
    if with_speed {
        speed_ui(ui, s, out);
    }
    ui.horizontal(|ui| {
        if ui.button("push").on_hover_text(help::PUSH).clicked() {
            out.send(Action::Push);
        }
        let mut push = s.push;
        let r = ui
            .add(Slider::new(&mut push, settings::PUSH_RANGE).fixed_decimals(3))
            .accessible_name("push size (fraction of the velocity; negative = faster)")
            .on_hover_text(help::PUSH);
        if r.changed() {
            out.send(Action::SetPush(push));
        }
    });
    let mut kind = s.push_kind;
    ui.horizontal(|ui| {
        ui.radio_value(&mut kind, DisturbanceKind::ThetaDot, "stance leg dθ/dt")
            .on_hover_text(help::PUSH_KIND);
        ui.radio_value(&mut kind, DisturbanceKind::PhiDot, "swing leg dφ/dt")
            .on_hover_text(help::PUSH_KIND);
    });
    if kind != s.push_kind {
        out.send(Action::SetPushKind(kind));
    }
    ui.label(RichText::new("push: the velocity ← itself × (1 − mag), negative = faster").small());
}

/// The playback speed slider.
pub(super) fn speed_ui(ui: &mut Ui, s: &AppState, out: &mut UiOut) {
    let (r, speed) = swipe_safe_slider(ui, s.playback.speed, |v| {
        Slider::new(v, settings::SPEED_RANGE)
            .logarithmic(true)
            .text("playback speed (×)")
            .fixed_decimals(2)
    });
    r.on_hover_text(help::SPEED);
    if let Some(speed) = speed {
        out.send(Action::SetSpeed(speed));
    }
}

/// Virtual gravity: its button, then its slope slider on a line of its own
/// (both on one line do not fit the side panel).
fn virtual_gravity_ui(ui: &mut Ui, s: &AppState, out: &mut UiOut) {
    ui.horizontal(|ui| {
        if ui
            .button("virtual gravity")
            .on_hover_text(help::VIRTUAL_GRAVITY)
            .clicked()
        {
            out.send(Action::VirtualGravity);
        }
        ui.label(RichText::new("the classic baseline").small());
    });
    let mut gamma = s.virtual_slope;
    let r = ui
        .add(
            Slider::new(&mut gamma, settings::VIRTUAL_SLOPE_RANGE)
                .text("γ_v (rad)")
                .fixed_decimals(4),
        )
        .on_hover_text(help::VIRTUAL_GRAVITY);
    if r.changed() {
        out.send(Action::SetVirtualSlope(gamma));
    }
}

fn fit_ui(ui: &mut Ui, lab: &Lab, out: &mut UiOut) {
    let s = &lab.state;
    ui.label(RichText::new("Controller").strong());
    match s.walker.control() {
        ControlRef::VirtualGravity(v) => ui.label(format!(
            "walker uses: virtual gravity, γ_v = {} rad",
            v.virtual_slope()
        )),
        _ => ui.label(format!("walker uses: {}", controller_name(lab))),
    };
    let mut form = s.policy.form;
    ui.horizontal(|ui| {
        ui.radio_value(&mut form, PolicyForm::Pf, "potential field")
            .on_hover_text(help::FORM_PF);
        ui.radio_value(&mut form, PolicyForm::Unconstrained, "unconstrained")
            .on_hover_text(help::FORM_UNCONSTRAINED);
    });
    if form != s.policy.form {
        out.send(Action::SetForm(form));
    }
    let fitting = s.policy.fit.as_ref();
    ui.horizontal(|ui| {
        let busy = fitting.is_some();
        if ui
            .add_enabled(!busy, egui::Button::new("Fit"))
            .on_hover_text(help::FIT)
            .on_disabled_hover_text("A fit is running.")
            .clicked()
        {
            out.send(Action::Fit);
        }
        if ui.button("passive").on_hover_text(help::PASSIVE).clicked() {
            out.send(Action::Passive);
        }
        if ui
            .add_enabled(s.can_reset_policy(), egui::Button::new("reset policy"))
            .on_hover_text(help::RESET_POLICY)
            .on_disabled_hover_text(help::RESET_POLICY)
            .clicked()
        {
            out.send(Action::ResetPolicy);
        }
    });
    virtual_gravity_ui(ui, s, out);
    if let Some(job) = fitting {
        fit_progress_ui(ui, job);
    }
    if let Some(note) = &s.policy.fit_note {
        ui.label(RichText::new(note).small());
    }
}

fn learn_ui(ui: &mut Ui, lab: &Lab, shown: &mut Shown<LearnFigures>, out: &mut UiOut) {
    let s = &lab.state;
    let job = s.learning.job.as_ref();
    let passive = s.walker.policy().is_none();
    ui.label(RichText::new("Learning (PoWER)").strong());
    // Without a policy, "learn" fits one of the selected form first.
    let can_learn = s.policy.fit.is_none();
    let finished = job.is_some_and(|l| l.is_finished());
    ui.horizontal(|ui| {
        let label = if job.is_some_and(|l| l.is_running()) {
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
        out.rec.rect("learn_button", learn.rect);
        if learn.clicked() {
            out.send(Action::ToggleLearn);
        }
        if ui
            .add_enabled(
                can_learn && !finished && (job.is_some() || !passive),
                egui::Button::new("one iteration"),
            )
            .on_hover_text(help::ONE_ITERATION)
            .on_disabled_hover_text(
                "Needs a policy (press Fit) and an unfinished run; \"learn more\" starts a new one.",
            )
            .clicked()
        {
            out.send(Action::OneIteration);
        }
    });
    if crate::app::state::case_of(s.walker.params()) == crate::model::Case::Reference {
        ui.label(
            RichText::new(help::NOTHING_TO_LEARN)
                .small()
                .color(ui.visuals().warn_fg_color),
        );
    }
    match job {
        None if passive => {
            ui.label(RichText::new("learn fits a policy first").small());
        }
        None => {}
        Some(l) => {
            let figures = learn_figures(ui, l, shown, (lab.res.clock)());
            learn_progress_ui(ui, l, &figures);
            learn_lines_ui(ui, &figures);
            let warn = ui.visuals().warn_fg_color;
            if l.curve().last().and_then(|p| p.batch_mean) == Some(0.0) {
                ui.label(
                    RichText::new(help::BATCH_EARNED_NOTHING)
                        .small()
                        .color(warn),
                );
            }
            if let Some(note) = l.note() {
                ui.label(RichText::new(note).small().color(warn));
            }
        }
    }
}
