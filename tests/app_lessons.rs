//! The lesson track natively: a first visit opens lesson 1 (index 0), links
//! and commands open lessons and modes (an index out of range is refused, not
//! clamped), each lesson sets up its scenario, and tasks done the way a
//! student would do them are ticked by the page itself.
#![cfg(all(feature = "app", not(target_arch = "wasm32")))]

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
        "the passive walker stops on flat ground"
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
