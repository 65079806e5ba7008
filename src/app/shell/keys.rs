//! The page's keys: every lesson action has one (the keys overlay lists them).

use crate::app::lab::Lab;
use crate::app::lessons::Mode;
use crate::app::panels::TopBar;
use crate::app::state::Action;
use crate::app::views::PlotArea;

/// Actions from the keyboard (the keys overlay lists them); `?` and `T`
/// change only what is shown (the overlay, the plot tabs).
pub fn key_actions(
    ctx: &egui::Context,
    lab: &Lab,
    top: &mut TopBar,
    plots: &mut PlotArea,
) -> Vec<Action> {
    if ctx.egui_wants_keyboard_input() {
        return Vec::new();
    }
    let slope = lab.state.walker.params().slope;
    let nudge = |d: f64| Action::SetModel {
        slope: Some(((slope + d) / 0.0005).round() * 0.0005),
        foot_mass: None,
    };
    let mode = match lab.lessons.mode {
        Mode::Lessons => Mode::Lab,
        Mode::Lab => Mode::Lessons,
    };
    let pressed: Vec<egui::Key> = ctx.input(|i| {
        i.events
            .iter()
            .filter_map(|e| match e {
                egui::Event::Key {
                    key,
                    pressed: true,
                    repeat: false,
                    ..
                } => Some(*key),
                _ => None,
            })
            .collect()
    });
    let mut out = Vec::new();
    for key in pressed {
        use egui::Key;
        let a = match key {
            Key::L => Action::ToggleLearn,
            Key::Space => Action::TogglePlay,
            Key::S => Action::OneStride,
            Key::R => Action::ResetWalker,
            Key::P => Action::Push,
            Key::F => Action::Fit,
            Key::N | Key::ArrowRight => Action::LessonNext,
            Key::B | Key::ArrowLeft => Action::LessonPrev,
            Key::M => Action::SetMode(mode),
            Key::D => Action::SetTheme(lab.res.prefs.theme.toggled()),
            Key::OpenBracket => nudge(-0.0005),
            Key::CloseBracket => nudge(0.0005),
            Key::Questionmark | Key::Slash => {
                top.help_open = !top.help_open;
                continue;
            }
            Key::T => {
                plots.first += 1;
                continue;
            }
            _ => continue,
        };
        out.push(a);
    }
    out
}
