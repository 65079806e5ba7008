//! The real page through the screen-reader mirror: in lesson 1 and in the
//! lab, what a screen reader finds (the lesson's heading and text, the task,
//! Back and Next, sliders with their units, checkboxes, radio buttons), and
//! that pressing a mirrored control does what clicking it does.

use super::probe::Probe;
use egui_kittest::Harness;
use limit_cycle_lab::app::a11y::{Attr, DomInput, Tag};
use limit_cycle_lab::app::lab::Lab;
use limit_cycle_lab::app::lessons::{LESSONS, Mode};
use limit_cycle_lab::app::shell::Shell;
use limit_cycle_lab::app::startup;
use limit_cycle_lab::app::state::Resources;

use crate::page::still as clock;

fn page(query: &str) -> Probe<'static, Shell> {
    let (res, error) = Resources::new(clock);
    let mut lab = Lab::new(res, error);
    startup::start(&mut lab, None, query);
    let h = Harness::builder()
        .with_size(egui::vec2(1280.0, 720.0))
        .allow_missing_glyphs()
        .build_ui_state(
            |ui, shell: &mut Shell| {
                let _ = shell.frame_ui(ui, Vec::new());
            },
            Shell::new(lab),
        );
    let mut p = Probe::new(h);
    p.steps(3);
    p
}

#[test]
fn a_lesson_reads_as_heading_text_task_and_controls() {
    let mut p = page("");
    let lesson = &LESSONS[0];
    let d = &p.dom;
    let title = d.get("heading", lesson.title);
    assert_eq!(d.els[&title].tag, Tag::Heading(2));
    let first_words: String = lesson.paragraphs[0]
        .split_whitespace()
        .take(4)
        .collect::<Vec<_>>()
        .join(" ");
    let text = d.get("paragraph", &first_words);
    let task = d.get("paragraph", "Try this");
    let slope = d.get("slider", "slope γ (rad)");
    assert_eq!(
        d.attr(slope, Attr::ValueText),
        Some("0.0040 rad"),
        "{}",
        d.outline()
    );
    // The slider's number field reads its value but is no second Tab stop.
    let field = d.get("spinbutton", "slope γ (rad)");
    assert_eq!(d.attr(field, Attr::TabIndex), Some("-1"), "{}", d.outline());
    let back = d.get("button", "Back");
    assert_eq!(d.attr(back, Attr::Disabled), Some(""));
    let next = d.get("button", "Next");
    let order = d.in_order();
    let at = |id| order.iter().position(|x| *x == id).expect("attached");
    assert!(
        at(title) < at(text) && at(text) < at(task) && at(task) < at(slope) && at(slope) < at(next)
    );
    // Next, pressed through the mirror, opens lesson 2 as a click would.
    p.act(DomInput::Click(next));
    assert_eq!(p.harness.state().lab().lessons.index, 1);
    p.steps(2);
    p.dom.get("heading", LESSONS[1].title);
    assert!(p.dom.find("heading", lesson.title).is_empty());
}

#[test]
fn the_lab_reads_as_its_controls_with_values_and_states() {
    let mut p = page("?mode=lab");
    assert_eq!(p.harness.state().lab().lessons.mode, Mode::Lab);
    let d = &p.dom;
    let mass = d.get("slider", "foot mass m_f (kg)");
    assert_eq!(d.attr(mass, Attr::ValueText), Some("0.00100 kg"));
    let fast = d.get("checkbox", "learn fast, draw less");
    assert_eq!(d.attr(fast, Attr::Checked), Some("false"));
    let pf = d.get("radio", "potential field");
    assert_eq!(d.attr(pf, Attr::Checked), Some("true"));
    let lab = d.get("button", "Lab");
    assert_eq!(d.attr(lab, Attr::Pressed), Some("true"));
    let field = d.get("spinbutton", "foot mass m_f (kg)");
    assert_eq!(d.attr(field, Attr::TabIndex), Some("-1"), "{}", d.outline());
    let advanced = d.get("button", "advanced");
    assert!(d.attr(advanced, Attr::Description).is_some());
    d.get("button", "Fit");
    // The checkbox, pressed through the mirror, turns "learn fast" on.
    p.act(DomInput::Click(fast));
    assert!(p.harness.state().lab().state.learning.settings.fast);
    assert_eq!(p.dom.attr(fast, Attr::Checked), Some("true"));
    // Fit, pressed through the mirror, starts the fit.
    let fit = p.dom.get("button", "Fit");
    p.act(DomInput::Click(fit));
    p.steps(2);
    let s = &p.harness.state().lab().state;
    assert!(s.policy.fit.is_some() || s.walker.policy().is_some());
    // A number field on its own (no slider before it) stays a Tab stop.
    let advanced = p.dom.get("button", "advanced");
    p.act(DomInput::Click(advanced));
    p.steps(2);
    let batch = p.dom.get("spinbutton", "batch");
    assert_eq!(
        p.dom.attr(batch, Attr::TabIndex),
        Some("0"),
        "{}",
        p.dom.outline()
    );
}

#[test]
fn announcements_reach_the_next_frame_end_once() {
    let (res, error) = Resources::new(clock);
    let mut lab = Lab::new(res, error);
    startup::start(&mut lab, None, "");
    let mut shell = Shell::new(lab);
    let ctx = egui::Context::default();
    let mut ends: Vec<Vec<String>> = Vec::new();
    let frame = |shell: &mut Shell, ends: &mut Vec<Vec<String>>| {
        let mut out = ctx.run_ui(egui::RawInput::default(), |ui| {
            ends.push(shell.frame_ui(ui, Vec::new()).announcements);
        });
        // No renderer takes the font texture here (epaint checks, with debug assertions).
        out.textures_delta.clear();
    };
    frame(&mut shell, &mut ends);
    assert!(ends.iter().all(Vec::is_empty), "{ends:?}");
    shell.announce("Task done.");
    shell.announce("The walker fell: it ran out of energy.");
    ends.clear();
    frame(&mut shell, &mut ends);
    frame(&mut shell, &mut ends);
    let said: Vec<&String> = ends.iter().flatten().collect();
    assert_eq!(
        said,
        ["Task done.", "The walker fell: it ran out of energy."]
    );
}

/// The basin map is a focusable application that says where its cursor's
/// start goes (its arrow keys and Enter are passed to egui in the page).
#[test]
fn the_basin_map_is_a_named_focusable_application() {
    let p = page("?lesson=3");
    let d = &p.dom;
    let basin = d.get("application", "basin map, cursor");
    assert_eq!(d.attr(basin, Attr::TabIndex), Some("0"), "{}", d.outline());
}
