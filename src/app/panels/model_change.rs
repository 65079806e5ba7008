//! The notice after a slope or foot-mass change with a policy: whether the
//! policy still walks on the new model, and the offer to re-fit or learn here.

use egui::{RichText, Ui};

use crate::app::palette::status_text;
use crate::app::record::UiOut;
use crate::app::state::{Action, CHECK_STEPS, ModelChange, Verdict};
use crate::app::views::theme::color;

/// The notice; the user's choice goes to `out`.
pub fn model_change_ui(ui: &mut Ui, change: &ModelChange, out: &mut UiOut) {
    ui.label(RichText::new("Model changed").strong());
    if change.kept_run {
        ui.label("Learning paused; the run so far is kept under \"earlier runs\".");
    } else if change.stopped_learning {
        ui.label("Learning stopped before its first iteration finished.");
    }
    let (text, walks) = match &change.verdict {
        Verdict::Pending => ("checking the policy on the new model…".to_owned(), None),
        Verdict::Walks => (
            format!("The current policy still walks {CHECK_STEPS} steps from x0."),
            Some(true),
        ),
        Verdict::Falls(n, why) => (
            format!(
                "The current policy falls on this model after {n} steps: {}.",
                crate::app::walker::fall_words(why).trim_start_matches("fell: ")
            ),
            Some(false),
        ),
        Verdict::Error(e) => (format!("The walk could not be simulated: {e}"), Some(false)),
    };
    let (glyph, ink) = match walks {
        Some(true) => ("✔ ", color(ui, &status_text::DONE)),
        Some(false) => ("⚠ ", color(ui, &status_text::PROBLEM)),
        None => ("", ui.visuals().text_color()),
    };
    ui.label(RichText::new(format!("{glyph}{text}")).color(ink));
    ui.horizontal_wrapped(|ui| {
        if ui
            .button("re-fit for this model")
            .on_hover_text(
                "Fits a new policy by inverse dynamics on this slope and foot mass from the same \
                 reference training data (thesis Section 4).",
            )
            .clicked()
        {
            out.send(Action::Refit);
        }
        if ui
            .button("learn here")
            .on_hover_text("Starts a new learning run on this model from the current policy.")
            .clicked()
        {
            out.send(Action::LearnHere);
        }
        if ui
            .button("dismiss")
            .on_hover_text("Hide this notice; the walker keeps its policy on the new model.")
            .clicked()
        {
            out.send(Action::DismissModelChange);
        }
    });
}
