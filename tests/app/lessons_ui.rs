//! Each lesson through the real UI, natively (egui_kittest), as a student
//! takes it: the lesson opened by its link, its question answered with the
//! choice's button, its task done with the widgets found by role and
//! accessible name (buttons by label, sliders set as assistive technology
//! sets them, the basin map by its keyboard cursor), frames run until the
//! page ticks the task, and the answer revealed. Also: the teacher's note
//! behind its toggle, the last lesson's way to the Lab, and a vertical swipe
//! over a lesson's slider that scrolls the lesson instead of moving it.

use egui::{Key, Role};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use limit_cycle_lab::app::lab::Lab;
use limit_cycle_lab::app::lessons::{LESSONS, Mode};
use limit_cycle_lab::synthesis::training::{BasinOutcome, BasinPoint, ScanGrid};

use super::page::{Page, page, press};

/// Lesson `i` on a tall laptop screen: its whole panel in view.
fn lesson_page(i: usize) -> Harness<'static, Page> {
    let h = page(&format!("?lesson={i}"), 1280.0, 1600.0);
    assert_eq!(h.state().lab().lessons.index, i);
    h
}

/// Takes `n` strides with the playback bar's "step" button.
fn strides(h: &mut Harness<'static, Page>, n: usize) {
    for _ in 0..n {
        press(h, "step");
    }
}

/// Draws frames until `done` holds, at most `max`; whether it held.
fn frames_until(h: &mut Harness<'static, Page>, max: usize, done: impl Fn(&Lab) -> bool) -> bool {
    for _ in 0..max {
        if done(h.state().lab()) {
            return true;
        }
        h.run_steps(1);
    }
    done(h.state().lab())
}

/// Answers the open lesson's question with its choice `i`, by the button's text.
fn predict(h: &mut Harness<'static, Page>, i: usize) {
    let lesson = h.state().lab().lessons.lesson();
    press(h, lesson.prediction.choices[i]);
    let chosen = h.state().lab().lessons.prediction().chosen;
    assert_eq!(chosen, Some(i), "{}", lesson.id);
    let said = format!("You chose “{}”", lesson.prediction.choices[i]);
    assert!(h.query_by_label_contains(&said).is_some(), "{said}");
}

/// The task of lesson `i` is ticked, its answer revealed and shown as right.
fn ticked_and_revealed(h: &Harness<'static, Page>, i: usize) {
    let lessons = &h.state().lab().lessons;
    assert!(
        lessons.is_done(i),
        "lesson {}: {:?}",
        i + 1,
        lessons.progress
    );
    let p = lessons.prediction();
    assert!(
        p.revealed && p.answer == p.chosen,
        "lesson {}: {p:?}",
        i + 1
    );
    assert!(
        h.query_by_label_contains("✔ Right:").is_some(),
        "lesson {}",
        i + 1
    );
    assert!(
        h.query_by_label_contains("Done! Go on").is_some(),
        "lesson {}",
        i + 1
    );
}

/// Sets the slider named `name` as assistive technology does.
fn set_slider(h: &mut Harness<'static, Page>, name: &str, value: f64) {
    h.get_by_role_and_label(Role::Slider, name)
        .set_value_accesskit(value);
    h.run_steps(2);
}

#[test]
fn lesson_1_twenty_steps_then_a_steep_slope_where_the_foot_lifts_off() {
    let mut h = lesson_page(0);
    predict(&mut h, 1);
    strides(&mut h, 20);
    assert!(h.state().lab().lessons.progress.walked_on.is_some());
    set_slider(&mut h, "slope γ (rad)", 0.010);
    assert_eq!(h.state().lab().state.walker.params().slope, 0.010);
    press(&mut h, "reset");
    strides(&mut h, 6);
    assert_eq!(h.state().lab().state.walker.fallen(), Some("liftoff"));
    ticked_and_revealed(&h, 0);
    // The live region said the fall, the task and the answer, each once.
    let said = &h.state().said;
    let once = |start: &str| said.iter().filter(|s| s.starts_with(start)).count() == 1;
    assert!(once("The walker fell: "), "{said:?}");
    assert!(once("Lesson 1: task done."), "{said:?}");
    assert!(once("Answer: "), "{said:?}");
    assert!(
        said.iter().any(|s| s.contains("your prediction was right")),
        "{said:?}"
    );
}

/// Runs frames until the page knows its period-one cycle.
fn wait_for_cycle(h: &mut Harness<'static, Page>) {
    assert!(frames_until(h, 400, |l| l.state.cycle.last().is_some()));
}

#[test]
fn lesson_2_a_push_and_the_return_to_the_cycle() {
    let mut h = lesson_page(1);
    predict(&mut h, 1);
    wait_for_cycle(&mut h);
    strides(&mut h, 3);
    press(&mut h, "push");
    assert!(h.state().lab().state.walker.push_pending());
    for _ in 0..20 {
        if h.state().lab().lessons.is_done(1) {
            break;
        }
        strides(&mut h, 1);
    }
    ticked_and_revealed(&h, 1);
}

