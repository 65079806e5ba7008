//! The lesson track natively: a first visit opens lesson 1 (index 0), links
//! and commands open lessons and modes (an index out of range is refused, not
//! clamped), each lesson sets up its scenario, and tasks done the way a
//! student would do them are ticked by the page itself.

use limit_cycle_lab::app::lab::Lab;
use limit_cycle_lab::app::lessons::{LESSON_COUNT, LESSONS, LessonState, Mode};
use limit_cycle_lab::app::startup;
use limit_cycle_lab::app::state::{Action, Resources, case_of, command};
use limit_cycle_lab::model::Case;

fn fresh(query: &str) -> Lab {
    let (res, error) = Resources::new(|| 0.0);
    let mut lab = Lab::new(res, error);
    startup::start(&mut lab, None, query);
    lab
}

fn frames(lab: &mut Lab, n: usize) {
    for _ in 0..n {
        lab.frame(1.0 / 60.0);
    }
}

fn done(lab: &Lab) -> bool {
    lab.lessons.is_done(lab.lessons.index)
}

#[test]
fn a_first_visit_opens_lesson_one_and_links_choose_the_screen() {
    let lab = fresh("");
    assert_eq!((lab.lessons.mode, lab.lessons.index), (Mode::Lessons, 0));
    assert_eq!(case_of(lab.state.walker.params()), Case::Reference);
    assert!(lab.state.walker.policy().is_none() && lab.state.playback.playing);
    let lab = fresh("?lesson=4");
    assert_eq!((lab.lessons.mode, lab.lessons.index), (Mode::Lessons, 4));
    assert_eq!(case_of(lab.state.walker.params()), Case::SlopeModified);
    let lab = fresh("?lesson=7");
    assert_eq!(lab.lessons.index, 0, "out of range is refused, not clamped");
    assert!(
        lab.state
            .notes
            .notice
            .as_deref()
            .unwrap_or("")
            .contains("lesson 7")
    );
    let lab = fresh("?mode=lab");
    assert_eq!(lab.lessons.mode, Mode::Lab);
    assert_eq!(
        case_of(lab.state.walker.params()),
        Case::SlopeModified,
        "the lab's default"
    );
    let lab = fresh("?case=mass-modified&param=pf");
    assert_eq!(
        lab.lessons.mode,
        Mode::Lab,
        "a link with lab settings opens the lab"
    );
    // The share link of a lesson opens that lesson; the lab's opens the lab.
    let mut lab = fresh("?lesson=2");
    assert!(lab.share_url().ends_with("?lesson=2"));
    lab.apply(Action::SetMode(Mode::Lab));
    assert!(lab.share_url().contains("mode=lab"));
}

