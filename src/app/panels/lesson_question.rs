//! "Predict, then see": the open lesson's question with its choices as
//! buttons (each named by its text), the choice made, and once the run has
//! shown it the answer with its one sentence on why, marked right or wrong
//! by a sign and words as well as by colour.

use egui::{Button, RichText, Ui};

use crate::app::lab::Lab;
use crate::app::palette::status_text;
use crate::app::record::UiOut;
use crate::app::state::Action;
use crate::app::views::theme;

/// The question card of the open lesson.
pub fn question_ui(ui: &mut Ui, lab: &Lab, out: &mut UiOut) {
    let lessons = &lab.lessons;
    let question = lessons.lesson().prediction;
    let view = lessons.prediction();
    let card = egui::Frame::group(ui.style()).show(ui, |ui| {
        ui.label(RichText::new("Predict first").strong());
        ui.label(question.question);
        ui.horizontal_wrapped(|ui| {
            for (i, choice) in question.choices.iter().enumerate() {
                let picked = view.chosen == Some(i);
                let b = ui
                    .add_enabled(!view.revealed, Button::selectable(picked, *choice))
                    .on_hover_text("Your guess, before you try it: the run will show the answer.")
                    .on_disabled_hover_text("The run has shown the answer.");
                out.rec.rect(
                    crate::app::record::RectName::Numbered("prediction_choice_", i),
                    b.rect,
                );
                if b.clicked() && !picked {
                    out.send(Action::Predict(i));
                }
            }
        });
        match (view.chosen, view.answer) {
            (None, _) => {
                ui.label(
                    RichText::new("Choose one, then do the task below and watch.")
                        .small()
                        .weak(),
                );
            }
            (Some(c), None) => {
                let text = format!(
                    "You chose “{}”. Now do the task below: the run will show the answer.",
                    question.choices[c]
                );
                ui.label(RichText::new(text).small());
            }
            (Some(c), Some(a)) => answer_ui(ui, question.choices, c, a, question.why),
        }
    });
    out.rec.rect(
        "lesson_question",
        card.response.rect.intersect(ui.clip_rect()),
    );
}

/// The answer, once shown: right or wrong in a sign, words and colour, and why.
fn answer_ui(ui: &mut Ui, choices: &[&str], chosen: usize, answer: usize, why: &str) {
    let (mark, entry, words) = if chosen == answer {
        ("✔", &status_text::DONE, "Right:".to_owned())
    } else {
        (
            "✘",
            &status_text::PROBLEM,
            format!("Not quite: you chose “{}”; the run shows", choices[chosen]),
        )
    };
    let color = theme::color(ui, entry);
    ui.label(
        RichText::new(format!("{mark} {words} “{}”.", choices[answer]))
            .color(color)
            .strong(),
    );
    ui.label(why);
}
