//! The open lesson: its text, the one equation, the question to answer
//! before the run, the "try this" task with the page's own tick and cues and
//! the few controls the lesson needs, the note for teachers, and Back/Next.

use egui::{RichText, Ui};

use super::lesson_controls::lesson_controls_ui;
use super::lesson_question::question_ui;
use super::lesson_teacher::teacher_note_ui;
use super::run_figures::LearnFigures;
use crate::app::lab::Lab;
use crate::app::lessons::cues::cues;
use crate::app::lessons::{LESSON_COUNT, next_label};
use crate::app::palette::status_text::{DONE, TO_DO};
use crate::app::record::UiOut;
use crate::app::shown::Shown;
use crate::app::state::Action;
use crate::app::views::theme::color;

/// Below this height, px, the lesson's title scrolls with its text.
const SHORT_BELOW: f32 = 480.0;
/// From this height below the title, px, the question and the task stay in
/// view under the scrolling text (a laptop's 720 px screen has about 590).
const PIN_FROM: f32 = 500.0;
/// Their height before it is known, px.
const PINNED_GUESS: f32 = 280.0;
/// Height of Back and Next with their separator, px.
const BACK_NEXT_H: f32 = 44.0;
/// Least height left for the scrolling text when the task is pinned, px.
const TEXT_MIN_H: f32 = 160.0;
/// Margin before an unpinned task is pinned again, px (no flicker between
/// the two near the limit, where the text's width changes the task's height).
const PIN_HYSTERESIS: f32 = 24.0;

/// Whether the question and the task were pinned last frame, and their height.
#[derive(Clone, Copy, Debug)]
struct Pin {
    /// px.
    height: f32,
    pinned: bool,
}

impl Default for Pin {
    fn default() -> Self {
        Self {
            height: PINNED_GUESS,
            pinned: true,
        }
    }
}

impl Pin {
    /// Whether they are pinned in a region `room` px tall below the title.
    fn fits(self, room: f32) -> bool {
        let margin = if self.pinned { 0.0 } else { PIN_HYSTERESIS };
        room >= PIN_FROM && self.height + margin <= room - BACK_NEXT_H - TEXT_MIN_H
    }
}

/// Draws the lesson, with the speed slider `with_speed` (when the playback
/// bar has no room for it) and the run's figures as `shown`; requests go to `out`.
pub fn lesson_ui(
    ui: &mut Ui,
    lab: &Lab,
    with_speed: bool,
    shown: &mut Shown<LearnFigures>,
    out: &mut UiOut,
) {
    let lessons = &lab.lessons;
    let lesson = lessons.lesson();
    let i = lessons.index;
    // Reading text: larger than the dashboard's.
    let width = ui.available_width();
    // A short region (a phone, a zoomed page) scrolls the title with the text.
    let short = ui.available_height() < SHORT_BELOW;
    let style = ui.style_mut();
    for (t, size) in [
        (egui::TextStyle::Body, 15.0),
        (egui::TextStyle::Button, 15.0),
        (egui::TextStyle::Small, 12.5),
    ] {
        if let Some(f) = style.text_styles.get_mut(&t) {
            f.size = size;
        }
    }
    // Room beside the slider for its value box and a label like "slope γ (rad)".
    style.spacing.slider_width = (width - 200.0).clamp(80.0, 240.0);
    if !short {
        header_ui(ui, i, lesson.title);
    }
    // Tall enough: the question and the task stay in view below the text,
    // which scrolls; the height they took last frame is kept for them.
    let pin_id = egui::Id::unique("lesson_pin");
    let last = ui.data(|d| d.get_temp::<Pin>(pin_id)).unwrap_or_default();
    let pinned = !short && last.fits(ui.available_height());
    let pinned_h = if pinned { last.height } else { 0.0 };
    let mut measured = last.height;
    egui::ScrollArea::vertical()
        // Pinned, a short text leaves the task right below it.
        .auto_shrink([false, pinned])
        .max_height(ui.available_height() - BACK_NEXT_H - pinned_h)
        .show(ui, |ui| {
            // Only what the scroll area shows counts as on screen.
            out.rec.set_clip(ui.clip_rect());
            if short {
                header_ui(ui, i, lesson.title);
            }
            // Read, predict, then try: the text first, the question, the task.
            text_ui(ui, lesson);
            if !pinned {
                let top = ui.cursor().top();
                try_ui(ui, lab, with_speed, shown, out);
                measured = ui.cursor().top() - top;
            }
            teacher_note_ui(ui, lesson, out);
        });
    out.rec.set_clip(ui.clip_rect());
    if pinned {
        let top = ui.cursor().top();
        try_ui(ui, lab, with_speed, shown, out);
        measured = ui.cursor().top() - top;
    }
    let pin = Pin {
        height: measured,
        pinned,
    };
    ui.data_mut(|d| d.insert_temp(pin_id, pin));
    if pinned && (measured - last.height).abs() > 0.5 {
        // The next frame gives them their new height. (A discarded pass
        // would leave the plots' caches a drawing with stale axes.)
        ui.ctx().request_repaint();
    }
    // Back and Next stay at the bottom of the region.
    ui.add_space((ui.available_height() - BACK_NEXT_H).max(0.0));
    back_next_ui(ui, i, out);
}

