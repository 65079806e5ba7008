//! The two bars every screen has (PhET's fixed layout): the top bar with the
//! mode switch, the lessons, help and the light/dark switch, and the
//! playback bar at the bottom centre, with "reset all" set apart at its
//! right end.

use egui::{RichText, Ui};

use super::help;
use super::reset_all::ResetAllButton;
use crate::app::lab::Lab;
use crate::app::lessons::{LESSON_COUNT, LESSONS, Mode};
use crate::app::record::{RectName, UiOut};
use crate::app::state::{Action, Theme, settings};

/// What the top bar toggles besides actions: overlays and the controls sheet.
#[derive(Debug, Default)]
pub struct TopBar {
    /// The keys overlay is open.
    pub help_open: bool,
    /// The teacher notes are open.
    pub notes_open: bool,
}

impl TopBar {
    /// Draws the bar; `sheet` is the narrow lab's controls sheet (None when
    /// there is none to toggle).
    pub fn ui(&mut self, ui: &mut Ui, lab: &Lab, sheet: Option<&mut bool>, out: &mut UiOut) {
        let narrow = sheet.is_some() || ui.available_width() < 700.0;
        ui.horizontal_centered(|ui| {
            if !narrow {
                let title = ui.label(RichText::new(crate::app::TITLE).strong().size(17.0));
                crate::app::a11y::semantics::heading(&title, 1);
                ui.separator();
            }
            mode_switch_ui(ui, lab.lessons.mode, out);
            if lab.lessons.mode == Mode::Lessons {
                ui.separator();
                lesson_dots_ui(ui, lab, narrow, out);
            }
            ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                let help = ui
                    .button(RichText::new(" ? ").strong())
                    .on_hover_text("Keys (key ?)")
                    .accessible_name("keyboard help");
                out.rec.rect("help_button", help.rect);
                if help.clicked() {
                    self.help_open = !self.help_open;
                }
                theme_toggle_ui(ui, lab.res.prefs.theme, out);
                if !narrow && ui.button("teacher notes").clicked() {
                    self.notes_open = true;
                }
                if let Some(open) = sheet {
                    let label = if *open {
                        "▾ close controls"
                    } else {
                        "☰ controls"
                    };
                    let b = ui.button(label);
                    out.rec.rect("controls_toggle", b.rect);
                    if b.clicked() {
                        *open = !*open;
                    }
                }
            });
        });
    }
}

/// The light theme on or off: one toggle, named "light theme", pressed while light.
fn theme_toggle_ui(ui: &mut Ui, theme: Theme, out: &mut UiOut) {
    let light = theme == Theme::Light;
    let icon = if light { " ☀ " } else { " ☾ " };
    let b = ui
        .add(egui::Button::new(RichText::new(icon).strong()).selected(light))
        .on_hover_text("Light or dark theme (key D)")
        .accessible_name("light theme");
    out.rec.rect("theme_button", b.rect);
    if b.clicked() {
        out.send(Action::SetTheme(theme.toggled()));
    }
}

fn mode_switch_ui(ui: &mut Ui, mode: Mode, out: &mut UiOut) {
    for (m, label, tip) in [
        (
            Mode::Lessons,
            "Lessons",
            "Short guided lessons, one idea each.",
        ),
        (
            Mode::Lab,
            "Lab",
            "The full dashboard: every control and picture (key M switches).",
        ),
    ] {
        let r = ui
            .selectable_label(mode == m, RichText::new(label).strong())
            .on_hover_text(tip);
        out.rec.rect(RectName::Joined("mode_", m.as_str()), r.rect);
        if r.clicked() && mode != m {
            out.send(Action::SetMode(m));
        }
    }
}

/// One button per lesson, ticked when its task is done; on a narrow screen just "n/7".
fn lesson_dots_ui(ui: &mut Ui, lab: &Lab, narrow: bool, out: &mut UiOut) {
    let l = &lab.lessons;
    if narrow {
        ui.label(format!("lesson {}/{LESSON_COUNT}", l.index + 1));
        return;
    }
    for (i, lesson) in LESSONS.iter().enumerate() {
        let text = if l.is_done(i) {
            format!("{}✔", i + 1)
        } else {
            format!("{}", i + 1)
        };
        let done = if l.is_done(i) { ", done" } else { "" };
        let r = ui
            .selectable_label(l.index == i, text)
            .on_hover_text(lesson.title)
            .accessible_name(format!("lesson {}{done}: {}", i + 1, lesson.title));
        out.rec.rect(RectName::Numbered("lesson_dot_", i), r.rect);
        if r.clicked() && l.index != i {
            out.send(Action::SetLesson(i));
        }
    }
}

/// The playback bar: play/pause, one stride, reset walker and (with
/// `with_speed`, where it has room) speed in the centre; "reset all" at the
/// right end.
pub fn playback_bar_ui(
    ui: &mut Ui,
    lab: &Lab,
    reset_all: &mut ResetAllButton,
    with_speed: bool,
    out: &mut UiOut,
) {
    let s = &lab.state;
    ui.horizontal_centered(|ui| {
        let width = ui.available_width();
        ui.add_space((0.5 * width - if with_speed { 190.0 } else { 150.0 }).max(0.0));
        let play = if s.playback.playing {
            "pause"
        } else {
            "▶ play"
        };
        let b = ui
            .button(RichText::new(play).strong())
            .on_hover_text(help::PLAY);
        out.rec.rect("play_button", b.rect);
        if b.clicked() {
            out.send(Action::TogglePlay);
        }
        let b = ui.button("step").on_hover_text(help::ONE_STRIDE);
        out.rec.rect("stride_button", b.rect);
        if b.clicked() {
            out.send(Action::OneStride);
        }
        let b = ui.button("reset").on_hover_text(help::RESET);
        out.rec.rect("reset_button", b.rect);
        if b.clicked() {
            out.send(Action::ResetWalker);
        }
        let mut speed = s.playback.speed;
        let slider = egui::Slider::new(&mut speed, settings::SPEED_RANGE)
            .logarithmic(true)
            .fixed_decimals(1)
            .suffix("×");
        let slider = |ui: &mut Ui| ui.add(slider).accessible_name("playback speed (×)");
        if with_speed && slider(ui).on_hover_text(help::SPEED).changed() {
            out.send(Action::SetSpeed(speed));
        }
        ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
            reset_all.ui(ui, out);
        });
    });
}