#[test]
fn lesson_3_the_error_wobbles_down_then_period_one_is_lost() {
    let mut h = lesson_page(2);
    predict(&mut h, 1);
    wait_for_cycle(&mut h);
    strides(&mut h, 8);
    assert!(h.state().lab().lessons.prediction().revealed);
    let drawn = h.state().drawn();
    assert!(drawn.convergence_points >= 8, "{drawn:?}");
    assert!(
        h.query_by_label_contains("mean factor per stride")
            .is_some()
    );
    assert!(
        h.query_by_label_contains("< 1: every eigenvalue inside")
            .is_some()
    );
    set_slider(&mut h, "slope γ (rad)", 0.0155);
    assert!(frames_until(&mut h, 2000, |l| l.lessons.is_done(2)));
    ticked_and_revealed(&h, 2);
    assert!(
        h.query_by_label_contains("> 1: an eigenvalue outside")
            .is_some()
    );
}

/// The first scanned cell with `outcome`, and its (θ, θ̇) grid index.
fn cell_with(points: &[BasinPoint], outcome: BasinOutcome) -> [i64; 2] {
    let g = ScanGrid::default();
    let p = points
        .iter()
        .find(|p| p.outcome == outcome)
        .unwrap_or_else(|| panic!("no {outcome:?} cell"));
    let at = |v: f64, r: [f64; 3]| ((v - r[0]) / r[2]).round() as i64;
    [at(p.theta, g.theta), at(p.theta_dot, g.theta_dot)]
}

/// Moves the basin map's cursor from `from` to `to` with the arrow keys
/// (the map focused first), and starts the walker there with Enter.
fn start_at_cell(h: &mut Harness<'static, Page>, from: [i64; 2], to: [i64; 2]) {
    h.get_by_label_contains("basin map, cursor").focus();
    // A frame to take the focus and one to keep the arrow keys for the map.
    h.run_steps(2);
    let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
    let keys = [
        (dx.max(0), Key::ArrowRight),
        ((-dx).max(0), Key::ArrowLeft),
        (dy.max(0), Key::ArrowUp),
        ((-dy).max(0), Key::ArrowDown),
    ];
    for (n, key) in keys {
        for _ in 0..n {
            h.key_press(key);
            h.run_steps(1);
        }
    }
    h.key_press(Key::Enter);
    h.run_steps(2);
}

#[test]
fn lesson_4_starts_chosen_with_the_basin_maps_keyboard_cursor() {
    let mut h = lesson_page(3);
    predict(&mut h, 1);
    assert!(frames_until(&mut h, 5000, |l| l.res.training.is_some()));
    let points = h
        .state()
        .lab()
        .res
        .training
        .as_ref()
        .expect("scanned")
        .points
        .clone();
    let start = h.state().lab().state.walker.start();
    let g = ScanGrid::default();
    let mut at = [
        ((start.theta - g.theta[0]) / g.theta[2]).round() as i64,
        ((start.theta_dot - g.theta_dot[0]) / g.theta_dot[2]).round() as i64,
    ];
    for outcome in [
        BasinOutcome::Fell,
        BasinOutcome::Converged,
        BasinOutcome::Walked,
    ] {
        let to = cell_with(&points, outcome);
        start_at_cell(&mut h, at, to);
        at = to;
        let cue = &h.state().lab().lessons.progress.chosen;
        let cell = cue.and_then(|c| c.cell).expect("a scanned cell was chosen");
        assert_eq!(cell.outcome, outcome);
        for _ in 0..25 {
            if !h.state().lab().lessons.progress.start_pending {
                break;
            }
            strides(&mut h, 1);
        }
    }
    let p = &h.state().lab().lessons.progress;
    assert!(
        p.start_fell && p.start_converged && p.yellow_converged,
        "{p:?}"
    );
    ticked_and_revealed(&h, 3);
}

/// Presses "Fit the controller" and draws frames until the walker has the fit's policy.
fn fit(h: &mut Harness<'static, Page>) {
    press(h, "Fit the controller");
    assert!(frames_until(h, 5000, |l| {
        l.state.policy.fit.is_none() && l.state.walker.policy().is_some()
    }));
}

#[test]
fn lesson_5_the_passive_walker_runs_down_and_the_fit_walks_on() {
    let mut h = lesson_page(4);
    predict(&mut h, 1);
    strides(&mut h, 8);
    assert!(h.state().lab().lessons.progress.ran_down_flat);
    fit(&mut h);
    strides(&mut h, 10);
    ticked_and_revealed(&h, 4);
}

#[test]
fn lesson_6_keeps_lesson_5s_field_and_shows_its_work_per_step() {
    let mut h = lesson_page(4);
    fit(&mut h);
    h.get_by_role_and_label(Role::Button, "Next").click();
    h.run_steps(2);
    assert_eq!(h.state().lab().lessons.lesson().id, "potential-field");
    assert!(h.state().lab().state.walker.policy().is_some(), "kept");
    predict(&mut h, 2);
    strides(&mut h, 4);
    assert!(frames_until(&mut h, 2000, |l| l.lessons.is_done(5)));
    ticked_and_revealed(&h, 5);
    let drawn = h.state().drawn();
    assert!(drawn.work_steps >= 3, "{drawn:?}");
    assert!(
        h.query_by_label_contains("steps, each under its bound · total")
            .is_some()
    );
}

