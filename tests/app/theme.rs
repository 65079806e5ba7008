//! Issue 29's page preferences through the real UI, natively (egui_kittest):
//! the light theme (the top bar's toggle found by its name, the D key, a
//! command, stored settings, the browser's colour scheme on a first visit),
//! reduced motion (the walker waits for Play), a touch screen's pinch zoom
//! (capped at a 320-point-wide page), each plot's text alternative in the
//! accessibility tree (refreshed at most once a second) with its "data
//! (CSV)" button, and the keys overlay.

use egui::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use limit_cycle_lab::app::lab::Lab;
use limit_cycle_lab::app::shell::Shell;
use limit_cycle_lab::app::shell::zoom::{MIN_WIDTH_POINTS, pinched};
use limit_cycle_lab::app::startup::{self, BrowserPrefs};
use limit_cycle_lab::app::state::persist::SavedPrefs;
use limit_cycle_lab::app::state::{Action, Effect, Resources, Theme, command};

use super::page::clock;

struct Page {
    shell: Shell,
    effects: Vec<Effect>,
    /// Actions for the next frame, as the host hands over commands.
    pending: Vec<Action>,
}

impl Page {
    /// Hands `a` to the shell on the next frame, as a command would.
    fn send(&mut self, a: Action) {
        self.pending.push(a);
    }
}

/// A lab opened as the page opens it: preferences, then the query.
fn lab(query: &str, stored: Option<SavedPrefs>, browser: BrowserPrefs) -> Lab {
    let (res, error) = Resources::new(clock);
    assert_eq!(error, None);
    let mut lab = Lab::new(res, error);
    startup::prefer(&mut lab, stored, browser);
    startup::start(&mut lab, None, query);
    lab
}

/// The page of `lab`, `w` × `h` points.
fn page_of(lab: Lab, w: f32, h: f32) -> Harness<'static, Page> {
    let page = Page {
        shell: Shell::new(lab),
        effects: Vec::new(),
        pending: Vec::new(),
    };
    let mut h = Harness::builder()
        .with_size(egui::vec2(w, h))
        .allow_missing_glyphs()
        .build_ui_state(
            |ui, p: &mut Page| {
                let arrived = std::mem::take(&mut p.pending);
                let end = p.shell.frame_ui(ui, arrived);
                p.effects.extend(end.effects);
            },
            page,
        );
    h.run_steps(2);
    h
}

fn page(query: &str) -> Harness<'static, Page> {
    page_of(lab(query, None, BrowserPrefs::default()), 1280.0, 900.0)
}

fn status(h: &Harness<'static, Page>) -> limit_cycle_lab::app::state::Status {
    h.state().shell.status()
}

#[test]
fn the_top_bar_toggle_and_the_d_key_switch_the_theme() {
    let mut h = page("?mode=lab");
    assert_eq!(status(&h).theme, "dark");
    assert!(h.ctx.global_style().visuals.dark_mode);
    h.get_by_label("light theme").click();
    h.run_steps(2);
    assert_eq!(status(&h).theme, "light");
    assert_eq!(h.ctx.theme(), egui::Theme::Light);
    assert!(!h.ctx.global_style().visuals.dark_mode);
    h.key_press(egui::Key::D);
    h.run_steps(2);
    assert_eq!(status(&h).theme, "dark");
    assert_eq!(h.ctx.theme(), egui::Theme::Dark);
}