/// The lesson's paragraphs, its equation and its source.
fn text_ui(ui: &mut Ui, lesson: &crate::app::lessons::Lesson) {
    for p in lesson.paragraphs {
        ui.label(*p);
        ui.add_space(4.0);
    }
    if let Some(eq) = lesson.equation {
        egui::Frame::group(ui.style()).show(ui, |ui| {
            ui.label(RichText::new(eq).monospace());
        });
    }
    ui.label(
        RichText::new(format!("From the {}.", lesson.section))
            .small()
            .weak(),
    );
}

/// The question, then the task card.
fn try_ui(
    ui: &mut Ui,
    lab: &Lab,
    with_speed: bool,
    shown: &mut Shown<LearnFigures>,
    out: &mut UiOut,
) {
    ui.add_space(6.0);
    question_ui(ui, lab, out);
    ui.add_space(6.0);
    task_ui(ui, lab, with_speed, shown, out);
    ui.add_space(6.0);
}

/// The task card: the task, its tick, what the page saw so far, the controls.
fn task_ui(
    ui: &mut Ui,
    lab: &Lab,
    with_speed: bool,
    shown: &mut Shown<LearnFigures>,
    out: &mut UiOut,
) {
    let lessons = &lab.lessons;
    let done = lessons.is_done(lessons.index);
    let card = egui::Frame::group(ui.style()).show(ui, |ui| {
        ui.horizontal_wrapped(|ui| {
            let (mark, ink, said) = if done {
                ("✔", color(ui, &DONE), "task done")
            } else {
                ("☐", color(ui, &TO_DO), "task to do")
            };
            ui.label(RichText::new(mark).color(ink).size(20.0))
                .accessible_name(said);
            ui.label(RichText::new(format!("Try this: {}", lessons.lesson().task)).strong());
        });
        for (seen, text) in cues(lessons.index, &lessons.progress) {
            let (mark, ink) = if seen {
                ("✔", color(ui, &DONE))
            } else {
                ("·", ui.visuals().weak_text_color())
            };
            ui.label(RichText::new(format!("{mark} {text}")).color(ink).small());
        }
        if done {
            let done = RichText::new("✔ Done! Go on with Next, or keep exploring.");
            ui.label(done.color(color(ui, &DONE)));
        }
        ui.add_space(4.0);
        lesson_controls_ui(ui, lab, with_speed, shown, out);
    });
    out.rec
        .rect("lesson_task", card.response.rect.intersect(ui.clip_rect()));
}

/// "Lesson i of n" and the title.
fn header_ui(ui: &mut Ui, i: usize, title: &str) {
    ui.label(
        RichText::new(format!("Lesson {} of {LESSON_COUNT}", i + 1))
            .small()
            .weak(),
    );
    let heading = ui.heading(title);
    crate::app::a11y::semantics::heading(&heading, 2);
}

/// Back and Next, at the bottom of the lesson.
fn back_next_ui(ui: &mut Ui, i: usize, out: &mut UiOut) {
    ui.separator();
    ui.horizontal(|ui| {
        let back = ui
            .add_enabled(i > 0, egui::Button::new("◀ Back"))
            .accessible_name("Back")
            .on_hover_text("The previous lesson (key B or ←).");
        out.rec.rect("lesson_back", back.rect);
        if back.clicked() {
            out.send(Action::LessonPrev);
        }
        let next = ui
            .button(next_label(i))
            .accessible_name(if i + 1 < LESSON_COUNT {
                "Next"
            } else {
                "Open the Lab"
            })
            .on_hover_text("The next lesson, or the Lab after the last (key N or →).");
        out.rec.rect("lesson_next", next.rect);
        if next.clicked() {
            out.send(Action::LessonNext);
        }
    });
}