#[test]
fn lesson_7_learning_raises_the_return_and_its_next_opens_the_lab() {
    let mut h = lesson_page(6);
    predict(&mut h, 2);
    press(&mut h, "Learn");
    let learned = frames_until(&mut h, 60_000, |l| {
        l.lessons.is_done(6) && l.lessons.progress.iterations >= 3
    });
    assert!(learned, "{:?}", h.state().lab().lessons.progress.gain);
    ticked_and_revealed(&h, 6);
    // The live region says the run's return at the fifth iteration or its end.
    let noted = |h: &Harness<'static, Page>| {
        h.state()
            .said
            .iter()
            .any(|s| s.starts_with("Learning: iteration "))
    };
    for _ in 0..60_000 {
        if noted(&h) {
            break;
        }
        h.run_steps(1);
    }
    assert!(noted(&h), "{:?}", h.state().said);
    press(&mut h, "Open the Lab");
    assert_eq!(h.state().lab().lessons.mode, Mode::Lab);
}

#[test]
fn every_lesson_has_its_teachers_note_behind_a_toggle() {
    for (i, lesson) in LESSONS.iter().enumerate() {
        let mut h = lesson_page(i);
        let note = lesson.teacher.leaves_out;
        assert!(h.query_by_label(note).is_none(), "closed at first");
        h.get_by_role_and_label(Role::DisclosureTriangle, "for teachers")
            .click();
        h.run_steps(2);
        assert!(h.query_by_label(note).is_some(), "lesson {}", i + 1);
        for exact in lesson.teacher.exact {
            assert!(h.query_by_label(&format!("• {exact}")).is_some());
        }
    }
}

/// The slope slider's centre on the phone.
fn slider_centre(h: &Harness<'static, Page>) -> egui::Pos2 {
    h.get_by_role_and_label(Role::Slider, "slope γ (rad)")
        .rect()
        .center()
}

/// A press at `from`, moved by `by` in `steps` frames, then released.
fn drag(h: &mut Harness<'static, Page>, from: egui::Pos2, by: egui::Vec2, steps: usize) {
    let button = |pos, pressed| egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: egui::Modifiers::default(),
    };
    h.event(egui::Event::PointerMoved(from));
    h.event(button(from, true));
    h.run_steps(1);
    for k in 1..=steps {
        h.event(egui::Event::PointerMoved(
            from + by * (k as f32 / steps as f32),
        ));
        h.run_steps(1);
    }
    h.event(button(from + by, false));
    h.run_steps(2);
}

#[test]
fn on_the_phone_a_vertical_swipe_over_a_slider_scrolls_and_a_sideways_drag_sets_it() {
    let mut h = page("?lesson=0", 390.0, 844.0);
    h.get_by_role_and_label(Role::Slider, "slope γ (rad)")
        .scroll_to_me();
    h.run_steps(3);
    let slope = h.state().lab().state.walker.params().slope;
    let before = slider_centre(&h);
    // The finger moves down: the lesson scrolls back up, the slider with it.
    drag(&mut h, before, egui::vec2(0.0, 120.0), 8);
    let after = slider_centre(&h);
    assert_eq!(
        h.state().lab().state.walker.params().slope,
        slope,
        "not moved"
    );
    assert!(
        after.y > before.y + 20.0,
        "scrolled: {before:?} → {after:?}"
    );
    h.get_by_role_and_label(Role::Slider, "slope γ (rad)")
        .scroll_to_me();
    h.run_steps(3);
    let at = slider_centre(&h);
    drag(&mut h, at, egui::vec2(60.0, 4.0), 6);
    assert!(
        h.state().lab().state.walker.params().slope > slope,
        "a sideways drag sets it"
    );
}

#[test]
fn every_plot_on_screen_has_its_tab_highlighted() {
    use egui_kittest::kittest::NodeT as _;
    let mut h = page("?lesson=2", 1280.0, 720.0);
    h.run_steps(2);
    let shown: Vec<_> = h
        .state()
        .shell
        .records()
        .layout
        .iter()
        .map(|(n, _)| n.to_string())
        .collect();
    let lesson = LESSONS[2];
    let mut highlighted = 0;
    for plot in lesson.plots {
        let on_screen = shown.iter().any(|n| n == plot.layout_name());
        let tab = h.get_by_role_and_label(Role::Button, plot.label());
        let selected = tab.accesskit_node().toggled() == Some(egui::accesskit::Toggled::True);
        assert_eq!(selected, on_screen, "{plot:?}");
        highlighted += usize::from(selected);
    }
    assert!(
        highlighted >= 2 && highlighted < lesson.plots.len(),
        "{highlighted}"
    );
}
