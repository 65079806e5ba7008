//! The open lesson's note for teachers, behind a "for teachers" toggle (closed
//! by default, one per lesson): what the model leaves out, which of the
//! lesson's statements are exact and which approximate, and the
//! misconceptions its earlier texts taught, each with what is true.

use egui::{RichText, Ui};

use crate::app::lessons::refuted::misconceptions;
use crate::app::lessons::{Lesson, THE_MODEL};
use crate::app::record::UiOut;

fn bullets(ui: &mut Ui, title: &str, items: &[&str]) {
    if items.is_empty() {
        return;
    }
    ui.label(RichText::new(title).strong());
    for item in items {
        ui.label(format!("• {item}"));
    }
}

/// The toggle and, when open, the note of `lesson`.
pub fn teacher_note_ui(ui: &mut Ui, lesson: &Lesson, out: &mut UiOut) {
    let note = lesson.teacher;
    let shown = egui::CollapsingHeader::new("for teachers")
        .id_salt(("teacher_note", lesson.id))
        .default_open(false)
        .show(ui, |ui| {
            ui.label(RichText::new("The model").strong());
            ui.label(RichText::new(THE_MODEL).small());
            ui.label(RichText::new("Left out that matters here").strong());
            ui.label(note.leaves_out);
            bullets(ui, "Exact in the model", note.exact);
            bullets(ui, "Approximate or measured", note.approximate);
            let wrong: Vec<_> = misconceptions(lesson.id).collect();
            if !wrong.is_empty() {
                ui.label(RichText::new("Misconceptions to watch for").strong());
            }
            for r in wrong {
                ui.label(format!("• Not so: “{}”.", r.said));
                ui.label(RichText::new(r.truth).small());
            }
        });
    out.rec.section("teacher_note", &shown);
}
