//! The still regions and plot parts (`app::shell::still`, `app::views::still`):
//! a frame that builds no accessibility tree, long after the last input,
//! repaints the controls from their last drawing, keeps their layout
//! records, and draws them whole again on input and in every tree frame.

use egui_kittest::kittest::{NodeT as _, Queryable as _};

use crate::page::{Page, page};

/// Whether the page's widgets are in this frame's accessibility tree
/// (kittest reads it: a repainted region adds no nodes).
fn learn_button_in_tree(h: &egui_kittest::Harness<'static, Page>) -> bool {
    h.query_by_label("learn").is_some()
}

#[test]
fn quiet_frames_without_a_tree_repaint_the_controls_and_keep_their_records() {
    let mut h = page("?mode=lab", 1400.0, 1000.0);
    h.state_mut().tree_frames = false;
    h.run_steps(2);
    assert!(
        !learn_button_in_tree(&h),
        "no input yet: repainted, no widgets laid out"
    );
    let learn = h.state().shell.records().find("learn_button");
    assert!(learn.is_some(), "the layout records are kept");
    // A key: whole, in its frame and for `QUIET_S` after it.
    h.key_press(egui::Key::Escape);
    h.run_steps(1);
    assert!(learn_button_in_tree(&h), "the frame with input");
    // kittest's frames are 0.25 s apart.
    h.run_steps(2);
    assert!(learn_button_in_tree(&h), "half a second after it");
    h.run_steps(3);
    assert!(!learn_button_in_tree(&h), "more than a second after it");
    // A tree frame draws everything whole, so the mirror sees every widget.
    h.state_mut().tree_frames = true;
    h.run_steps(1);
    assert!(learn_button_in_tree(&h));
}

#[test]
fn every_frame_that_builds_a_tree_draws_the_controls_whole() {
    let mut h = page("?mode=lab", 1400.0, 1000.0);
    for _ in 0..12 {
        h.run_steps(1);
        assert!(learn_button_in_tree(&h));
    }
}

/// A tap at `at`, as a browser sends it: the pointer there and pressed in
/// one frame (no move in the frames before), released in the next.
fn tap(h: &mut egui_kittest::Harness<'static, Page>, at: egui::Pos2) {
    h.input_mut().events.push(egui::Event::PointerMoved(at));
    for pressed in [true, false] {
        h.input_mut().events.push(egui::Event::PointerButton {
            pos: at,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
        h.run_steps(1);
    }
    h.run_steps(1);
}

#[test]
fn a_tap_after_a_quiet_while_presses_the_repainted_button() {
    let mut h = page("?mode=lab", 1400.0, 1000.0);
    h.state_mut().tree_frames = false;
    h.run_steps(6);
    assert!(!learn_button_in_tree(&h), "repainted");
    let playing = h.state().lab().state.playback.playing;
    let [x, y, w, bh] = (h.state().shell.records().find("play_button")).expect("recorded");
    tap(&mut h, egui::pos2(x + 0.5 * w, y + 0.5 * bh));
    let now = h.state().lab().state.playback.playing;
    assert_ne!(now, playing, "the tap pressed play/pause");
}

/// Each widget's id, whether egui may click or drag it, whether it may
/// focus it, and whether it was drawn as a disabled control.
type Live = (egui::Id, bool, bool, bool);

fn live_widgets(h: &egui_kittest::Harness<'static, Page>) -> Vec<Live> {
    let mut live: Vec<_> = h.ctx.viewport(|v| {
        (v.prev_pass.widgets.layer_ids())
            .flat_map(|layer| v.prev_pass.widgets.get_layer(layer))
            .map(|w| {
                let on = w.enabled && w.sense.interactive();
                let disabled = !w.enabled && w.sense.interactive();
                (w.id, on, w.enabled && w.sense.is_focusable(), disabled)
            })
            .collect()
    });
    live.sort_by_key(|w| w.0.value());
    live.dedup();
    live
}

#[test]
fn a_repainted_disabled_button_stays_disabled() {
    let mut h = page("?mode=lab", 1400.0, 1000.0);
    h.run_steps(1);
    let whole = live_widgets(&h);
    let reset = h.query_by_label("reset policy").expect("drawn whole");
    assert!(
        reset.accesskit_node().is_disabled(),
        "no policy to reset yet"
    );
    let disabled: Vec<egui::Id> = (whole.iter()).filter(|w| w.3).map(|w| w.0).collect();
    assert!(!disabled.is_empty(), "the lab has disabled controls");
    h.state_mut().tree_frames = false;
    h.run_steps(6);
    assert!(!learn_button_in_tree(&h), "repainted");
    let repainted = live_widgets(&h);
    let live = |id: egui::Id| (repainted.iter()).find(|r| r.0 == id).map(|r| (r.1, r.2));
    for id in disabled {
        assert_eq!(live(id), Some((false, false)), "{id:?}: registered, inert");
    }
    let differ: Vec<_> = (whole.iter())
        .filter(|w| live(w.0).is_some_and(|r| r != (w.1, w.2)))
        .collect();
    assert!(
        differ.is_empty(),
        "senses changed on repainting: {differ:?}"
    );
}

#[test]
fn the_frame_after_a_scan_ends_shows_its_end() {
    use limit_cycle_lab::app::shell::Repaint;
    use limit_cycle_lab::app::state::Action;
    let mut h = page("?lesson=2", 1400.0, 1000.0);
    h.state_mut().tree_frames = false;
    h.run_steps(6);
    // Lesson 4 opens with its scan, playing, and is paused: commands, not
    // input, so the page is calm again from the frame after.
    (h.state_mut().arriving).extend([Action::SetLesson(3), Action::TogglePlay]);
    let hint = "Click a cell of the basin map";
    let mut frames = 0;
    while h.state().lab().is_busy() || frames == 0 {
        h.run_steps(1);
        frames += 1;
        assert!(
            frames < 400,
            "the scan ends: {:?}",
            h.state().lab().busy_parts()
        );
    }
    // The last job ended in this frame: the host is asked for the one that shows it.
    assert_eq!(
        h.state().repaint,
        Some(Repaint::Now),
        "after {frames} frames"
    );
    h.run_steps(1);
    assert!(
        h.query_by_label_contains(hint).is_some(),
        "the lesson is drawn whole in the frame after the scan's end"
    );
    assert_eq!(
        h.state().repaint,
        Some(Repaint::OnInput),
        "then the page idles"
    );
    h.run_steps(1);
    assert!(h.query_by_label_contains(hint).is_none(), "then repainted");
}
