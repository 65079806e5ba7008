//! The few controls a lesson offers (PhET's "few controls per screen"): the
//! slope, a push, the fit and its form, learning and σ², and the basin scan's
//! progress. Each sends the same [`Action`] as its twin in the lab.

use egui::{RichText, Slider, Ui};

use super::controls::speed_ui;
use super::help;
use super::run_figures::{LearnFigures, fit_progress_ui, learn_figures, learn_progress_ui};
use super::swipe_slider::swipe_safe_slider;
use crate::app::lab::Lab;
use crate::app::lessons::Control;
use crate::app::record::UiOut;
use crate::app::shown::Shown;
use crate::app::state::{Action, settings};
use crate::app::views::{figure_label_ui, figure_progress_ui};
use crate::control::PolicyForm;

/// The open lesson's controls; its speed slider only `with_speed` (the
/// playback bar has it where there is room); `shown`: the run's figures on screen.
pub fn lesson_controls_ui(
    ui: &mut Ui,
    lab: &Lab,
    with_speed: bool,
    shown: &mut Shown<LearnFigures>,
    out: &mut UiOut,
) {
    for c in lab.lessons.lesson().controls {
        match c {
            Control::Slope => slope_ui(ui, lab, out),
            Control::Push => push_ui(ui, lab, out),
            Control::ScanBasin => scan_ui(ui, lab),
            Control::Form => form_ui(ui, lab, out),
            Control::Fit => fit_ui(ui, lab, out),
            Control::Learn => learn_ui(ui, lab, shown, out),
            Control::Variance => variance_ui(ui, lab, out),
            Control::Speed if with_speed => speed_ui(ui, &lab.state, out),
            Control::Speed => {}
        }
    }
}

fn slope_ui(ui: &mut Ui, lab: &Lab, out: &mut UiOut) {
    let (r, slope) = swipe_safe_slider(ui, lab.state.walker.params().slope, |v| {
        Slider::new(v, settings::SLOPE_RANGE)
            .text("slope γ (rad)")
            .step_by(0.0001)
            .fixed_decimals(4)
    });
    out.rec.rect("slope_slider", r.rect);
    r.on_hover_text(format!(
        "{} Keys: [ and ] change it by 0.0005 rad.",
        help::SLOPE
    ));
    if let Some(slope) = slope {
        out.send(Action::SetModel {
            slope: Some(slope),
            foot_mass: None,
        });
    }
}

fn push_ui(ui: &mut Ui, lab: &Lab, out: &mut UiOut) {
    ui.horizontal(|ui| {
        let b = ui
            .button(RichText::new("push").strong())
            .on_hover_text(format!("{} (key P)", help::PUSH));
        out.rec.rect("push_button", b.rect);
        if b.clicked() {
            out.send(Action::Push);
        }
        let (r, push) = swipe_safe_slider(ui, lab.state.push, |v| {
            Slider::new(v, settings::PUSH_RANGE)
                .fixed_decimals(2)
                .text("size")
        });
        r.on_hover_text("dθ/dt ← dθ/dt(1 − size) at the next step; negative is a shove forward.");
        if let Some(push) = push {
            out.send(Action::SetPush(push));
        }
    });
    ui.label(RichText::new(push_words(lab.state.push)).small());
    if lab.state.walker.push_pending() {
        ui.label(RichText::new("the push comes at the next step…").small());
    }
}

/// What a push of `size` does, in words: dθ/dt is negative while the walker
/// walks forward, so a negative size makes it larger.
fn push_words(size: f64) -> String {
    let factor = 1.0 - size;
    let what = if size < 0.0 {
        format!("{:.0} % faster: a shove forward", 100.0 * -size)
    } else if size > 0.0 {
        format!("{:.0} % slower: a push back", 100.0 * size)
    } else {
        "unchanged: no push".to_owned()
    };
    format!("size {size:+.2}: at the next step dθ/dt × {factor:.2}, {what}")
}