#[test]
fn commands_move_through_the_lessons_and_refuse_bad_indices() {
    let mut lab = fresh("");
    lab.apply_all(command::parse(r#"{"action":"lesson_next"}"#).expect("next"));
    assert_eq!(lab.lessons.index, 1);
    lab.apply_all(command::parse(r#"{"action":"lesson_prev"}"#).expect("prev"));
    lab.apply(Action::LessonPrev);
    assert_eq!(lab.lessons.index, 0, "no lesson before the first");
    lab.apply_all(command::parse(r#"{"set":{"lesson":6}}"#).expect("set"));
    assert_eq!(lab.lessons.index, 6);
    lab.apply(Action::LessonNext);
    assert_eq!(
        lab.lessons.index,
        LESSON_COUNT - 1,
        "no lesson after the last"
    );
    assert_eq!(
        lab.lessons.mode,
        Mode::Lab,
        "the last lesson's Next opens the lab"
    );
    let e = command::parse(r#"{"set":{"lesson":7}}"#).expect_err("7 is out of range");
    assert!(e.contains("0 to 6"), "{e}");
    assert!(command::parse(r#"{"set":{"lesson":-1}}"#).is_err());
    lab.apply_all(command::parse(r#"{"set":{"mode":"lab"}}"#).expect("mode"));
    assert_eq!(lab.lessons.mode, Mode::Lab);
    let ok = command::parse(r#"{"action":"start_from","state":[0.15,0.3,-0.5,0]}"#);
    assert!(ok.is_ok(), "{ok:?}");
    for bad in [
        r#"{"action":"start_from","state":[0.15,0.3,-0.5]}"#,
        r#"{"action":"start_from","state":[2,0.3,-0.5,0]}"#,
        r#"{"action":"start_from"}"#,
        r#"{"action":"start_from","state":[0,0,0,0],"x":1}"#,
    ] {
        assert!(command::parse(bad).is_err(), "{bad}");
    }
    assert!(LessonState::check_index(LESSON_COUNT).is_err());
}

#[test]
fn lesson_one_is_done_by_walking_twenty_steps_and_then_stopping() {
    let mut lab = fresh("");
    for _ in 0..20 {
        lab.apply(Action::OneStride);
        frames(&mut lab, 1);
    }
    assert!(!done(&lab), "walking alone is half the task");
    assert!(lab.lessons.progress.walked_on.is_some());
    // Uphill the collisions win at once.
    lab.apply(Action::SetModel {
        slope: Some(-0.005),
        foot_mass: None,
    });
    for _ in 0..30 {
        lab.apply(Action::OneStride);
        frames(&mut lab, 1);
    }
    assert!(
        lab.state.walker.is_fallen(),
        "uphill the passive walker falls"
    );
    assert!(done(&lab), "{:?}", lab.lessons.progress);
    // The tick stays with the lesson, also after "reset all".
    lab.apply(Action::ResetAll);
    assert!(done(&lab) && lab.lessons.mode == Mode::Lessons);
}

#[test]
fn lesson_five_is_done_by_fitting_and_walking_on_flat_ground() {
    let mut lab = fresh("?lesson=4");
    assert_eq!(LESSONS[4].id, "controller");
    lab.apply(Action::Fit);
    for _ in 0..4000 {
        if lab.state.policy.fit.is_none() {
            break;
        }
        lab.frame(1.0 / 60.0);
    }
    assert!(lab.state.walker.policy().is_some());
    for _ in 0..10 {
        lab.apply(Action::OneStride);
        frames(&mut lab, 1);
    }
    assert!(done(&lab), "{:?}", lab.lessons.progress);
}

#[test]
fn on_flat_ground_the_walker_runs_down_and_that_counts_as_stopping() {
    let mut lab = fresh("");
    for _ in 0..20 {
        lab.apply(Action::OneStride);
        frames(&mut lab, 1);
    }
    lab.apply(Action::SetModel {
        slope: Some(0.0),
        foot_mass: None,
    });
    for _ in 0..8 {
        lab.apply(Action::OneStride);
        frames(&mut lab, 1);
    }
    assert!(!lab.state.walker.is_fallen(), "it does not fall at once");
    assert!(
        done(&lab),
        "shrinking steps count: {:?}",
        lab.lessons.progress
    );
}

#[test]
fn lesson_two_is_done_by_a_push_and_the_return_to_the_cycle() {
    let mut lab = fresh("?lesson=1");
    frames(&mut lab, 2);
    assert!(
        lab.state.cycle.last().is_some(),
        "the lesson keeps the cycle"
    );
    for _ in 0..10 {
        lab.apply(Action::OneStride);
        frames(&mut lab, 1);
    }
    assert!(!done(&lab), "no push yet");
    lab.apply(Action::Push);
    for _ in 0..20 {
        lab.apply(Action::OneStride);
        frames(&mut lab, 1);
        if done(&lab) {
            break;
        }
    }
    assert!(done(&lab), "{:?}", lab.lessons.progress);
}

#[test]
fn lesson_three_is_done_at_the_slope_where_period_one_is_lost() {
    let mut lab = fresh("?lesson=2");
    lab.apply(Action::SetModel {
        slope: Some(0.012),
        foot_mass: None,
    });
    frames(&mut lab, 60);
    assert!(!done(&lab), "0.012 rad is still period one");
    lab.apply(Action::SetModel {
        slope: Some(0.0155),
        foot_mass: None,
    });
    frames(&mut lab, 60);
    assert_eq!(lab.state.attractor.last().and_then(|a| a.period), Some(2));
    assert!(done(&lab), "{:?}", lab.lessons.progress);
}

#[test]
fn lesson_four_is_done_by_starts_that_fall_and_converge() {
    use limit_cycle_lab::model::State;
    let mut lab = fresh("?lesson=3");
    frames(&mut lab, 200);
    assert!(
        lab.res.training.is_some(),
        "the basin is scanned when the lesson opens"
    );
    lab.apply(Action::StartFrom(State::on_section(0.1, -0.68, 0.0)));
    for _ in 0..12 {
        lab.apply(Action::OneStride);
        frames(&mut lab, 1);
    }
    assert!(lab.lessons.progress.start_fell || lab.state.walker.is_fallen());
    lab.apply(Action::StartFrom(State::THESIS_X0));
    for _ in 0..12 {
        lab.apply(Action::OneStride);
        frames(&mut lab, 1);
    }
    assert!(done(&lab), "{:?}", lab.lessons.progress);
}

#[test]
fn in_the_stability_lesson_a_fall_restarts_near_the_cycle() {
    let mut lab = fresh("?lesson=2");
    lab.apply(Action::SetModel {
        slope: Some(0.0155),
        foot_mass: None,
    });
    lab.apply(Action::ResetWalker);
    for _ in 0..30 {
        lab.apply(Action::OneStride);
        frames(&mut lab, 1);
    }
    assert!(
        !lab.state.walker.is_fallen(),
        "from x0 it falls at this slope; the lesson restarts it"
    );
    assert!(
        lab.state.walker.heel_strikes().len() > 5,
        "{}",
        lab.state.walker.heel_strikes().len()
    );
}

/// Walks `n` strides, a frame after each (the page observes every stride).
fn strides(lab: &mut Lab, n: usize) {
    for _ in 0..n {
        lab.apply(Action::OneStride);
        frames(lab, 1);
    }
}

/// Runs frames until the fit started in the lab is done.
fn finish_fit(lab: &mut Lab) {
    for _ in 0..4000 {
        if lab.state.policy.fit.is_none() {
            break;
        }
        lab.frame(1.0 / 60.0);
    }
    assert!(lab.state.walker.policy().is_some(), "the fit gave a policy");
}

/// A start of the basin scan that falls at once.
fn falling_start() -> limit_cycle_lab::model::State {
    limit_cycle_lab::model::State::on_section(0.1, -0.68, 0.0)
}

#[test]
fn a_falling_start_in_lesson_four_does_not_follow_into_lesson_five() {
    let mut lab = fresh("?lesson=3");
    frames(&mut lab, 200);
    lab.apply(Action::StartFrom(falling_start()));
    strides(&mut lab, 3);
    assert!(lab.state.walker.is_fallen());
    lab.apply(Action::LessonNext);
    assert_eq!(lab.lessons.lesson().id, "controller");
    assert_eq!(
        lab.state.walker.start(),
        limit_cycle_lab::model::State::THESIS_X0
    );
    strides(&mut lab, 3);
    assert!(!lab.state.walker.is_fallen(), "lesson 5 starts from x0");
    lab.apply(Action::Fit);
    finish_fit(&mut lab);
    strides(&mut lab, 10);
    assert!(
        done(&lab),
        "lesson 5 can be completed: {:?}",
        lab.lessons.progress
    );
}

#[test]
fn reset_after_a_fall_gets_the_walker_going() {
    let mut lab = fresh("?lesson=3");
    frames(&mut lab, 200);
    lab.apply(Action::StartFrom(falling_start()));
    strides(&mut lab, 3);
    assert!(lab.state.walker.is_fallen());
    lab.apply(Action::ResetWalker);
    strides(&mut lab, 10);
    assert!(!lab.state.walker.is_fallen(), "R starts again from x0");
    assert_eq!(
        lab.state.walker.start(),
        limit_cycle_lab::model::State::THESIS_X0
    );
}

#[test]
fn lesson_three_ticks_wherever_the_page_shows_no_period_one() {
    for slope in [0.0165, 0.017, 0.0175, 0.0185] {
        let mut lab = fresh("?lesson=2");
        lab.apply(Action::SetModel {
            slope: Some(slope),
            foot_mass: None,
        });
        frames(&mut lab, 120);
        let stable = lab.state.cycle.last().map(|c| c.fixed_point.stable());
        assert_eq!(stable, Some(false), "γ = {slope}: the page's verdict");
        assert!(done(&lab), "γ = {slope}: {:?}", lab.lessons.progress);
    }
    // Below the doubling the fixed point is stable: no tick, whatever the
    // slow, alternating approach looks like.
    let mut lab = fresh("?lesson=2");
    lab.apply(Action::SetModel {
        slope: Some(0.0147),
        foot_mass: None,
    });
    frames(&mut lab, 120);
    assert_eq!(
        lab.state.cycle.last().map(|c| c.fixed_point.stable()),
        Some(true)
    );
    assert!(!done(&lab), "0.0147 rad is still period one");
}

#[test]
fn a_click_in_the_basin_map_starts_from_the_nearest_scanned_cell() {
    use limit_cycle_lab::app::lessons::cues;
    use limit_cycle_lab::model::State;
    use limit_cycle_lab::synthesis::training::BasinOutcome;
    let mut lab = fresh("?lesson=3");
    frames(&mut lab, 200);
    let points = lab.res.training.as_ref().expect("scanned").points.clone();
    let green = points
        .iter()
        .find(|p| p.outcome == BasinOutcome::Converged)
        .expect("a green cell");
    // A click a little off the cell's centre (on a phone, a finger's width).
    lab.apply(Action::StartFromBasin(State::on_section(
        green.theta - 0.0024,
        green.theta_dot + 0.0024,
        0.0,
    )));
    let cell = State::on_section(green.theta, green.theta_dot, 0.0);
    assert_eq!(lab.state.walker.start(), cell);
    let words = cues::cues(3, &lab.lessons.progress);
    let said = format!("θ₀ = {:.3} rad", green.theta);
    assert!(words.iter().any(|(_, w)| w.contains(&said)), "{words:?}");
    strides(&mut lab, 10);
    assert!(
        lab.lessons.progress.start_converged,
        "{:?}",
        lab.lessons.progress
    );
    // Far outside the scanned grid the click is not moved.
    let outside = State::on_section(0.3, -0.5, 0.0);
    lab.apply(Action::StartFromBasin(outside));
    assert_eq!(lab.state.walker.start(), outside);
}

#[test]
fn next_on_the_last_lesson_opens_the_lab() {
    use limit_cycle_lab::app::lessons::next_label;
    let mut lab = fresh("?lesson=6");
    assert_eq!(next_label(6), "Open the Lab ▶");
    assert_eq!(next_label(5), "Next ▶");
    lab.apply_all(command::parse(r#"{"action":"lesson_next"}"#).expect("next"));
    assert_eq!(lab.lessons.mode, Mode::Lab);
    assert!(lab.share_url().contains("mode=lab"));
}

#[test]
fn a_prediction_is_checked_revealed_once_shown_and_kept_across_reloads() {
    use limit_cycle_lab::app::report;
    let mut lab = fresh("?lesson=4");
    let p = report::status(&lab).lesson.expect("a lesson").prediction;
    assert_eq!((p.chosen, p.revealed, p.choices.len()), (None, false, 3));
    assert!(command::parse(r#"{"action":"predict","choice":9}"#).is_err());
    assert!(command::parse(r#"{"action":"predict","choice":-1}"#).is_err());
    assert!(command::parse(r#"{"action":"predict"}"#).is_err());
    assert!(command::parse(r#"{"action":"predict","choice":1,"x":2}"#).is_err());
    lab.apply_all(command::parse(r#"{"action":"predict","choice":3}"#).expect("in 0..4"));
    assert!(
        lab.state
            .notes
            .error
            .as_deref()
            .unwrap_or("")
            .contains("choices 0 to 2")
    );
    lab.apply_all(command::parse(r#"{"action":"predict","choice":0}"#).expect("ok"));
    lab.apply_all(command::parse(r#"{"action":"predict","choice":1}"#).expect("ok"));
    let p = lab.lessons.prediction();
    assert_eq!((p.chosen, p.revealed, p.answer), (Some(1), false, None));
    // The passive walker on flat ground shows the answer: it runs down.
    strides(&mut lab, 8);
    let p = lab.lessons.prediction();
    assert!(
        p.revealed && p.answer == Some(1) && p.why.is_some(),
        "{p:?}"
    );
    lab.state.notes.error = None;
    lab.apply(Action::Predict(0));
    assert!(lab.state.notes.error.is_some(), "no change once shown");
    // Stored and restored as the page does on a reload.
    let stored = serde_json::to_string(&lab.lessons).expect("stored");
    let back = serde_json::from_str(&stored).expect("restored");
    let mut again = Lab::new(Resources::new(|| 0.0).0, None);
    startup::start(&mut again, Some(back), "");
    assert_eq!(again.lessons.index, 4);
    assert_eq!(again.lessons.prediction(), lab.lessons.prediction());
    // Older stored progress has no answers: it still loads.
    let old: LessonState =
        serde_json::from_str(r#"{"mode":"lessons","index":2,"done":[true]}"#).expect("old");
    assert!(old.answers.is_empty() && old.is_done(0));
    // The lab has no question.
    lab.apply(Action::SetMode(Mode::Lab));
    lab.apply(Action::Predict(1));
    assert!(
        lab.state
            .notes
            .error
            .as_deref()
            .unwrap_or("")
            .contains("lab")
    );
}

#[test]
fn the_status_reports_the_question() {
    use limit_cycle_lab::app::report;
    let mut lab = fresh("?lesson=0");
    lab.apply(Action::Predict(2));
    let json = serde_json::to_value(report::status(&lab)).expect("json");
    let p = &json["lesson"]["prediction"];
    assert!(p["question"].as_str().is_some_and(|q| !q.is_empty()), "{p}");
    assert_eq!(p["choices"].as_array().map(Vec::len), Some(3));
    assert_eq!(p["chosen"], 2);
    assert_eq!(p["revealed"], false);
}

#[test]
fn each_lessons_run_can_show_its_answer() {
    use limit_cycle_lab::model::State;
    use limit_cycle_lab::synthesis::training::BasinOutcome;
    // 1: steeper, from x0, the foot lifts off.
    let mut lab = fresh("?lesson=0");
    lab.apply(Action::Predict(1));
    lab.apply(Action::SetModel {
        slope: Some(0.01),
        foot_mass: None,
    });
    lab.apply(Action::ResetWalker);
    strides(&mut lab, 5);
    assert!(
        lab.lessons.prediction().revealed,
        "lesson 1: {:?}",
        lab.lessons.progress
    );
    // 2: a push, and the return.
    let mut lab = fresh("?lesson=1");
    lab.apply(Action::Predict(1));
    frames(&mut lab, 2);
    strides(&mut lab, 5);
    lab.apply(Action::Push);
    strides(&mut lab, 15);
    assert!(lab.lessons.prediction().revealed, "lesson 2");
    // 3: from x0 θ's error grows in a stride and shrinks overall.
    let mut lab = fresh("?lesson=2");
    lab.apply(Action::Predict(1));
    frames(&mut lab, 30);
    strides(&mut lab, 8);
    assert!(
        lab.lessons.prediction().revealed,
        "lesson 3: {:?}",
        lab.lessons.progress
    );
    // 4: a yellow cell reaches the cycle after more than 10 steps.
    let mut lab = fresh("?lesson=3");
    frames(&mut lab, 200);
    lab.apply(Action::Predict(1));
    let points = lab.res.training.as_ref().expect("scanned").points.clone();
    let yellow = points
        .iter()
        .find(|p| p.outcome == BasinOutcome::Walked)
        .expect("yellow");
    lab.apply(Action::StartFromBasin(State::on_section(
        yellow.theta,
        yellow.theta_dot,
        0.0,
    )));
    strides(&mut lab, 10);
    assert!(!lab.lessons.prediction().revealed, "not yet after 10 steps");
    strides(&mut lab, 15);
    assert!(
        lab.lessons.prediction().revealed,
        "lesson 4: {:?}",
        lab.lessons.progress
    );
    // 6 and its task: the field's work per step under its bound, the total past the budget.
    let mut lab = fresh("?lesson=4");
    lab.apply(Action::Fit);
    finish_fit(&mut lab);
    lab.apply(Action::LessonNext);
    assert!(
        lab.state.walker.policy().is_some(),
        "lesson 6 keeps the fit"
    );
    lab.apply(Action::Predict(2));
    strides(&mut lab, 4);
    let log = &lab.lessons.progress.work_log;
    let budget = log.budget().expect("the ψ scan is done");
    assert!(
        log.count() >= 3 && log.all_within_bounds() && log.total() > budget,
        "{log:?}"
    );
    assert!(done(&lab) && lab.lessons.prediction().revealed);
    // 7: three learning iterations.
    let mut lab = fresh("?lesson=6");
    lab.apply(Action::Predict(2));
    lab.apply(Action::Learn);
    for _ in 0..20_000 {
        if lab.lessons.progress.iterations >= 3 {
            break;
        }
        lab.frame(1.0 / 60.0);
    }
    assert!(
        lab.lessons.prediction().revealed,
        "lesson 7: {:?}",
        lab.lessons.progress.iterations
    );
}
