//! The lab's panels through the real UI, natively (egui_kittest): each test
//! finds a panel's main control by role and accessible name, presses it,
//! and checks the state; every input widget on screen has a name.

use egui::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use limit_cycle_lab::app::lessons::Mode;
use limit_cycle_lab::app::state::Effect;
use limit_cycle_lab::model::Case;

use super::page::{Page, page, press};

/// The lab on a tall laptop screen: every section of the side panel visible.
fn lab_page() -> Harness<'static, Page> {
    page("?mode=lab", 1280.0, 1600.0)
}

/// Opens the collapsible section `name`.
fn open(h: &mut Harness<'static, Page>, name: &str) {
    h.get_by_role_and_label(Role::DisclosureTriangle, name)
        .click();
    h.run_steps(2);
}

#[test]
fn top_bar_switches_to_the_lessons_and_opens_a_lesson() {
    let mut h = lab_page();
    press(&mut h, "Lessons");
    assert_eq!(h.state().lab().lessons.mode, Mode::Lessons);
    h.get_by_label_contains("lesson 4: ").click();
    h.run_steps(2);
    assert_eq!(h.state().lab().lessons.index, 3);
    press(&mut h, "Lab");
    assert_eq!(h.state().lab().lessons.mode, Mode::Lab);
}

#[test]
fn playback_bar_pauses_steps_and_resets() {
    let mut h = lab_page();
    assert!(h.state().lab().state.playback.playing);
    press(&mut h, "pause");
    assert!(!h.state().lab().state.playback.playing);
    let before = h.state().lab().state.walker.steps();
    press(&mut h, "step");
    h.run_steps(3);
    assert!(
        h.state().lab().state.walker.steps() > before,
        "a stride was taken"
    );
    press(&mut h, "reset");
    assert_eq!(h.state().lab().state.walker.steps(), 0);
}

#[test]
fn model_presets_and_the_fit_button() {
    let mut h = lab_page();
    press(&mut h, "reference");
    let slope = h.state().lab().state.walker.params().slope;
    assert_eq!(slope, Case::Reference.params().expect("thesis case").slope);
    press(&mut h, "slope-modified");
    press(&mut h, "Fit");
    for _ in 0..400 {
        if h.state().lab().state.walker.policy().is_some() {
            break;
        }
        h.run_steps(1);
    }
    assert!(
        h.state().lab().state.walker.policy().is_some(),
        "the fit put a policy on the walker"
    );
}

#[test]
fn push_and_virtual_gravity() {
    let mut h = lab_page();
    press(&mut h, "push");
    assert!(h.state().lab().state.walker.push_pending());
    press(&mut h, "virtual gravity");
    assert_eq!(
        limit_cycle_lab::app::report::controller_name(h.state().lab()),
        "virtual-gravity"
    );
    press(&mut h, "passive");
    assert_eq!(
        limit_cycle_lab::app::report::controller_name(h.state().lab()),
        "passive"
    );
}

#[test]
fn learn_starts_learning_and_the_fast_checkbox_sets_fast_mode() {
    let mut h = lab_page();
    press(&mut h, "learn fast, draw less");
    assert!(h.state().lab().state.learning.settings.fast);
    press(&mut h, "learn");
    for _ in 0..400 {
        if h.state()
            .lab()
            .state
            .learning
            .job
            .as_ref()
            .is_some_and(|j| j.iteration().0 >= 1)
        {
            break;
        }
        h.run_steps(1);
    }
    let job = h
        .state()
        .lab()
        .state
        .learning
        .job
        .as_ref()
        .expect("a learning run");
    assert!(job.iteration().0 >= 1, "an iteration completed");
}

#[test]
fn advanced_settings_apply_to_the_next_run() {
    let mut h = lab_page();
    open(&mut h, "advanced");
    let batch = h.get_by_role_and_label(Role::SpinButton, "batch");
    batch.set_value_accesskit(20.0);
    h.run_steps(2);
    assert_eq!(h.state().lab().state.learning.settings.power.batch, 20);
}

#[test]
fn files_export_a_policy_as_a_download() {
    let mut h = lab_page();
    press(&mut h, "Fit");
    for _ in 0..400 {
        if h.state().lab().state.policy.fit.is_none()
            && h.state().lab().state.walker.policy().is_some()
        {
            break;
        }
        h.run_steps(1);
    }
    open(&mut h, "export and import");
    press(&mut h, "export policy");
    let downloads: Vec<&str> = (h.state().effects.iter())
        .filter_map(|e| match e {
            Effect::Download { file_name, .. } => Some(file_name.as_str()),
            Effect::PickFile(_) | Effect::CopyText(_) => None,
        })
        .collect();
    assert_eq!(downloads.len(), 1, "{downloads:?}");
    assert!(downloads[0].ends_with(".json"), "{downloads:?}");
    press(&mut h, "import policy");
    assert!(matches!(
        h.state().effects.last(),
        Some(Effect::PickFile(_))
    ));
}

#[test]
fn analysis_scans_the_basin_analyses_the_gait_and_measures_table_1() {
    let mut h = lab_page();
    open(&mut h, "basin of attraction");
    press(&mut h, "scan the basin");
    let lab = h.state().lab();
    assert!(
        lab.state.scan.is_some() || lab.res.training.is_some(),
        "a scan started"
    );
    open(&mut h, "gait analysis");
    press(&mut h, "analyse passive gait");
    assert!(h.state().lab().state.gait.analysis.is_some());
    press(&mut h, "bifurcation diagram");
    assert!(h.state().lab().state.gait.bifurcation.is_some());
    press(&mut h, "virtual gravity");
    open(&mut h, "Table 1");
    press(&mut h, "measure walker's controller");
    assert!(
        !h.state().lab().state.table.rows.is_empty(),
        "a row was measured"
    );
}

#[test]
fn share_link_goes_to_the_clipboard_and_reset_all_asks_first() {
    let mut h = lab_page();
    press(&mut h, "copy share link");
    let copied = h
        .state()
        .effects
        .iter()
        .any(|e| matches!(e, Effect::CopyText(t) if t.contains("mode=lab")));
    assert!(copied, "{:?}", h.state().effects);
    press(&mut h, "pause");
    press(&mut h, "⟲ reset all");
    assert!(
        !h.state().lab().state.playback.playing,
        "nothing reset before the answer"
    );
    h.get_by_label_contains("yes").click();
    h.run_steps(2);
    assert!(h.state().lab().state.playback.playing, "a fresh page plays");
}

#[test]
fn every_input_widget_has_a_name_in_every_screen() {
    for q in [
        "?mode=lab",
        "?lesson=0",
        "?lesson=1",
        "?lesson=2",
        "?lesson=3",
        "?lesson=4",
        "?lesson=5",
        "?lesson=6",
    ] {
        for (w, hh) in [(1280.0, 720.0), (1024.0, 768.0), (390.0, 844.0)] {
            let mut h = page(q, w, hh);
            h.run_steps(2);
            let unnamed = h.unnamed_widgets();
            assert!(unnamed.is_empty(), "{q} at {w}×{hh}: {unnamed:#?}");
        }
    }
}

/// The name check can fail: a slider with neither a label nor a tooltip is unnamed.
#[test]
fn the_name_check_finds_an_unnamed_slider() {
    let mut v = 0.5;
    let mut h = Harness::builder()
        .with_accessibility_check(false)
        .build_ui(move |ui| {
            ui.add(egui::Slider::new(&mut v, 0.0..=1.0));
        });
    h.run();
    // The slider and its number box.
    assert_eq!(h.unnamed_widgets().len(), 2, "{:?}", h.unnamed_widgets());
}