fn scan_ui(ui: &mut Ui, lab: &Lab) {
    match (&lab.state.scan, &lab.res.training) {
        (Some(job), _) => {
            let n = job.scanned().len();
            figure_progress_ui(
                ui,
                n as f32 / 1281.0,
                &format!("scanning: {n} of 1281 starts"),
            );
        }
        (None, Some(_)) => {
            ui.label(
                RichText::new(
                    "Click a cell of the basin map, or Tab to it and use the arrow keys and Enter, \
                     to start the walker there.",
                )
                .small(),
            );
        }
        (None, None) => {}
    }
}

fn form_ui(ui: &mut Ui, lab: &Lab, out: &mut UiOut) {
    let mut form = lab.state.policy.form;
    ui.horizontal(|ui| {
        let pf = ui
            .radio_value(&mut form, PolicyForm::Pf, "potential field")
            .on_hover_text(help::FORM_PF);
        out.rec.rect("form_pf", pf.rect);
        let unc = ui
            .radio_value(&mut form, PolicyForm::Unconstrained, "unconstrained")
            .on_hover_text(help::FORM_UNCONSTRAINED);
        out.rec.rect("form_unconstrained", unc.rect);
    });
    if form != lab.state.policy.form {
        out.send(Action::SetForm(form));
    }
}

fn fit_ui(ui: &mut Ui, lab: &Lab, out: &mut UiOut) {
    let fit = lab.state.policy.fit.as_ref();
    let b = ui
        .add_enabled(
            fit.is_none(),
            egui::Button::new(RichText::new("Fit the controller").strong()),
        )
        .on_hover_text(format!("{} (key F)", help::FIT))
        .on_disabled_hover_text("A fit is running.");
    out.rec.rect("fit_button", b.rect);
    if b.clicked() {
        out.send(Action::Fit);
    }
    if let Some(job) = fit {
        fit_progress_ui(ui, job);
    } else if let Some(note) = &lab.state.policy.fit_note {
        ui.label(RichText::new(note).small());
    }
}

fn learn_ui(ui: &mut Ui, lab: &Lab, shown: &mut Shown<LearnFigures>, out: &mut UiOut) {
    let job = lab.state.learning.job.as_ref();
    let running = job.is_some_and(|j| j.is_running());
    let label = if running { "pause learning" } else { "Learn" };
    let b = ui
        .add_enabled(
            lab.state.policy.fit.is_none(),
            egui::Button::new(RichText::new(label).strong()),
        )
        .on_hover_text(format!("{} (key L)", help::LEARN))
        .on_disabled_hover_text("Waits for the fit to finish.");
    out.rec.rect("learn_button", b.rect);
    if b.clicked() {
        out.send(Action::ToggleLearn);
    }
    if let Some(j) = job {
        let figures = learn_figures(ui, j, shown, (lab.res.clock)());
        learn_progress_ui(ui, j, &figures);
        let (first, (now, best)) = (figures.first, figures.returns);
        figure_label_ui(
            ui,
            &format!("return {now:.3} (started at {first:.3}, best {best:.3})"),
            egui::TextStyle::Body,
        );
    } else if lab.state.walker.policy().is_none() {
        ui.label(RichText::new("Learn fits a controller first.").small());
    }
}

fn variance_ui(ui: &mut Ui, lab: &Lab, out: &mut UiOut) {
    let (r, v) = swipe_safe_slider(ui, lab.state.learning.settings.variance(), |v| {
        Slider::new(v, settings::VARIANCE_RANGE)
            .logarithmic(true)
            .text("σ²")
            .custom_formatter(|x, _| format!("{x:.0e}"))
    });
    r.on_hover_text(
        "Exploration variance of the next learning run (PoWER, thesis Section 3): the size of \
         the random changes tried each iteration.",
    );
    if let Some(v) = v {
        out.send(Action::SetVariance(v));
    }
}