#[test]
fn a_command_sets_the_theme_and_a_bad_one_is_refused() {
    let actions = command::parse(r#"{"set":{"theme":"light"}}"#).expect("a theme command");
    assert_eq!(actions, vec![Action::SetTheme(Theme::Light)]);
    let mut lab = lab("?mode=lab", None, BrowserPrefs::default());
    lab.apply_all(actions);
    assert_eq!(limit_cycle_lab::app::report::status(&lab).theme, "light");
    let e = command::parse(r#"{"set":{"theme":"blue"}}"#).expect_err("no blue theme");
    assert!(e.contains("\"dark\" or \"light\""), "{e}");
}

#[test]
fn a_first_visit_follows_the_browser_and_a_stored_choice_wins() {
    let light = BrowserPrefs {
        light: true,
        reduced_motion: false,
    };
    assert_eq!(lab("", None, light).res.prefs.theme, Theme::Light);
    assert_eq!(
        lab("", None, BrowserPrefs::default()).res.prefs.theme,
        Theme::Dark
    );
    let dark = SavedPrefs { theme: Theme::Dark };
    assert_eq!(lab("", Some(dark), light).res.prefs.theme, Theme::Dark);
    // What is stored is what the student has now.
    let mut l = lab("", None, light);
    l.apply(Action::SetTheme(Theme::Dark));
    let stored = serde_json::to_string(&SavedPrefs::of(&l.res.prefs)).expect("json");
    assert_eq!(stored, r#"{"theme":"dark"}"#);
    let back: SavedPrefs = serde_json::from_str(&stored).expect("it loads");
    assert_eq!(back.theme, Theme::Dark);
}

#[test]
fn with_reduced_motion_the_walker_waits_for_play() {
    let reduced = BrowserPrefs {
        light: false,
        reduced_motion: true,
    };
    let mut h = page_of(lab("?lesson=0", None, reduced), 1280.0, 900.0);
    h.run_steps(8);
    let s = status(&h);
    assert!(
        !s.playing && s.reduced_motion,
        "the walker starts on its own"
    );
    assert_eq!(s.walker.time, 0.0, "and it has not moved");
    h.get_by_label("▶ play").click();
    h.run_steps(4);
    assert!(status(&h).playing, "Play starts it");
    assert!(status(&h).walker.time > 0.0);
    // A lesson opened now keeps it as the student left it; "reset all" stops it.
    h.state_mut().send(Action::LessonNext);
    h.run_steps(2);
    assert!(status(&h).playing);
    h.state_mut().send(Action::ResetAll);
    h.run_steps(2);
    assert!(!status(&h).playing, "a reset does not start it either");
    // Without the preference a lesson opens playing, as before.
    let h = page("?lesson=0");
    assert!(status(&h).playing && !status(&h).reduced_motion);
}

#[test]
fn a_pinch_zooms_up_to_a_320_point_page_and_never_below_the_browser_s_zoom() {
    // 1280 points wide at zoom 1: at most 4×.
    assert_eq!(pinched(1.0, 1.5, 1280.0), 1.5);
    assert_eq!(pinched(3.0, 2.0, 1280.0), 1280.0 / MIN_WIDTH_POINTS);
    assert_eq!(pinched(1.2, 0.5, 1280.0), 1.0);
    assert_eq!(pinched(1.0, f32::NAN, 1280.0), 1.0);
    // A phone 390 points wide zooms to 390 / 320.
    assert_eq!(pinched(1.0, 3.0, 390.0), 390.0 / 320.0);
    // Two fingers moving apart on the page, then partly back, given as
    // eframe's web runner gives them: in points at the zoom of the moment,
    // only the fingers that moved, with frames between that bring none.
    let mut h = page("?lesson=0");
    let touch = |h: &Harness<'static, Page>, id: u64, phase: egui::TouchPhase, x_px: f32| {
        let zoom = h.ctx.zoom_factor();
        egui::Event::Touch {
            device_id: egui::TouchDeviceId(1),
            id: egui::TouchId(id),
            phase,
            pos: egui::pos2(x_px / zoom, 400.0 / zoom),
            force: None,
        }
    };
    // As eframe's web runner does, the first finger moves the pointer too.
    h.event(egui::Event::PointerMoved(egui::pos2(600.0, 400.0)));
    // Both fingers down or up at once, at `left_px` and `right_px`.
    let both = |h: &mut Harness<'static, Page>, phase, left_px, right_px| {
        let (left, right) = (touch(h, 1, phase, left_px), touch(h, 2, phase, right_px));
        h.event(left);
        h.event(right);
        h.run_steps(2);
    };
    both(&mut h, egui::TouchPhase::Start, 600.0, 700.0);
    let mut zooms = Vec::new();
    // Half-spreads (px) from 50 out to 150, then back to 80.
    for half in (6..=15).chain((8..=14).rev()).map(|k| 10.0 * k as f32) {
        let e = touch(&h, 1, egui::TouchPhase::Move, 650.0 - half);
        h.event(e);
        h.run_steps(1);
        let e = touch(&h, 2, egui::TouchPhase::Move, 650.0 + half);
        h.event(e);
        h.run_steps(3);
        zooms.push((half, h.ctx.zoom_factor()));
    }
    for &(half, zoom) in &zooms {
        // The zoom follows the fingers' spread on the screen.
        assert!(
            (zoom - half / 50.0).abs() < 1e-3,
            "at a half-spread of {half} px: zoom {zoom}, {zooms:?}"
        );
    }
    both(&mut h, egui::TouchPhase::End, 570.0, 730.0);
    assert!(
        (h.ctx.zoom_factor() - 1.6).abs() < 1e-3,
        "the zoom stays where the fingers left it"
    );
}

/// The accessible name of the image node whose name starts with `start`.
fn plot_text(h: &Harness<'static, Page>, start: &str) -> String {
    let node = h
        .query_all_by_role(Role::Image)
        .find(|n| {
            n.accesskit_node()
                .label()
                .is_some_and(|l| l.starts_with(start))
        })
        .unwrap_or_else(|| panic!("no image named {start}…"));
    node.accesskit_node().label().unwrap_or_default()
}

#[test]
fn each_plot_is_named_by_its_sentence_refreshed_at_most_once_a_second() {
    // Lesson 2 shows the portrait and the energies.
    let mut h = page("?lesson=1");
    let first = plot_text(&h, "Phase portrait (θ, dθ/dt): ");
    assert!(first.ends_with("shown."), "{first}");
    assert!(plot_text(&h, "Energy").ends_with('.'));
    // The walker strides on; within the second the name stays.
    let steps = h.state().shell.lab().state.walker.steps();
    h.run_steps(3);
    assert_eq!(
        plot_text(&h, "Phase portrait"),
        first,
        "changed within 0.75 s"
    );
    let mut later = first.clone();
    for _ in 0..40 {
        h.run_steps(1);
        later = plot_text(&h, "Phase portrait");
        if later != first {
            break;
        }
    }
    assert!(h.state().shell.lab().state.walker.steps() > steps);
    assert_ne!(later, first, "the sentence follows the walker");
}

#[test]
fn each_plot_s_csv_button_downloads_its_table() {
    let mut h = page("?mode=lab");
    h.run_steps(4);
    h.get_by_label("data (CSV) of the energy plot").click();
    h.run_steps(2);
    let download = h.state().effects.iter().find_map(|e| match e {
        Effect::Download {
            file_name,
            mime,
            text,
        } => Some((file_name.clone(), *mime, text.clone())),
        Effect::PickFile(_) | Effect::CopyText(_) => None,
    });
    let (name, mime, text) = download.expect("a download");
    assert_eq!((name.as_str(), mime), ("energy.csv", "text/csv"));
    assert!(
        text.starts_with("t_s,V_J,T_J,E_J\n"),
        "{}",
        &text[..40.min(text.len())]
    );
    assert!(text.lines().count() > 10, "one row per sample");
}

#[test]
fn the_keys_overlay_lists_the_keyboard_and_the_theme_key() {
    let mut h = page("?mode=lab");
    h.get_by_label("keyboard help").click();
    h.run_steps(2);
    for key in [
        "Tab  Shift+Tab",
        "Enter  Space",
        "arrows  Enter",
        "T",
        "M",
        "D",
    ] {
        assert!(
            h.query_all_by_label(key).next().is_some(),
            "{key} is not listed"
        );
    }
}
